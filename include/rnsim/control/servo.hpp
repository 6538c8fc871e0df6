/// @file
/// Joint servo for the dynamic simulation (CONVENTIONS.md, "joint servo"): computed
/// torque on the reduced dynamics of eq. (1), tracking a joint-rate command.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "rnsim/math/dual.hpp"

namespace rnsim {

/// Default servo time constant T_s [s].
constexpr double kDefaultServoTimeConstant = 0.02;

/// Commanded joint acceleration a = d/dt(dtheta_ref) + (dtheta_ref - dtheta) / T_s.
/// @p ddtheta_ref_ff is the exact time derivative of the command along the motion.
template <typename D1, typename D2, typename D3, typename DO>
void servoAcceleration(const Eigen::MatrixBase<D1>& dtheta_ref, const Eigen::MatrixBase<D2>& ddtheta_ref_ff,
                       const Eigen::MatrixBase<D3>& dtheta, double T_s, const Eigen::MatrixBase<DO>& a) {
  const_cast<Eigen::MatrixBase<DO>&>(a) = ddtheta_ref_ff + (dtheta_ref - dtheta) / T_s;
}

/// Joint torques that realise joint accelerations @p a under eq. (1) with wheel torque
/// @p tau_rw: dw_b = (tau_rw - c~w - m~wm a) / m~w, tau_m = m~wm^T dw_b + M~m a + c~m.
/// @p Ht, @p ct from reducedDynamics. Writes tau_m (n); returns dw_b.
template <typename DH, typename DC, typename DA, typename DT>
typename DH::Scalar computedTorque(const Eigen::MatrixBase<DH>& Ht, const Eigen::MatrixBase<DC>& ct,
                                   const typename DH::Scalar& tau_rw, const Eigen::MatrixBase<DA>& a,
                                   const Eigen::MatrixBase<DT>& tau_m) {
  using Scalar = typename DH::Scalar;
  const Eigen::Index n = a.size();
  const Scalar dwb = (tau_rw - ct(0) - Ht.row(0).tail(n).dot(a)) / Ht(0, 0);
  auto& t = const_cast<Eigen::MatrixBase<DT>&>(tau_m);
  t.noalias() = Ht.col(0).tail(n) * dwb + Ht.bottomRightCorner(n, n) * a;
  t += ct.tail(n);
  return dwb;
}

/// Spatial form of computedTorque: the base's angular rows of the reduced equations with
/// base moment @p n_b (3, base frame: the wheels' reaction): dw_b = H~_w^-1 (n_b - c~_w -
/// H~_wm a), tau_m = H~_mw dw_b + H~_mm a + c~_m. @p Ht (3 + n square), @p ct (3 + n) from
/// spatial::reducedDynamics. Writes tau_m (n); returns dw_b (base frame) [rad/s^2].
template <typename DH, typename DC, typename DN, typename DA, typename DT>
Eigen::Matrix<typename DH::Scalar, 3, 1> computedTorque(const Eigen::MatrixBase<DH>& Ht, const Eigen::MatrixBase<DC>& ct,
                                                        const Eigen::MatrixBase<DN>& n_b, const Eigen::MatrixBase<DA>& a,
                                                        const Eigen::MatrixBase<DT>& tau_m) {
  using Scalar = typename DH::Scalar;
  const Eigen::Index n = a.size();
  const Eigen::Matrix<Scalar, 3, 3> Hw = Ht.template topLeftCorner<3, 3>();
  const Eigen::Matrix<Scalar, 3, 1> rhs = n_b - ct.template head<3>() - Ht.topRightCorner(3, n) * a;
  const Eigen::Matrix<Scalar, 3, 1> dwb = Hw.ldlt().solve(rhs);
  auto& t = const_cast<Eigen::MatrixBase<DT>&>(tau_m);
  t.noalias() = Ht.bottomLeftCorner(n, 3) * dwb + Ht.bottomRightCorner(n, n) * a;
  t += ct.tail(n);
  return dwb;
}

/// Row 1 of eq. (1) (the base's angular row) from H~ evaluated in Dual<double> with the
/// derivative seeded along the motion rdot = [w_b, dtheta] (as the simulator's
/// feed-forward pass leaves it). Writes m~w into @p mw and m~wm (n) into @p mwm; returns
/// c~w. H~ does not depend on phi_b (rotating the whole system about its CoM changes no
/// inertia), so the Lagrangian c~w = sum_j d/dt(H~_wj) rdot_j - 1/2 rdot^T (dH~/dphi_b)
/// rdot is its first sum, and the Dual part of H~ is d/dt(H~). Avoids a second,
/// velocity-level pass in double when only this row is needed.
template <typename DH, typename DR, typename DM>
double angularRowFromDual(const Eigen::MatrixBase<DH>& Ht_dual, const Eigen::MatrixBase<DR>& rdot, double& mw,
                          const Eigen::MatrixBase<DM>& mwm_out) {
  auto& mwm = const_cast<Eigen::MatrixBase<DM>&>(mwm_out);
  const Eigen::Index n = rdot.size() - 1;
  mw = Ht_dual(0, 0).v;
  double cw = Ht_dual(0, 0).d * rdot(0);
  for (Eigen::Index j = 0; j < n; ++j) {
    mwm(j) = Ht_dual(0, 1 + j).v;
    cw += Ht_dual(0, 1 + j).d * rdot(1 + j);
  }
  return cw;
}

}  // namespace rnsim
