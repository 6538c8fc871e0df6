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
/// the backend fills the terms.
///
/// Each law is a template on the task dimension D: D = 2 for planar robots (one attitude
/// joint, rnsim::FarTransposeLaw, ...), D = 3 for spatial robots with a position task
/// (three attitude joints, rnsim::spatial::FarTransposeLaw, ...): the same equations with
/// H~_w (R x R) and H~_wm (R x n), R = 1 or 3.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "rnsim/control/quintic.hpp"
#include "rnsim/control/rns.hpp"
#include "rnsim/control/split.hpp"
#include "rnsim/control/terms.hpp"
#include "rnsim/control/workspace.hpp"
#include "rnsim/spatial/rotation.hpp"

namespace rnsim {

/// What a law records at its phase start (begin()); its meaning is the law's own
/// (start posture of the controlled joints, start point of a path, or empty).
using PhaseState = Eigen::VectorXd;

/// The rotation vector e of R_des R^T (axis times angle, [rad], in the frame of both): the
/// shortest rotation taking R to R_des, so that an angular velocity along e turns R towards
/// R_des (dR/dt = [w]x R).
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> orientationError(const Eigen::Matrix3d& R_des, const Eigen::Matrix<Scalar, 3, 3>& R) {
  const Eigen::Matrix<Scalar, 3, 3> Rd = R_des.template cast<Scalar>();
  return spatial::matrixToRotationVector<Scalar>((Rd * R.transpose()).eval());
}

/// An end-effector target of dimension D, in the inertial frame or in frame {A} (which
/// moves with the base: its origin is joint 1, its axes the base axes). D = 6 (pose):
/// position = [point [m]; rotation vector of the desired orientation [rad]].
template <int D>
struct EndEffectorTargetTpl {
  using Frame = TaskFrame;  ///< EndEffectorTarget::Frame::A reads as before
  TaskFrame frame = TaskFrame::Inertial;
  Eigen::Matrix<double, D, 1> position = Eigen::Matrix<double, D, 1>::Zero();  ///< [m] (and [rad]), in @c frame

  /// Pose targets: the desired orientation (from the rotation vector position.tail(3)).
  Eigen::Matrix3d orientation() const {
    static_assert(D == 6, "orientation(): pose targets only");
    return spatial::rotationVectorToMatrix<double>(position.template tail<3>());
  }
  /// Error x_des - x_e in the target's own frame, from terms filled in that frame; for pose
  /// targets [x_des - x_e; orientationError(R_des, R_e)].
  template <typename Scalar>
  Eigen::Matrix<Scalar, D, 1> error(const TaskTermsTpl<Scalar, D>& terms) const {
    if (terms.frame != frame)
      throw ControlError(std::string("end-effector target in frame ") + taskFrameName(frame) +
                         " evaluated with terms in frame " + taskFrameName(terms.frame));
    if constexpr (D == 6) {
      Eigen::Matrix<Scalar, 6, 1> e;
      e.template head<3>() = position.template head<3>().template cast<Scalar>() - terms.x.template head<3>();
      e.template tail<3>() = orientationError<Scalar>(orientation(), terms.R);
      return e;
    } else {
      return position.template cast<Scalar>() - terms.x;
    }
  }
};
using EndEffectorTarget = EndEffectorTargetTpl<2>;

/// The workspace of a law of task dimension D.
template <typename Scalar, int D>
using TaskWorkspaceTpl = LawWorkspaceTpl<Scalar, D, rotDimOfTask<D>()>;

/// J_FAR = J P_RNS (eq. 5) at @p terms, into ws.J_far (P_RNS into ws.P); returns it.
template <typename Scalar, int D>
const Eigen::Matrix<Scalar, D, Eigen::Dynamic>& farTaskJacobian(const TaskTermsTpl<Scalar, D>& terms,
                                                                TaskWorkspaceTpl<Scalar, D>& ws) {
  rnsProjector(terms.Hwm, ws.P, ws.U);
  farJacobian(terms.J, ws.P, ws.J_far);
  return ws.J_far;
}

/// The attitude joints of a law (0-based); entry 0 is -1 for "none" where a law allows it.
template <int D>
using AttitudeJoints = std::array<int, rotDimOfTask<D>()>;

/// Zero joint rates (the arm holds its posture).
template <int D>
struct HoldLawTpl {
  static constexpr const char* kKind = "hold";
  static constexpr int kTaskDim = D;
  TaskFrame taskFrame() const { return TaskFrame::Inertial; }
  PhaseState begin(const TaskTermsTpl<double, D>&) const { return {}; }
  template <typename Scalar>
  void rates(const TaskTermsTpl<Scalar, D>& terms, const PhaseState&, const Scalar&, TaskWorkspaceTpl<Scalar, D>&,
             Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    dtheta.setZero(terms.nj());
  }
  const Eigen::Matrix<double, D, Eigen::Dynamic>& taskJacobian(const TaskTermsTpl<double, D>& terms,
                                                               TaskWorkspaceTpl<double, D>& ws) const {
    return farTaskJacobian(terms, ws);
  }
};

/// Joint PD with quintic interpolation, eq. (11): for the joints in @c joints,
/// dtheta_ref = dtheta_des(t) + K (theta_des(t) - theta), theta_des from the phase-start
/// posture to @c goal over @c duration; joints not listed hold still, except the
/// @c attitude_joints (if attitude_joints[0] >= 0), which take the reactionless rates of
/// eq. (7) with w_b = 0 (Phase I of the paper). Indices are 0-based (joint k is theta(k)).
template <int D>
struct JointQuinticLawTpl {
  static constexpr const char* kKind = "joint_pd_quintic";
  static constexpr int kTaskDim = D;
  static constexpr int kRotDim = rotDimOfTask<D>();
  std::vector<int> joints;     ///< controlled joint indices (0-based)
  Eigen::VectorXd goal;        ///< final positions of the controlled joints [rad or m]
  double duration = 1.0;       ///< interpolation time [s]
  double gain = 3.0;           ///< K_ptheta [1/s]
  AttitudeJoints<D> attitude_joints = noAttitudeJoints();  ///< for eq. (7) (0-based); [0] = -1: none

  static AttitudeJoints<D> noAttitudeJoints() {
    AttitudeJoints<D> a;
    a.fill(-1);
    return a;
  }
  bool hasAttitudeJoints() const { return attitude_joints[0] >= 0; }
  TaskFrame taskFrame() const { return TaskFrame::Inertial; }
  /// The trajectory starts from the current posture of the controlled joints.
  PhaseState begin(const TaskTermsTpl<double, D>& terms) const {
    PhaseState x0(static_cast<Eigen::Index>(joints.size()));
    for (size_t i = 0; i < joints.size(); ++i) x0(static_cast<Eigen::Index>(i)) = terms.theta(joints[i]);
    return x0;
  }
  template <typename Scalar>
  void rates(const TaskTermsTpl<Scalar, D>& terms, const PhaseState& x0, const Scalar& t,
             TaskWorkspaceTpl<Scalar, D>& ws, Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    const int n = terms.nj();
    const int k = static_cast<int>(joints.size());
    RNSIM_CHECK_ARGUMENT_SIZE("JointQuinticLaw::rates", "phase state", x0.size(), k);
    auto p = ws.p.head(k), v = ws.v.head(k), a = ws.a.head(k);
    quinticTrajectory(x0, goal, duration, t, p, v, a);
    dtheta.setZero(n);
    for (int i = 0; i < k; ++i) dtheta(joints[i]) = v(i) + Scalar(gain) * (p(i) - terms.theta(joints[i]));
    if (hasAttitudeJoints()) {
      auto free = ws.free.head(n - kRotDim);
      for (int j = 0, c = 0; j < n; ++j)
        if (std::find(attitude_joints.begin(), attitude_joints.end(), j) == attitude_joints.end()) free(c++) = dtheta(j);
      splitJointRates<kRotDim>(terms.Hw, terms.Hwm, attitude_joints, free,
                               Eigen::Matrix<Scalar, kRotDim, 1>::Zero(), dtheta);
    }
  }
  const Eigen::Matrix<double, D, Eigen::Dynamic>& taskJacobian(const TaskTermsTpl<double, D>& terms,
                                                               TaskWorkspaceTpl<double, D>& ws) const {
    return farTaskJacobian(terms, ws);
  }
};

/// The joint PD + quintic law of Phase II, with the reaction wheel(s) holding the base
/// attitude (the plan's rw_attitude controller; the wheels are a property of the phase).
template <int D>
struct RwAttitudeLawTpl : JointQuinticLawTpl<D> {
  static constexpr const char* kKind = "rw_attitude";
};

/// Transposed-FAR PTP law, eq. (6): dtheta_ref = alpha(t) J_FAR^T K_v dx_e, with J and
/// dx_e in the target's frame (inertial, or {A} with the Jacobian of ^A x_e).
template <int D>
struct FarTransposeLawTpl {
  static constexpr const char* kKind = "far_transpose";
  static constexpr int kTaskDim = D;
  using Gain = Eigen::Matrix<double, D, D>;
  EndEffectorTargetTpl<D> target;
  Gain K_v = Gain::Identity() * 10.0;  ///< [m^-2 s^-1]
  double ramp_time = 0;                ///< alpha ramp [s], 0 = none

  TaskFrame taskFrame() const { return target.frame; }
  PhaseState begin(const TaskTermsTpl<double, D>&) const { return {}; }
  template <typename Scalar>
  void rates(const TaskTermsTpl<Scalar, D>& terms, const PhaseState&, const Scalar& t, TaskWorkspaceTpl<Scalar, D>& ws,
             Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    const auto& J = farTaskJacobian(terms, ws);
    const Eigen::Matrix<Scalar, D, 1> dx = target.error(terms) * quinticRamp(t, ramp_time);
    dtheta.resize(terms.nj());
    farTransposeRates(J, K_v.template cast<Scalar>(), dx, dtheta);
  }
  const Eigen::Matrix<double, D, Eigen::Dynamic>& taskJacobian(const TaskTermsTpl<double, D>& terms,
                                                               TaskWorkspaceTpl<double, D>& ws) const {
    return farTaskJacobian(terms, ws);
  }
};

/// Reactionless resolved-rate path law, eq. (4): the end-effector follows a straight
/// line from its position at the phase start to the target with quintic timing over
/// @c path_time, dtheta = pinv_lambda(J_FAR) (v_path + K (x_path - x_e)) + N z, where the
/// optional secondary task z = K_s (theta_s - theta) (a joint posture theta_s; @c posture
/// empty: the phase-start posture) is projected by N = P_RNS - pinv_lambda(J_FAR) J_FAR into
/// the part of the reaction null space that the path leaves free: H~_wm N = 0 (reactionless)
/// and J_FAR N = lambda^2 (J_FAR J_FAR^T + lambda^2 I)^-1 J_FAR (0 without damping: the path
/// is not disturbed). Off while @c posture_gain is 0. Inertial targets only.
template <int D>
struct RnsPinvLawTpl {
  static constexpr const char* kKind = "rns_pinv";
  static constexpr int kTaskDim = D;
  EndEffectorTargetTpl<D> target;  ///< end of the path (inertial frame)
  double path_time = 1.0;          ///< [s]
  double gain = 5.0;               ///< position feedback [1/s]
  double damping = 0.0;            ///< damped least-squares lambda [m]
  Eigen::VectorXd posture;         ///< secondary task's theta_s (dim n) [rad or m]; empty: the phase-start posture
  double posture_gain = 0.0;       ///< K_s [1/s]; 0: no secondary task

  TaskFrame taskFrame() const { return TaskFrame::Inertial; }
  /// The path starts at the current end-effector position; the state is [x_e (D), theta (n)].
  PhaseState begin(const TaskTermsTpl<double, D>& terms) const {
    if (target.frame != TaskFrame::Inertial) throw ControlError("rns_pinv takes inertial targets only");
    if (posture.size() != 0 && posture.size() != terms.nj())
      throw ControlError("rns_pinv: the secondary task's posture has " + std::to_string(posture.size()) +
                         " joints, the robot " + std::to_string(terms.nj()));
    PhaseState s(D + terms.nj());
    s << terms.x, terms.theta;
    return s;
  }
  template <typename Scalar>
  void rates(const TaskTermsTpl<Scalar, D>& terms, const PhaseState& start, const Scalar& t,
             TaskWorkspaceTpl<Scalar, D>& ws, Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    const int n = terms.nj();
    if (start.size() != D + n) throw ControlError("rns_pinv law evaluated without the phase state begin() returns");
    const auto& J = farTaskJacobian(terms, ws);
    const Eigen::Matrix<Scalar, D, 1> ve = pathVelocity(terms, start, t);
    dtheta.resize(n);
    rnsPinvRates(J, ve, Scalar(damping), dtheta);
    if (posture_gain > 0) {
      auto z = ws.p.head(n), Pz = ws.free.head(n), back = ws.v.head(n);
      for (int i = 0; i < n; ++i)
        z(i) = Scalar(posture_gain) * (Scalar(posture.size() ? posture(i) : start(D + i)) - terms.theta(i));
      Pz.noalias() = ws.P * z;
      const Eigen::Matrix<Scalar, D, 1> Jz = J * z;  // J_FAR z = J_FAR P z
      rnsPinvRates(J, Jz, Scalar(damping), back);
      dtheta += Pz - back;
    }
  }
  const Eigen::Matrix<double, D, Eigen::Dynamic>& taskJacobian(const TaskTermsTpl<double, D>& terms,
                                                               TaskWorkspaceTpl<double, D>& ws) const {
    return farTaskJacobian(terms, ws);
  }
  /// The commanded task velocity v_path + K (x_path - x_e). Pose tasks: the position as
  /// above, the orientation along the slerp R_path = exp(s(t) e0) R_0 (e0 the rotation
  /// vector of R_des R_0^T, s the quintic blend 0 -> 1) with angular velocity ds/dt e0,
  /// plus K orientationError(R_path, R_e).
  template <typename Scalar>
  Eigen::Matrix<Scalar, D, 1> pathVelocity(const TaskTermsTpl<Scalar, D>& terms, const PhaseState& start,
                                           const Scalar& t) const {
    constexpr int P = D == 6 ? 3 : D;  // the point's dimension
    Eigen::Matrix<Scalar, P, 1> p, v, a;
    quinticTrajectory(start.template head<P>(), target.position.template head<P>(), path_time, t, p, v, a);
    Eigen::Matrix<Scalar, D, 1> ve;
    ve.template head<P>() = v + Scalar(gain) * (p - terms.x.template head<P>());
    if constexpr (D == 6) {
      const Eigen::Matrix3d R0 = spatial::rotationVectorToMatrix<double>(start.template segment<3>(3));
      const Eigen::Vector3d e0 = orientationError<double>(target.orientation(), R0);
      Eigen::Matrix<Scalar, 1, 1> sp, sv, sa;
      quinticTrajectory(Eigen::Matrix<double, 1, 1>::Zero(), Eigen::Matrix<double, 1, 1>::Ones(), path_time, t, sp,
                        sv, sa);
      const Eigen::Matrix<Scalar, 3, 1> es = e0.template cast<Scalar>() * sp(0);
      const Eigen::Matrix<Scalar, 3, 3> Rpath = spatial::rotationVectorToMatrix<Scalar>(es) * R0.template cast<Scalar>();
      ve.template tail<3>() = e0.template cast<Scalar>() * sv(0) +
                              Scalar(gain) * spatial::matrixToRotationVector<Scalar>((Rpath * terms.R.transpose()).eval());
    }
    return ve;
  }
};

/// Split-joint PTP law, eq. (8): dtheta_free = alpha(t) K_p J^^T dx_e, the attitude
/// joints from eq. (7) with w_b = 0; J^ = J G with J and dx_e in the target's frame.
template <int D>
struct SplitPtpLawTpl {
  static constexpr const char* kKind = "split_ptp";
  static constexpr int kTaskDim = D;
  static constexpr int kRotDim = rotDimOfTask<D>();
  EndEffectorTargetTpl<D> target;
  AttitudeJoints<D> attitude_joints = firstJoints();  ///< joints that absorb the reaction (0-based)
  double K_p = 10.0;                                   ///< [m^-2 s^-1]
  double ramp_time = 2.0;                              ///< alpha ramp [s], 0 = none

  static AttitudeJoints<D> firstJoints() {
    AttitudeJoints<D> a;
    for (int k = 0; k < kRotDim; ++k) a[k] = k;
    return a;
  }
  TaskFrame taskFrame() const { return target.frame; }
  PhaseState begin(const TaskTermsTpl<double, D>&) const { return {}; }

  /// G of eq. (7) into ws.G (g_w into ws.gw) and J^ (D x (n-R)) into ws.J_split; returns J^.
  template <typename Scalar>
  const Eigen::Matrix<Scalar, D, Eigen::Dynamic>& maps(const TaskTermsTpl<Scalar, D>& terms,
                                                       TaskWorkspaceTpl<Scalar, D>& ws) const {
    splitJointMap<kRotDim>(terms.Hw, terms.Hwm, attitude_joints, ws.G, ws.gw);
    splitJacobian(terms.J, ws.G, ws.J_split);
    return ws.J_split;
  }
  template <typename Scalar>
  void rates(const TaskTermsTpl<Scalar, D>& terms, const PhaseState&, const Scalar& t, TaskWorkspaceTpl<Scalar, D>& ws,
             Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    maps(terms, ws);
    dtheta.resize(terms.nj());
    splitPtpRates(ws.J_split, ws.G, Scalar(K_p), quinticRamp(t, ramp_time), target.error(terms), dtheta);
  }
  const Eigen::Matrix<double, D, Eigen::Dynamic>& taskJacobian(const TaskTermsTpl<double, D>& terms,
                                                               TaskWorkspaceTpl<double, D>& ws) const {
    return maps(terms, ws);
  }
};

/// Reactionless joint-space PTP: dtheta = P_RNS K e, e = theta_des - theta on the
/// controlled joints (goal not NaN) and 0 on the others. P_RNS projects onto the null
/// space of H~_wm (eq. 3), so H~_wm dtheta = 0. With V = |e|^2 / 2 and K > 0,
/// dV/dt = -K e^T P e <= 0 (P symmetric and idempotent): the posture error never grows;
/// it stops decreasing only where P e = 0, i.e. where e lies in the row space of H~_wm.
template <int D>
struct RnsJointPtpLawTpl {
  static constexpr const char* kKind = "rns_joint_ptp";
  static constexpr int kTaskDim = D;
  Eigen::VectorXd goal;  ///< theta_des (dim n) [rad or m], NaN for free joints
  double gain = 1.0;     ///< K [1/s]

  TaskFrame taskFrame() const { return TaskFrame::Inertial; }
  PhaseState begin(const TaskTermsTpl<double, D>&) const { return {}; }
  template <typename Scalar>
  void rates(const TaskTermsTpl<Scalar, D>& terms, const PhaseState&, const Scalar&, TaskWorkspaceTpl<Scalar, D>& ws,
             Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    const int n = terms.nj();
    rnsProjector(terms.Hwm, ws.P, ws.U);
    for (int i = 0; i < n; ++i)
      ws.p(i) = std::isnan(goal(i)) ? Scalar(0) : Scalar(gain) * (Scalar(goal(i)) - terms.theta(i));
    dtheta.resize(n);
    dtheta.noalias() = ws.P * ws.p;
  }
  const Eigen::Matrix<double, D, Eigen::Dynamic>& taskJacobian(const TaskTermsTpl<double, D>& terms,
                                                               TaskWorkspaceTpl<double, D>& ws) const {
    return farTaskJacobian(terms, ws);
  }
};

/// The planar laws (task dimension 2, one attitude joint).
using HoldLaw = HoldLawTpl<2>;
using JointQuinticLaw = JointQuinticLawTpl<2>;
using RwAttitudeLaw = RwAttitudeLawTpl<2>;
using FarTransposeLaw = FarTransposeLawTpl<2>;
using RnsPinvLaw = RnsPinvLawTpl<2>;
using SplitPtpLaw = SplitPtpLawTpl<2>;
using RnsJointPtpLaw = RnsJointPtpLawTpl<2>;

namespace spatial {
/// The spatial laws under the planar names: end-effector position tasks (task dimension
/// 3), three attitude joints.
using rnsim::SpatialTerms;
using rnsim::SpatialTermsTpl;
template <typename Scalar>
using LawWorkspaceTpl = rnsim::LawWorkspaceTpl<Scalar, 3, 3>;
using LawWorkspace = LawWorkspaceTpl<double>;
using EndEffectorTarget = EndEffectorTargetTpl<3>;
using HoldLaw = HoldLawTpl<3>;
using JointQuinticLaw = JointQuinticLawTpl<3>;
using RwAttitudeLaw = RwAttitudeLawTpl<3>;
using FarTransposeLaw = FarTransposeLawTpl<3>;
using RnsPinvLaw = RnsPinvLawTpl<3>;
using SplitPtpLaw = SplitPtpLawTpl<3>;
using RnsJointPtpLaw = RnsJointPtpLawTpl<3>;
/// Pose tasks (task dimension 6: position and orientation, J_FAR 6 x n): eqs. (4), (6), (8).
using PoseTarget = EndEffectorTargetTpl<6>;
template <typename Scalar>
using PoseWorkspaceTpl = rnsim::LawWorkspaceTpl<Scalar, 6, 3>;
using PoseFarTransposeLaw = FarTransposeLawTpl<6>;
using PoseRnsPinvLaw = RnsPinvLawTpl<6>;
using PoseSplitPtpLaw = SplitPtpLawTpl<6>;
}  // namespace spatial

}  // namespace rnsim
