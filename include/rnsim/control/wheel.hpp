/// @file
/// Reaction-wheel attitude control for phases where reactionless motion is not used
/// (PAPER.md Phase II; gains per CONVENTIONS.md): the planar wheel, and the three-axis law
/// for N wheels of a spatial robot (feed-forward of the reaction, PD on the attitude error,
/// pseudo-inverse allocation; the simulator saturates per wheel).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>

#include "rnsim/errors.hpp"

namespace rnsim {

/// Wheel law parameters. Defaults are CONVENTIONS.md's.
struct WheelParams {
  double kp = 1.0;       ///< attitude gain Kp_b [1/s^2]
  double kd = 2.0;       ///< rate gain Kd_b [1/s]
  double tau_max = 1.0;  ///< torque limit |tau_RW| <= tau_max [N m]
  double phi_ref = 0.0;  ///< attitude to hold [rad]
};

/// Output of wheelTorque.
template <typename Scalar>
struct WheelCommand {
  Scalar tau;           ///< saturated torque on the base [N m]
  Scalar unsaturated;   ///< what the law asked for [N m]
  bool saturated;       ///< |unsaturated| > tau_max
};

/// Reaction torque the joint motion induces on the base, i.e. the wheel torque that
/// keeps dw_b = 0 under joint accelerations @p ddtheta, from row 1 of eq. (1):
/// m~wm ddtheta + c~w. @p mwm: m~wm (1 x n), @p cw: c~w.
template <typename DM, typename DA>
typename DM::Scalar wheelFeedForward(const Eigen::MatrixBase<DM>& mwm, const typename DM::Scalar& cw,
                                     const Eigen::MatrixBase<DA>& ddtheta) {
  return mwm.dot(ddtheta) + cw;
}

/// tau_RW = ff - m~w (Kp (phi_b - phi_ref) + Kd w_b), saturated at +-tau_max
/// (CONVENTIONS.md). With the feed-forward the closed loop is dw_b = -Kp phi - Kd w
/// until the limit is reached.
template <typename Scalar>
WheelCommand<Scalar> wheelTorque(const Scalar& mw, const Scalar& ff, const Scalar& phi, const Scalar& wb,
                                 const WheelParams& p) {
  const Scalar u = ff - mw * (Scalar(p.kp) * (phi - Scalar(p.phi_ref)) + Scalar(p.kd) * wb);
  WheelCommand<Scalar> c{u, u, false};
  if (u > Scalar(p.tau_max)) {
    c.tau = Scalar(p.tau_max);
    c.saturated = true;
  } else if (u < Scalar(-p.tau_max)) {
    c.tau = Scalar(-p.tau_max);
    c.saturated = true;
  }
  return c;
}

}  // namespace rnsim

namespace rnsim {

/// Three-axis wheel law parameters (CONVENTIONS.md's gains).
struct WheelAttitudeParams {
  double kp = 1.0;  ///< attitude gain [1/s^2]
  double kd = 2.0;  ///< rate gain [1/s]
};

/// The moment the wheels must put on the base (base frame) so that the base follows
/// dw_b = -kp e - kd w_b: u = H~_w (-kp e - kd w_b) + H~_wm a + c~_w, the second and third
/// terms the feed-forward of the reaction the joint accelerations @p a induce (the angular
/// rows of the reduced equations, spatial::reducedDynamics). @p e: attitude error as a
/// rotation vector (shortest rotation from the attitude to hold to the attitude, base
/// frame) [rad]. Closed loop (no saturation): e'' + kd e' + kp e = 0 to first order.
template <typename DH, typename DC, typename DA>
Eigen::Vector3d wheelAttitudeMoment(const Eigen::MatrixBase<DH>& Ht, const Eigen::MatrixBase<DC>& ct,
                                    const Eigen::MatrixBase<DA>& a, const Eigen::Vector3d& e, const Eigen::Vector3d& w_b,
                                    const WheelAttitudeParams& p) {
  const Eigen::Index n = a.size();
  Eigen::Vector3d u = Ht.template topLeftCorner<3, 3>() * (-p.kp * e - p.kd * w_b);
  u.noalias() += Ht.topRightCorner(3, n) * a;
  u += ct.template head<3>();
  return u;
}

/// Minimum-norm wheel torques for a required axis torque: A tau = @p m (A: the wheel axes,
/// 3 x N, base frame), tau = A^T (A A^T)^-1 m (a 4-wheel pyramid: the pseudo-inverse).
/// Writes @p tau (N). Throws ControlError when the axes do not span 3-D space.
template <typename DA, typename DT>
void allocateWheelTorques(const Eigen::MatrixBase<DA>& A, const Eigen::Vector3d& m, const Eigen::MatrixBase<DT>& tau_out) {
  auto& tau = const_cast<Eigen::MatrixBase<DT>&>(tau_out);
  const Eigen::Matrix3d AAt = A * A.transpose();
  const Eigen::LDLT<Eigen::Matrix3d> f(AAt);
  if (f.info() != Eigen::Success || !(std::abs(AAt.determinant()) > 1e-12 * std::pow(AAt.trace() / 3, 3)))
    throw ControlError("reaction wheels: their axes do not span 3-D space, so they cannot hold a 3-axis attitude");
  tau.noalias() = A.transpose() * f.solve(m);
}

}  // namespace rnsim
