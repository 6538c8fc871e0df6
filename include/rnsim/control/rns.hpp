/// @file
/// Reaction null space (RNS) projector, FAR Jacobian and the laws built on them
/// (PAPER.md eqs. 3-6; Nenchev, Umetani & Yoshida 1992). Scalar-templated, closed form
/// (no SVD), so they run with float and Dual<double> too.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "rnsim/check.hpp"
#include "rnsim/errors.hpp"
#include "rnsim/math/dual.hpp"

namespace rnsim {

/// Relative tolerance of the rank of H~_wm in rnsProjector: a row whose part outside the
/// span of the rows taken before is at most this times the largest row norm adds no
/// constraint (a planar robot's x and y rows in 3D are zero).
constexpr double kRnsRankTolerance = 1e-10;

/// Reaction null-space projector of eq. (3): P_RNS = I - pinv(H~_wm) H~_wm, for the
/// coupling inertia @p mwm (R x n: R = 1 planar, 3 spatial). Writes P (n x n), symmetric
/// and idempotent, with H~_wm P = 0; returns the rank r of H~_wm (the RNS has dimension
/// n - r). One row (planar): pinv(m) = m^T / (m m^T), P = I - m^T m / |m|^2. Several
/// rows: P = I - Q^T Q with Q an orthonormal basis of the row space, from Gram-Schmidt
/// with pivoting (largest remaining row first; rows within kRnsRankTolerance of the span
/// are dropped), in @p scratch (n x R, any contents). Closed form, so Dual-evaluable.
/// If H~_wm = 0 every joint motion is reactionless and P = I.
template <typename DM, typename DP, typename DS>
int rnsProjector(const Eigen::MatrixBase<DM>& mwm, const Eigen::MatrixBase<DP>& P_out,
                 const Eigen::MatrixBase<DS>& scratch) {
  using Scalar = typename DM::Scalar;
  using std::sqrt;
  auto& P = const_cast<Eigen::MatrixBase<DP>&>(P_out);
  const Eigen::Index n = mwm.cols(), R = mwm.rows();
  RNSIM_CHECK_ARGUMENT_SIZE("rnsProjector", "P (rows)", P.rows(), n);
  RNSIM_CHECK_ARGUMENT_SIZE("rnsProjector", "P (cols)", P.cols(), n);
  P.setIdentity();
  if (R == 1) {
    const Scalar m2 = mwm.squaredNorm();
    if (!(m2 > Scalar(0))) return 0;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) P(i, j) -= mwm(0, i) * mwm(0, j) / m2;
    return 1;
  }
  auto& U = const_cast<Eigen::MatrixBase<DS>&>(scratch);
  RNSIM_CHECK_ARGUMENT_SIZE("rnsProjector", "scratch (rows)", U.rows(), n);
  RNSIM_CHECK_ARGUMENT_SIZE("rnsProjector", "scratch (cols)", U.cols(), R);
  U = mwm.transpose();
  double scale2 = 0;  // largest squared row norm
  for (Eigen::Index i = 0; i < R; ++i) scale2 = std::max(scale2, static_cast<double>(value(U.col(i).squaredNorm())));
  int rank = 0;
  for (Eigen::Index step = 0; step < R; ++step) {
    Eigen::Index best = step;  // pivot: the largest residual among the rows not yet taken
    for (Eigen::Index i = step + 1; i < R; ++i)
      if (value(U.col(i).squaredNorm()) > value(U.col(best).squaredNorm())) best = i;
    const Scalar r2 = U.col(best).squaredNorm();
    if (!(value(r2) > kRnsRankTolerance * kRnsRankTolerance * scale2)) break;
    U.col(best).swap(U.col(step));
    U.col(step) /= sqrt(r2);
    for (Eigen::Index i = step + 1; i < R; ++i) U.col(i) -= U.col(step).dot(U.col(i)) * U.col(step);
    ++rank;
  }
  for (int k = 0; k < rank; ++k)
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) P(i, j) -= U(i, k) * U(j, k);
  return rank;
}

/// rnsProjector with its own scratch (allocates for R > 1; the laws pass a workspace's).
template <typename DM, typename DP>
int rnsProjector(const Eigen::MatrixBase<DM>& mwm, const Eigen::MatrixBase<DP>& P_out) {
  Eigen::Matrix<typename DM::Scalar, Eigen::Dynamic, Eigen::Dynamic> U(mwm.rows() == 1 ? 0 : mwm.cols(), mwm.rows());
  return rnsProjector(mwm, P_out, U);
}

/// FAR (Fixed-Attitude-Restricted) Jacobian of eq. (5): J_FAR = J_v P_RNS (D x n).
/// @p Jv (D x n) maps joint rates to end-effector velocity with the base attitude held
/// and base translation eliminated (the theta columns of reducedEndEffectorJacobian, or
/// of the spatial reducedFrameJacobian's position rows).
template <typename DJ, typename DP, typename DO>
void farJacobian(const Eigen::MatrixBase<DJ>& Jv, const Eigen::MatrixBase<DP>& P,
                 const Eigen::MatrixBase<DO>& J_out) {
  RNSIM_CHECK_ARGUMENT_SIZE("farJacobian", "P (rows)", P.rows(), Jv.cols());
  const_cast<Eigen::MatrixBase<DO>&>(J_out).noalias() = Jv * P;
}

/// Damped least-squares inverse applied to a task vector (D = 2, 3 or 6, fixed at compile
/// time): J^T (J J^T + lambda^2 I)^-1 v. With lambda = 0 and J of full row rank this is
/// pinv(J) v. The D x D system is solved by an LDL^T factorisation (Cholesky without
/// square roots: backward stable for the symmetric positive semi-definite J J^T + lambda^2 I,
/// so J (the result) equals v to about eps cond(J J^T)), closed form, so Dual-evaluable.
/// Throws ControlError if J J^T + lambda^2 I is singular (lambda = 0 at a singular posture):
/// det / (product of its diagonal) <= 1e-14.
template <typename DJ, typename DV, typename DO>
void dampedPinvApply(const Eigen::MatrixBase<DJ>& J, const Eigen::MatrixBase<DV>& v,
                     typename DJ::Scalar lambda, const Eigen::MatrixBase<DO>& out_) {
  using Scalar = typename DJ::Scalar;
  constexpr int D = DJ::RowsAtCompileTime;
  static_assert(D >= 1, "dampedPinvApply: the task dimension must be fixed at compile time");
  auto& out = const_cast<Eigen::MatrixBase<DO>&>(out_);
  RNSIM_CHECK_ARGUMENT_SIZE("dampedPinvApply", "v", v.size(), D);
  Eigen::Matrix<Scalar, D, D> A = J * J.transpose();
  for (int i = 0; i < D; ++i) A(i, i) += lambda * lambda;
  Eigen::Matrix<Scalar, D, D> L = Eigen::Matrix<Scalar, D, D>::Identity();  // A = L diag(d) L^T
  Eigen::Matrix<Scalar, D, 1> d, w;
  Scalar ratio(1);  // det(A) / prod A(i, i): 1 for a diagonal A, 0 for a singular one
  for (int j = 0; j < D; ++j) {
    d(j) = A(j, j);
    for (int k = 0; k < j; ++k) d(j) -= L(j, k) * L(j, k) * d(k);
    if (!(d(j) > Scalar(0)) || !(A(j, j) > Scalar(0)))
      throw ControlError("FAR Jacobian is singular (det(J J^T) = 0): use a damping factor or another law");
    ratio *= d(j) / A(j, j);
    for (int i = j + 1; i < D; ++i) {
      L(i, j) = A(i, j);
      for (int k = 0; k < j; ++k) L(i, j) -= L(i, k) * L(j, k) * d(k);
      L(i, j) /= d(j);
    }
  }
  if (!(ratio > Scalar(1e-14)))
    throw ControlError("FAR Jacobian is singular (det(J J^T) = 0): use a damping factor or another law");
  for (int i = 0; i < D; ++i) {  // L y = v, then diag(d) L^T w = y
    w(i) = v(i);
    for (int k = 0; k < i; ++k) w(i) -= L(i, k) * w(k);
  }
  for (int i = D - 1; i >= 0; --i) {
    w(i) /= d(i);
    for (int k = i + 1; k < D; ++k) w(i) -= L(k, i) * w(k);
  }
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

/// Transposed-FAR PTP law of eq. (6): dtheta_ref = J_FAR^T K_v dx_e. @p K_v is a D x D
/// Cartesian gain (the paper's scalar K_v is K_v I). A joint-space gain matrix in front
/// of J_FAR^T would leave the reaction null space unless it commutes with P_RNS, so the
/// gain acts on the error instead.
template <typename DJ, typename DK, typename DX, typename DO>
void farTransposeRates(const Eigen::MatrixBase<DJ>& J_far, const Eigen::MatrixBase<DK>& K_v,
                       const Eigen::MatrixBase<DX>& dx, const Eigen::MatrixBase<DO>& dtheta) {
  const_cast<Eigen::MatrixBase<DO>&>(dtheta).noalias() = J_far.transpose() * (K_v * dx);
}

}  // namespace rnsim
