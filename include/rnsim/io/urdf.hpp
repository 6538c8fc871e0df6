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

#include "rnsim/spatial/model.hpp"

namespace rnsim {

/// True if the URDF at @p path is planar: every joint revolute/continuous about +-z,
/// prismatic in the xy plane or fixed, with origin z = 0 and no roll or pitch (what the
/// planar loadUrdf accepts). ModelError if the file is not a valid URDF.
bool urdfIsPlanar(const std::string& path);

}  // namespace rnsim

namespace rnsim::spatial {

/// Options for spatial::loadUrdf.
struct UrdfOptions {
  /// Link or tool frame that carries the end-effector. Empty: the only massless leaf link
  /// on a fixed joint; if there is none, the origin of the last body in depth-first order
  /// (several and no choice: ModelError listing them).
  std::string end_effector_link;
  /// End-effector point in that link's (or tool frame's) axes [m].
  Eigen::Vector3d end_effector_offset = Eigen::Vector3d::Zero();
};

/// Parses @p path as a spatial robot (docs/spatial.md). The URDF root link is the
/// free-floating base. Joints: revolute and continuous (any unit axis), prismatic (any
/// unit axis), fixed (the child is kept as a body; its mass counts). Full origin rpy and
/// inertia tensors with products of inertia (rotated by the inertial's rpy into the link
/// frame). A massless link on a fixed joint is a named frame if it is a leaf, a body of
/// zero mass otherwise. Throws ModelError "FILE:LINE: link|joint 'NAME': what is wrong"
/// for floating or planar joints in the tree, loops, a moving link without mass, a zero
/// or non-unit axis, a negative mass, an inertia that is not physical (negative principal
/// moment or the triangle inequality violated), malformed XML. No wheels (URDF has no
/// wheel element): add them with withWheels().
Model loadUrdf(const std::string& path, const UrdfOptions& options = {});

/// As loadUrdf, from text (@p source_name in messages).
Model loadUrdfString(const std::string& xml, const std::string& source_name, const UrdfOptions& options = {});

}  // namespace rnsim::spatial
