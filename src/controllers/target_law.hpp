// Internal: the end-effector laws' shared step for both backends: the law of task
// dimension D with the goal's position target, or, when a spatial goal gives an
// orientation, the same law template at task dimension 6 with the pose target.
#pragma once

#include <string>
#include <vector>

#include "rnsim/control/registry.hpp"
#include "rnsim/spatial/rotation.hpp"

namespace rnsim::controllers_ {

/// A pose task on a robot whose reaction null space (n - 3) is smaller than 6: a note (the
/// law descends in that subspace and generally stops short), or, for eq. (4) without
/// damping (@p pinv_undamped), a ParamError at the goal.
inline void poseTaskDimension(int nj, bool pinv_undamped, std::vector<std::string>& notes) {
  const int rns = nj - 3;
  if (rns >= 6) return;
  const std::string what = "a pose goal (position and orientation: 6 task dimensions) on a robot whose reaction null "
                           "space has dimension n - 3 = " + std::to_string(rns) + " (" + std::to_string(nj) + " joints)";
  if (pinv_undamped)
    throw ParamError("goal", what + ": eq. (4) cannot track it (J_FAR has rank <= " + std::to_string(rns) +
                                 " < 6); give damping > 0 for a least-squares compromise, drop the orientation, or use "
                                 "a robot with >= 9 joints");
  notes.push_back(what + ": reactionless motion spans at most " + std::to_string(rns) +
                  " of the 6 directions, so the law generally stops short of the pose");
}

/// @p law (task dimension D) driving to p.target, or with a goal orientation (spatial) the
/// pose law Law<6> whose parameters @p copy(law, pose) sets. @p pinv_undamped: eq. (4)
/// without damping (refused for a pose task the reaction null space cannot span).
template <template <int> class Law, int D, typename Copy>
BuiltControllerTpl<D> targetLaw(const ControllerParams& p, Law<D> law, int nj, bool pinv_undamped, Copy copy) {
  BuiltControllerTpl<D> b;
  law.target = p.target.template as<D>();
  if constexpr (D == 3) {
    if (p.target.has_orientation) {
      Law<6> pose;
      copy(law, pose);
      pose.target.frame = law.target.frame;
      pose.target.position << law.target.position, spatial::matrixToRotationVector<double>(p.target.orientation);
      poseTaskDimension(nj, pinv_undamped, b.notes);
      b.pose_law = makeLaw(pose);
      return b;
    }
  }
  b.law = makeLaw(law);
  return b;
}

}  // namespace rnsim::controllers_
