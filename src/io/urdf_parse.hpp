// Internal (src/): the URDF reading shared by the planar (src/planar/urdf.cpp) and the spatial
// (src/spatial/urdf.cpp) loaders. Includes urdfdom; src/ only.
#pragma once

#include <string>
#include <urdf_parser/urdf_parser.h>

#include "rnsim/errors.hpp"
#include "rnsim/joint.hpp"

namespace rnsim {

/// rnsim's text, number and joint-tree checks, then urdfdom's parse. ModelError
/// "SOURCE: ..." for anything wrong; never null.
urdf::ModelInterfaceSharedPtr parseUrdfChecked(const std::string& xml, const std::string& source_name);

/// The file's text (regular file, at most 64 MiB). ModelError otherwise.
std::string readUrdfFile(const std::string& path);

/// Limits of a moving joint from its <limit> (ModelError "SOURCE: joint 'J': ..." if invalid).
void readJointLimits(const urdf::Joint& j, const std::string& source_name, JointLimits& out);

/// "SOURCE:LINE" of the first <ELEMENT name="NAME"> in @p xml ("SOURCE" if not found), for
/// messages that point at the link or joint.
std::string urdfLocation(const std::string& xml, const std::string& source_name, const char* element,
                         const std::string& name);

}  // namespace rnsim
