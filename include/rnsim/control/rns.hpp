/// @file
/// Reaction null space (RNS) projector, FAR Jacobian and the laws built on them
/// (PAPER.md eqs. 3-6; Nenchev, Umetani & Yoshida 1992). Scalar-templated, closed form
/// (no SVD), so they run with float and Dual<double> too.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "rnsim/check.hpp"
#include "rnsim/errors.hpp"

namespace rnsim {

/// Reaction null-space projector of eq. (3): P_RNS = I - pinv(m~wm) m~wm, for the
/// coupling inertia row @p mwm (1 x n). For a row vector pinv(m) = m^T / (m m^T), so
/// P = I - m^T m / |m|^2 (symmetric, idempotent, P m^T = 0). Writes P (n x n).
/// If m~wm = 0 every joint motion is reactionless and P = I.
template <typename DM, typename DP>
void rnsProjector(const Eigen::MatrixBase<DM>& mwm, const Eigen::MatrixBase<DP>& P_out) {
  using Scalar = typename DM::Scalar;
  auto& P = const_cast<Eigen::MatrixBase<DP>&>(P_out);
  const Eigen::Index n = mwm.size();
  RNSIM_CHECK_ARGUMENT_SIZE("rnsProjector", "P (rows)", P.rows(), n);
  RNSIM_CHECK_ARGUMENT_SIZE("rnsProjector", "P (cols)", P.cols(), n);
  const Scalar m2 = mwm.squaredNorm();
  P.setIdentity();
  if (m2 > Scalar(0))
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) P(i, j) -= mwm(i) * mwm(j) / m2;
}

/// FAR (Fixed-Attitude-Restricted) Jacobian of eq. (5): J_FAR = J_v P_RNS (2 x n).
/// @p Jv (2 x n) maps joint rates to end-effector velocity with the base attitude held
/// and base translation eliminated (the theta columns of reducedEndEffectorJacobian).
template <typename DJ, typename DP, typename DO>
void farJacobian(const Eigen::MatrixBase<DJ>& Jv, const Eigen::MatrixBase<DP>& P,
                 const Eigen::MatrixBase<DO>& J_out) {
  RNSIM_CHECK_ARGUMENT_SIZE("farJacobian", "P (rows)", P.rows(), Jv.cols());
  const_cast<Eigen::MatrixBase<DO>&>(J_out).noalias() = Jv * P;
}

/// Damped least-squares inverse applied to a 2-vector: J^T (J J^T + lambda^2 I)^-1 v.
/// With lambda = 0 and J of full row rank this is pinv(J) v. Throws ControlError if
/// J J^T + lambda^2 I is singular (lambda = 0 at a singular posture).
template <typename DJ, typename DV, typename DO>
void dampedPinvApply(const Eigen::MatrixBase<DJ>& J, const Eigen::MatrixBase<DV>& v,
                     typename DJ::Scalar lambda, const Eigen::MatrixBase<DO>& out_) {
  using Scalar = typename DJ::Scalar;
  using std::abs;
  auto& out = const_cast<Eigen::MatrixBase<DO>&>(out_);
  RNSIM_CHECK_ARGUMENT_SIZE("dampedPinvApply", "J (rows)", J.rows(), 2);
  RNSIM_CHECK_ARGUMENT_SIZE("dampedPinvApply", "v", v.size(), 2);
  Eigen::Matrix<Scalar, 2, 2> A = J * J.transpose();
  A(0, 0) += lambda * lambda;
  A(1, 1) += lambda * lambda;
  const Scalar det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
  const Scalar scale = A(0, 0) * A(1, 1) + A(0, 1) * A(1, 0) + Scalar(1e-300);
  if (!(abs(det) > Scalar(1e-14) * abs(scale)))
    throw ControlError("FAR Jacobian is singular (det(J J^T) = 0): use a damping factor or another law");
  Eigen::Matrix<Scalar, 2, 1> w;
  w(0) = (A(1, 1) * v(0) - A(0, 1) * v(1)) / det;
  w(1) = (-A(1, 0) * v(0) + A(0, 0) * v(1)) / det;
  out.noalias() = J.transpose() * w;
}

/// Reactionless resolved-rate law of eq. (4): dtheta = pinv(J_FAR) v_e, with optional
/// damped least squares (@p lambda > 0) so it degrades gracefully near singularities.
/// The result lies in the range of J_FAR^T = P J_v^T, hence in the RNS.
template <typename DJ, typename DV, typename DO>
void rnsPinvRates(const Eigen::MatrixBase<DJ>& J_far, const Eigen::MatrixBase<DV>& v_e,
                  typename DJ::Scalar lambda, const Eigen::MatrixBase<DO>& dtheta) {
  dampedPinvApply(J_far, v_e, lambda, dtheta);
}

/// Transposed-FAR PTP law of eq. (6): dtheta_ref = J_FAR^T K_v dx_e. @p K_v is a 2 x 2
/// Cartesian gain (the paper's scalar K_v is K_v I). A joint-space gain matrix in front
/// of J_FAR^T would leave the reaction null space unless it commutes with P_RNS, so the
/// gain acts on the error instead.
template <typename DJ, typename DK, typename DX, typename DO>
void farTransposeRates(const Eigen::MatrixBase<DJ>& J_far, const Eigen::MatrixBase<DK>& K_v,
                       const Eigen::MatrixBase<DX>& dx, const Eigen::MatrixBase<DO>& dtheta) {
  const_cast<Eigen::MatrixBase<DO>&>(dtheta).noalias() = J_far.transpose() * (K_v * dx);
}

}  // namespace rnsim
