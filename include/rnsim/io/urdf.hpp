/// @file
/// Loading a planar robot from URDF (urdfdom is used in src/ only).
#pragma once

#include <Eigen/Core>
#include <string>

#include "rnsim/planar/model.hpp"

namespace rnsim {

/// Options for loadUrdf.
struct UrdfOptions {
  /// Link that carries the end-effector point. Empty: the only massless leaf link
  /// attached by a fixed joint (an "end-effector frame"); if there is none or several,
  /// the last leaf body in depth-first order.
  std::string end_effector_link;
  /// End-effector point in the frame of that link [m].
  Eigen::Vector2d end_effector_offset = Eigen::Vector2d::Zero();
};

/// Parses @p path as a planar robot. The URDF root link is the free-floating base.
/// Accepted joints: revolute and continuous (axis +-z), prismatic (axis in the plane),
/// fixed. A link without <inertial> is allowed only as a leaf on a fixed joint (a frame,
/// e.g. the end-effector). Throws ModelError "FILE: link|joint 'NAME': what is wrong"
/// for a missing file, malformed XML, a loop, a non-planar joint (axis not +-z, origin
/// z != 0, roll or pitch != 0), a missing inertial, a mass <= 0, an unsupported type.
Model loadUrdf(const std::string& path, const UrdfOptions& options = {});

/// Parses URDF text (as loadUrdf, @p source_name is used in messages).
Model loadUrdfString(const std::string& xml, const std::string& source_name,
                     const UrdfOptions& options = {});

}  // namespace rnsim
