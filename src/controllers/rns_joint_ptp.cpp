// Controller `rns_joint_ptp`: reactionless joint-space PTP, the RNS projection of a
// joint P law: dtheta = P_RNS K (theta_des - theta).
//
// Reactionless: P_RNS projects onto the null space of m~wm (eq. 3), so m~wm dtheta = 0.
// Lyapunov: with V = |theta_des - theta|^2 / 2 and K > 0 scalar, dV/dt = -K e^T P e <= 0
// (P symmetric and idempotent), so the posture error never grows; it stops decreasing
// only where P e = 0, i.e. where e is parallel to m~wm^T (the motion that would rotate
// the base).
#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

namespace {

struct RnsJointPtpLaw {
  static constexpr const char* kKind = "rns_joint_ptp";
  Eigen::VectorXd goal;  ///< theta_des (dim n) [rad or m]
  double gain = 1.0;     ///< K [1/s]

  TaskFrame taskFrame() const { return TaskFrame::Inertial; }
  PhaseState begin(const PlanarTerms&) const { return {}; }
  template <typename Scalar>
  void rates(const PlanarTermsTpl<Scalar>& terms, const PhaseState&, const Scalar&, LawWorkspaceTpl<Scalar>& ws,
             Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    const int n = terms.nj();
    rnsProjector(terms.Hwm, ws.P);
    for (int i = 0; i < n; ++i) ws.p(i) = Scalar(gain) * (Scalar(goal(i)) - terms.theta(i));
    dtheta.resize(n);
    dtheta.noalias() = ws.P * ws.p;
  }
  const Eigen::Matrix2Xd& taskJacobian(const PlanarTerms& terms, LawWorkspace& ws) const {
    return farTaskJacobian(terms, ws);
  }
};

}  // namespace

ControllerSpec spec_rns_joint_ptp() {
  ControllerSpec c;
  c.name = RnsJointPtpLaw::kKind;
  c.summary = "Reactionless joint-space PTP: dtheta = P_RNS K (theta_des - theta), the RNS projection (eq. 3) of a "
              "joint P law; the posture error never grows.";
  c.params = {{"gain", ParamType::Positive, 1.0, "1/s", "K"}};
  c.goal = GoalKind::Joints;
  c.make = [](const ControllerParams& p, const Model& m) {
    RnsJointPtpLaw law;
    std::vector<int> all(static_cast<size_t>(m.nj()));
    for (int k = 0; k < m.nj(); ++k) all[static_cast<size_t>(k)] = k;
    law.goal = p.goalJointsSI(all, m);
    law.gain = p.number("gain");
    return BuiltController{makeLaw(law), law.goal};
  };
  return c;
}

}  // namespace rnsim::controllers_
