/// @file
/// Joint servo for the dynamic simulation (CONVENTIONS.md, "joint servo"): computed
/// torque on the reduced dynamics of eq. (1), tracking a joint-rate command.
#pragma once

#include <Eigen/Core>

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

}  // namespace rnsim
