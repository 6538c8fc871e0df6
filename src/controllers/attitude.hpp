// Internal: the attitude joints of the split-joint laws (eq. 7), for both backends: R
// joints (1 planar, 3 spatial) from the key, or `auto` (the best-conditioned block of
// H~_wm at the start posture), checked at the start posture when the plan knows it.
#pragma once

#include <string>
#include <vector>

#include "rnsim/control/registry.hpp"
#include "rnsim/control/split.hpp"
#include "rnsim/io/format.hpp"
#include "rnsim/planar/terms.hpp"
#include "rnsim/spatial/terms.hpp"

namespace rnsim::controllers_ {

/// H~_wm (R x n) at posture @p theta, base at rest with zero attitude (H~_wm does not
/// depend on the base attitude).
inline Eigen::MatrixXd hwmAt(const Model& m, const Eigen::VectorXd& theta) {
  Data d(m);
  PlanarTerms t(m.nj());
  computeFloatingBaseTerms(m, d, 0.0, theta, Eigen::Vector2d::Zero().eval(), TaskFrame::Inertial, t);
  return t.Hwm;
}
inline Eigen::MatrixXd hwmAt(const spatial::Model& m, const Eigen::VectorXd& theta) {
  spatial::Data d(m);
  SpatialTerms t(m.nj());
  Eigen::VectorXd s(4 + m.nj());
  s << 0, 0, 0, 1, theta;
  spatial::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::Inertial, t);
  return t.Hwm;
}

/// "[joint1, joint2, joint4]": the joints' names.
template <typename AnyModel, size_t R>
std::string jointNames(const AnyModel& m, const std::array<int, R>& a) {
  std::string s;
  for (size_t i = 0; i < R; ++i) s += (i ? ", " : "") + m.jointName(a[i]);
  return "[" + s + "]";
}

/// "three joints" / "one joint": R joints in words, for messages.
inline std::string joints(int R) { return R == 1 ? "one joint" : "three joints"; }

/// Refuses a start posture where the attitude joints @p a cannot absorb the reaction
/// (their block of H~_wm is singular): ParamError at @p at naming the best joints there.
template <int R, typename AnyModel>
void checkAttitudeBlock(const AnyModel& m, const Eigen::VectorXd& theta, const std::array<int, R>& a,
                        const std::string& at) {
  const Eigen::MatrixXd Hwm = hwmAt(m, theta);
  const double c = attitudeBlockCondition<R>(Hwm, a);
  if (c > kSplitConditionThreshold) return;
  double best_c = 0;
  const auto best = bestAttitudeJoints<R>(Hwm, &best_c);
  if (!(best_c > kSplitConditionThreshold))
    throw ParamError(at, "H~_wm has rank < " + std::to_string(R) + " at the start posture: no " + joints(R) +
                             " can absorb the base's reaction there (a singular posture for eq. 7; start from another "
                             "posture or use a transposed-FAR law)");
  throw ParamError(at, "the attitude joints' block of H~_wm is singular at the start posture (condition " +
                           formatNumber(c, 10) + "): they cannot absorb the reaction; the best-conditioned joints "
                           "there are " + jointNames(m, best) + " (condition " + formatNumber(best_c, 10) +
                           "; attitude_joints: auto picks them)");
}

/// The attitude joints of key @p key (default @p def): the listed joints, or `auto` (the
/// best-conditioned ones at p.theta_start, which must be known: a note says which).
template <int D, typename AnyModel>
AttitudeJoints<D> attitudeJoints(const ControllerParams& p, const AnyModel& m, const std::string& key,
                                 const AttitudeJoints<D>& def, std::vector<std::string>& notes) {
  constexpr int R = rotDimOfTask<D>();
  if (m.nj() < R + 1)
    throw ParamError("", std::string(R == 3 ? "a spatial" : "a") + " split-joint law needs at least " +
                             std::to_string(R + 1) + " joints (" + std::to_string(R) + " attitude joint" +
                             (R == 1 ? "" : "s") + " and a free one)");
  AttitudeJoints<D> a = def;
  if (p.automatic.count(key)) {
    if (p.theta_start.size() != m.nj())
      throw ParamError(key, "auto needs the phase's start posture, known here for the first phase only: give " +
                                std::string(R == 1 ? "a joint" : "three joints") + " (or make this phase the first)");
    double c = 0;
    a = bestAttitudeJoints<R>(hwmAt(m, p.theta_start), &c);
    if (!(c > kSplitConditionThreshold))
      throw ParamError(key, "attitude_joints auto: H~_wm has rank < " + std::to_string(R) + " at the start posture (no " +
                                joints(R) + " can absorb the base's reaction there)");
    notes.push_back("attitude_joints auto: " + jointNames(m, a) + " (condition " + formatNumber(c, 10) +
                    " at the start posture)");
    return a;
  }
  const auto it = p.joint_lists.find(key);
  if (it != p.joint_lists.end()) {
    if (it->second.size() != static_cast<size_t>(R))
      throw ParamError(key, "expected " + std::to_string(R) + " attitude joints, got " + std::to_string(it->second.size()));
    std::copy(it->second.begin(), it->second.end(), a.begin());
  }
  if (p.check_start && p.theta_start.size() == m.nj()) checkAttitudeBlock<R>(m, p.theta_start, a, p.has(key) ? key : "");
  return a;
}

}  // namespace rnsim::controllers_
