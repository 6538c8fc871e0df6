// Controller `rns_joint_ptp`: reactionless joint-space PTP, the RNS projection of a
// joint P law: dtheta = P_RNS K e, e = theta_des - theta on the controlled joints and 0
// on the others; for both backends.
//
// Reactionless: P_RNS projects onto the null space of H~_wm (eq. 3), so H~_wm dtheta = 0.
// Lyapunov: with V = |e|^2 / 2 and K > 0 scalar, dV/dt = -K e^T P e <= 0 (P symmetric
// and idempotent), so the posture error never grows; it stops decreasing only where
// P e = 0, i.e. where e lies in the row space of H~_wm (the motions that would rotate the
// base). With every joint controlled that happens generically short of the goal (the RNS
// has dimension n - R: not every posture is reachable reactionlessly along a straight
// descent); with joints left free (their entries of e are 0) e can lie in that row space
// only where H~_wm's columns of the free joints allow it, so the goal is generally reached.
#include <cmath>
#include <limits>

#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

namespace {

template <int D, typename AnyModel>
BuiltControllerTpl<D> make(const ControllerParams& p, const AnyModel& m) {
  RnsJointPtpLawTpl<D> law;
  std::vector<int> js;
  if (p.joint_lists.count("joints")) js = p.joint_lists.at("joints");
  for (int k = 0; js.size() < static_cast<size_t>(m.nj()) && !p.joint_lists.count("joints"); ++k) js.push_back(k);
  const Eigen::VectorXd g = p.goalJointsSI(js, m);
  law.goal = Eigen::VectorXd::Constant(m.nj(), std::numeric_limits<double>::quiet_NaN());
  for (size_t i = 0; i < js.size(); ++i) law.goal(js[i]) = g(static_cast<Eigen::Index>(i));
  law.gain = p.number("gain");
  BuiltControllerTpl<D> b;
  b.law = makeLaw(law);
  b.joint_goal = law.goal;
  return b;
}

}  // namespace

ControllerSpec spec_rns_joint_ptp() {
  ControllerSpec c;
  c.name = RnsJointPtpLaw::kKind;
  c.summary = "Reactionless joint-space PTP: dtheta = P_RNS K (theta_des - theta), the RNS projection (eq. 3) of a "
              "joint P law; the posture error never grows.";
  c.params = {{"gain", ParamType::Positive, 1.0, "1/s", "K"},
              {"joints", ParamType::JointList, std::numeric_limits<double>::quiet_NaN(), "",
               "controlled joints (default: all); the others move freely"}};
  c.goal = GoalKind::Joints;
  c.make = make<2, Model>;
  c.make_spatial = make<3, spatial::Model>;
  return c;
}

}  // namespace rnsim::controllers_
