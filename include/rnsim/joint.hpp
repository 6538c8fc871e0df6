/// @file
/// Joint types and limits, shared by the planar and the spatial backends.
#pragma once

#include <cmath>
#include <limits>

namespace rnsim {

/// Joint connecting a body to its parent.
enum class JointType { Revolute, Prismatic, Fixed };

/// Human-readable name of a joint type ("revolute", "prismatic", "fixed").
inline const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    default: return "fixed";
  }
}

/// Limits of a moving joint (URDF <limit>), in SI units: [rad], [rad/s], [N m] for
/// revolute joints, [m], [m/s], [N] for prismatic ones. Infinite means none.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();   ///< position lower bound
  double upper = std::numeric_limits<double>::infinity();    ///< position upper bound
  double velocity = std::numeric_limits<double>::infinity(); ///< max |rate|
  double effort = std::numeric_limits<double>::infinity();   ///< max |torque or force|
  /// True if any limit is finite.
  bool any() const {
    return std::isfinite(lower) || std::isfinite(upper) || std::isfinite(velocity) || std::isfinite(effort);
  }
};

}  // namespace rnsim
