/// @file
/// Reaction-wheel attitude control for phases where reactionless motion is not used
/// (PAPER.md Phase II; gains per CONVENTIONS.md).
#pragma once

#include <Eigen/Core>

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
