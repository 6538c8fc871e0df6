/// @file
/// Joint servo for the dynamic simulation (CONVENTIONS.md, "joint servo"): computed
/// torque on the reduced dynamics of eq. (1), tracking a joint-rate command.
#pragma once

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
