/// @file
/// Phase laws: the joint-rate command dtheta_ref of each controller of a phase plan,
/// built from the pure functions of rns.hpp, split.hpp and quintic.hpp.
///
/// Every law is pure: a struct of parameters with
///  - taskFrame(): the frame its task terms must be in (control/terms.hpp);
///  - begin(terms) -> PhaseState: what the law records at the phase start (the law
///    itself is not changed);
///  - rates(terms, state, t, workspace, dtheta): the command at phase time t [s],
///    Scalar-templated so the simulator evaluates it in double for the command and in
///    Dual<double> for its exact time derivative (the servo feed-forward, CONVENTIONS.md);
///  - taskJacobian(terms, workspace): the Jacobian whose transpose drives the law (for
///    sigma_min and the stall test);
///  - a member `EndEffectorTarget target` if the law drives the end-effector to a point.
/// Scratch lives in a LawWorkspaceTpl. No I/O, no integrator, no multibody algorithm:
/// the backend (planar today, spatial next) fills the terms.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rnsim/control/quintic.hpp"
#include "rnsim/control/rns.hpp"
#include "rnsim/control/split.hpp"
#include "rnsim/control/terms.hpp"
#include "rnsim/control/workspace.hpp"

namespace rnsim {

/// What a law records at its phase start (begin()); its meaning is the law's own
/// (start posture of the controlled joints, start point of a path, or empty).
using PhaseState = Eigen::VectorXd;

/// An end-effector target, in the inertial frame or in frame {A} (which moves with the
/// base: its origin is joint 1, its axes the base axes).
struct EndEffectorTarget {
  using Frame = TaskFrame;  ///< EndEffectorTarget::Frame::A reads as before
  TaskFrame frame = TaskFrame::Inertial;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< [m], in @c frame

  /// Error x_des - x_e in the target's own frame, from terms filled in that frame.
  template <typename Scalar>
  Eigen::Matrix<Scalar, 2, 1> error(const PlanarTermsTpl<Scalar>& terms) const {
    if (terms.frame != frame)
      throw ControlError(std::string("end-effector target in frame ") + taskFrameName(frame) +
                         " evaluated with terms in frame " + taskFrameName(terms.frame));
    return position.template cast<Scalar>() - terms.x;
  }
};

/// J_FAR = J P_RNS (eq. 5) at @p terms, into ws.J_far (P_RNS into ws.P); returns it.
template <typename Scalar>
const Eigen::Matrix<Scalar, 2, Eigen::Dynamic>& farTaskJacobian(const PlanarTermsTpl<Scalar>& terms,
                                                                LawWorkspaceTpl<Scalar>& ws) {
  rnsProjector(terms.Hwm, ws.P);
  farJacobian(terms.J, ws.P, ws.J_far);
  return ws.J_far;
}

/// Zero joint rates (the arm holds its posture).
struct HoldLaw {
  static constexpr const char* kKind = "hold";
  TaskFrame taskFrame() const { return TaskFrame::Inertial; }
  PhaseState begin(const PlanarTerms&) const { return {}; }
  template <typename Scalar>
  void rates(const PlanarTermsTpl<Scalar>& terms, const PhaseState&, const Scalar&, LawWorkspaceTpl<Scalar>&,
             Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    dtheta.setZero(terms.nj());
  }
  const Eigen::Matrix2Xd& taskJacobian(const PlanarTerms& terms, LawWorkspace& ws) const {
    return farTaskJacobian(terms, ws);
  }
};

/// Joint PD with quintic interpolation, eq. (11): for the joints in @c joints,
/// dtheta_ref = dtheta_des(t) + K (theta_des(t) - theta), theta_des from the phase-start
/// posture to @c goal over @c duration; joints not listed hold still, except
/// @c split_joint_index (if >= 0), which takes the reactionless rate of eq. (7) with
/// w_b = 0 (Phase I of the paper). Indices are 0-based (joint k is theta(k)).
struct JointQuinticLaw {
  static constexpr const char* kKind = "joint_pd_quintic";
  std::vector<int> joints;     ///< controlled joint indices (0-based)
  Eigen::VectorXd goal;        ///< final positions of the controlled joints [rad or m]
  double duration = 1.0;       ///< interpolation time [s]
  double gain = 3.0;           ///< K_ptheta [1/s]
  int split_joint_index = -1;  ///< attitude joint for eq. (7) (0-based), -1 for none

  TaskFrame taskFrame() const { return TaskFrame::Inertial; }
  /// The trajectory starts from the current posture of the controlled joints.
  PhaseState begin(const PlanarTerms& terms) const {
    PhaseState x0(static_cast<Eigen::Index>(joints.size()));
    for (size_t i = 0; i < joints.size(); ++i) x0(static_cast<Eigen::Index>(i)) = terms.theta(joints[i]);
    return x0;
  }
  template <typename Scalar>
  void rates(const PlanarTermsTpl<Scalar>& terms, const PhaseState& x0, const Scalar& t, LawWorkspaceTpl<Scalar>& ws,
             Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    const int n = terms.nj();
    const int k = static_cast<int>(joints.size());
    RNSIM_CHECK_ARGUMENT_SIZE("JointQuinticLaw::rates", "phase state", x0.size(), k);
    auto p = ws.p.head(k), v = ws.v.head(k), a = ws.a.head(k);
    quinticTrajectory(x0, goal, duration, t, p, v, a);
    dtheta.setZero(n);
    for (int i = 0; i < k; ++i) dtheta(joints[i]) = v(i) + Scalar(gain) * (p(i) - terms.theta(joints[i]));
    if (split_joint_index >= 0) {
      auto free = ws.free.head(n - 1);
      for (int j = 0, c = 0; j < n; ++j)
        if (j != split_joint_index) free(c++) = dtheta(j);
      splitJointRates(terms.Hw(0, 0), terms.Hwm, split_joint_index, free, Scalar(0), dtheta);
    }
  }
  const Eigen::Matrix2Xd& taskJacobian(const PlanarTerms& terms, LawWorkspace& ws) const {
    return farTaskJacobian(terms, ws);
  }
};

/// The joint PD + quintic law of Phase II, with the reaction wheel holding the base
/// attitude (the plan's rw_attitude controller; the wheel is a property of the phase).
struct RwAttitudeLaw : JointQuinticLaw {
  static constexpr const char* kKind = "rw_attitude";
};

/// Transposed-FAR PTP law, eq. (6): dtheta_ref = alpha(t) J_FAR^T K_v dx_e, with J and
/// dx_e in the target's frame (inertial, or {A} with the Jacobian of ^A x_e).
struct FarTransposeLaw {
  static constexpr const char* kKind = "far_transpose";
  EndEffectorTarget target;
  Eigen::Matrix2d K_v = Eigen::Matrix2d::Identity() * 10.0;  ///< [m^-2 s^-1]
  double ramp_time = 0;                                       ///< alpha ramp [s], 0 = none

  TaskFrame taskFrame() const { return target.frame; }
  PhaseState begin(const PlanarTerms&) const { return {}; }
  template <typename Scalar>
  void rates(const PlanarTermsTpl<Scalar>& terms, const PhaseState&, const Scalar& t, LawWorkspaceTpl<Scalar>& ws,
             Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    const auto& J = farTaskJacobian(terms, ws);
    const Eigen::Matrix<Scalar, 2, 1> dx = target.error(terms) * quinticRamp(t, ramp_time);
    dtheta.resize(terms.nj());
    farTransposeRates(J, K_v.cast<Scalar>(), dx, dtheta);
  }
  const Eigen::Matrix2Xd& taskJacobian(const PlanarTerms& terms, LawWorkspace& ws) const {
    return farTaskJacobian(terms, ws);
  }
};

/// Reactionless resolved-rate path law, eq. (4): the end-effector follows a straight
/// line from its position at the phase start (the phase state) to the target with
/// quintic timing over @c path_time, dtheta = pinv_lambda(J_FAR) (v_path + K (x_path - x_e)).
/// Inertial targets only.
struct RnsPinvLaw {
  static constexpr const char* kKind = "rns_pinv";
  EndEffectorTarget target;  ///< end of the path (inertial frame)
  double path_time = 1.0;     ///< [s]
  double gain = 5.0;          ///< position feedback [1/s]
  double damping = 0.0;       ///< damped least-squares lambda [m]

  TaskFrame taskFrame() const { return TaskFrame::Inertial; }
  /// The path starts at the current end-effector position.
  PhaseState begin(const PlanarTerms& terms) const {
    if (target.frame != TaskFrame::Inertial) throw ControlError("rns_pinv takes inertial targets only");
    return terms.x;
  }
  template <typename Scalar>
  void rates(const PlanarTermsTpl<Scalar>& terms, const PhaseState& start, const Scalar& t, LawWorkspaceTpl<Scalar>& ws,
             Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    if (start.size() != 2) throw ControlError("rns_pinv law evaluated without the phase state begin() returns");
    const auto& J = farTaskJacobian(terms, ws);
    Eigen::Matrix<Scalar, 2, 1> p, v, a;
    quinticTrajectory(start, target.position, path_time, t, p, v, a);
    const Eigen::Matrix<Scalar, 2, 1> ve = v + Scalar(gain) * (p - terms.x);
    dtheta.resize(terms.nj());
    rnsPinvRates(J, ve, Scalar(damping), dtheta);
  }
  const Eigen::Matrix2Xd& taskJacobian(const PlanarTerms& terms, LawWorkspace& ws) const {
    return farTaskJacobian(terms, ws);
  }
};

/// Split-joint PTP law, eq. (8): dtheta_free = alpha(t) K_p J^^T dx_e, the attitude joint
/// from eq. (7) with w_b = 0; J^ = J G with J and dx_e in the target's frame.
struct SplitPtpLaw {
  static constexpr const char* kKind = "split_ptp";
  EndEffectorTarget target;
  int attitude_joint_index = 0;  ///< joint that absorbs the reaction (0-based: joint 1 is 0)
  double K_p = 10.0;             ///< [m^-2 s^-1]
  double ramp_time = 2.0;        ///< alpha ramp [s], 0 = none

  TaskFrame taskFrame() const { return target.frame; }
  PhaseState begin(const PlanarTerms&) const { return {}; }

  /// G of eq. (7) into ws.G (g_w into ws.gw) and J^ (2 x (n-1)) into ws.J_split; returns J^.
  template <typename Scalar>
  const Eigen::Matrix<Scalar, 2, Eigen::Dynamic>& maps(const PlanarTermsTpl<Scalar>& terms,
                                                       LawWorkspaceTpl<Scalar>& ws) const {
    splitJointMap(terms.Hw(0, 0), terms.Hwm, attitude_joint_index, ws.G, ws.gw);
    splitJacobian(terms.J, ws.G, ws.J_split);
    return ws.J_split;
  }
  template <typename Scalar>
  void rates(const PlanarTermsTpl<Scalar>& terms, const PhaseState&, const Scalar& t, LawWorkspaceTpl<Scalar>& ws,
             Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    maps(terms, ws);
    dtheta.resize(terms.nj());
    splitPtpRates(ws.J_split, ws.G, Scalar(K_p), quinticRamp(t, ramp_time), target.error(terms), dtheta);
  }
  const Eigen::Matrix2Xd& taskJacobian(const PlanarTerms& terms, LawWorkspace& ws) const { return maps(terms, ws); }
};

}  // namespace rnsim
