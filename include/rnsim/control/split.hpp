/// @file
/// Split-joint reactionless rates (PAPER.md eq. 7) and the split PTP law (eq. 8): one
/// "attitude joint" absorbs the reaction, the remaining ("free") joints move the
/// end-effector.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "rnsim/check.hpp"
#include "rnsim/errors.hpp"
#include "rnsim/io/format.hpp"
#include "rnsim/math/dual.hpp"

namespace rnsim {

/// Default threshold on |m~wm_a| / |m~wm| below which the attitude joint is considered
/// unable to absorb the reaction (eq. 7 would divide by ~0).
constexpr double kSplitConditionThreshold = 1e-6;

/// The linear map of eq. (7): dtheta = g_w w_b + G dtheta_free.
/// @p mw: m~w; @p mwm: m~wm (1 x n); @p a: attitude joint index. Writes G (n x (n-1);
/// column k is free joint k in increasing joint order skipping a) and g_w (n). Throws
/// ControlError when |m~wm_a| <= threshold |m~wm| instead of dividing by it.
template <typename Scalar, typename DM, typename DG, typename DW>
void splitJointMap(const Scalar& mw, const Eigen::MatrixBase<DM>& mwm, int a,
                   const Eigen::MatrixBase<DG>& G_out, const Eigen::MatrixBase<DW>& gw_out,
                   double threshold = kSplitConditionThreshold) {
  using std::abs;
  using std::sqrt;
  auto& G = const_cast<Eigen::MatrixBase<DG>&>(G_out);
  auto& gw = const_cast<Eigen::MatrixBase<DW>&>(gw_out);
  const int n = static_cast<int>(mwm.size());
  if (a < 0 || a >= n)
    throw ControlError("split-joint law: attitude joint index " + std::to_string(a) + " out of range [0, " +
                       std::to_string(n - 1) + "]");
  RNSIM_CHECK_ARGUMENT_SIZE("splitJointMap", "G (rows)", G.rows(), n);
  RNSIM_CHECK_ARGUMENT_SIZE("splitJointMap", "G (cols)", G.cols(), n - 1);
  RNSIM_CHECK_ARGUMENT_SIZE("splitJointMap", "g_w", gw.size(), n);
  const Scalar ma = mwm(a);
  const Scalar norm = sqrt(mwm.squaredNorm());
  using std::isfinite;
  if (!isfinite(static_cast<double>(value(norm))))
    throw ControlError("split-joint law: m~wm is not finite (|m~wm| = " + formatNumber(static_cast<double>(value(norm)), 6) +
                       "): the state or the model's masses and inertias overflowed");
  if (!(abs(ma) > Scalar(threshold) * norm))
    throw ControlError("split-joint law: m~wm of the attitude joint is " + formatNumber(static_cast<double>(value(ma)), 6) +
                       " kg m^2 (|m~wm| = " + formatNumber(static_cast<double>(value(norm)), 6) +
                       "): the attitude joint cannot absorb the reaction at this posture");
  G.setZero();  // caller sizes G (n x n-1) and g_w (n)
  gw.setZero();
  gw(a) = -mw / ma;
  for (int j = 0, k = 0; j < n; ++j) {
    if (j == a) continue;
    G(a, k) = -mwm(j) / ma;
    G(j, k) = Scalar(1);
    ++k;
  }
}

/// Reactionless joint rates of eq. (7) with w_b = @p wb: the attitude joint's rate from
/// the free joints' rates @p dtheta_free (dim n-1). Writes dtheta (n).
template <typename Scalar, typename DM, typename DF, typename DO>
void splitJointRates(const Scalar& mw, const Eigen::MatrixBase<DM>& mwm, int a,
                     const Eigen::MatrixBase<DF>& dtheta_free, const Scalar& wb,
                     const Eigen::MatrixBase<DO>& dtheta_out) {
  using std::abs;
  auto& dtheta = const_cast<Eigen::MatrixBase<DO>&>(dtheta_out);
  const int n = static_cast<int>(mwm.size());
  if (a < 0 || a >= n)
    throw ControlError("split-joint law: attitude joint index " + std::to_string(a) + " out of range [0, " +
                       std::to_string(n - 1) + "]");
  RNSIM_CHECK_ARGUMENT_SIZE("splitJointRates", "dtheta_free", dtheta_free.size(), n - 1);
  RNSIM_CHECK_ARGUMENT_SIZE("splitJointRates", "dtheta", dtheta.size(), n);
  const Scalar ma = mwm(a);
  if (!(abs(ma) > Scalar(kSplitConditionThreshold) * mwm.norm()))
    throw ControlError("split-joint law: m~wm of the attitude joint is ~0: it cannot absorb the reaction");
  Scalar s = mw * wb;
  for (int j = 0, k = 0; j < n; ++j) {
    if (j == a) continue;
    dtheta(j) = dtheta_free(k);
    s += mwm(j) * dtheta_free(k);
    ++k;
  }
  dtheta(a) = -s / ma;
}

/// Split Jacobian J^ of eq. (8) (2 x (n-1)): end-effector velocity per free-joint rate,
/// including the induced attitude-joint motion of (7) (w_b = 0) and the base
/// translation (through @p Jv, the theta columns of reducedEndEffectorJacobian).
template <typename DJ, typename DG, typename DO>
void splitJacobian(const Eigen::MatrixBase<DJ>& Jv, const Eigen::MatrixBase<DG>& G,
                   const Eigen::MatrixBase<DO>& J_out) {
  const_cast<Eigen::MatrixBase<DO>&>(J_out).noalias() = Jv * G;
}

/// Split PTP law of eq. (8): dtheta_free = alpha K_p J^^T dx_e, then dtheta = G dtheta_free.
/// @p K_p scalar gain [m^-2 s^-1]; @p alpha the interpolation factor in [0, 1].
/// Allocation-free (no dynamic-size temporary).
template <typename Scalar, typename DJ, typename DG, typename DX, typename DO>
void splitPtpRates(const Eigen::MatrixBase<DJ>& J_split, const Eigen::MatrixBase<DG>& G,
                   const Scalar& K_p, const Scalar& alpha, const Eigen::MatrixBase<DX>& dx,
                   const Eigen::MatrixBase<DO>& dtheta_out) {
  auto& dtheta = const_cast<Eigen::MatrixBase<DO>&>(dtheta_out);
  const Scalar gain = alpha * K_p;
  dtheta.setZero();
  for (Eigen::Index k = 0; k < G.cols(); ++k) {
    const Scalar f = gain * (J_split(0, k) * dx(0) + J_split(1, k) * dx(1));  // free joint k
    for (Eigen::Index i = 0; i < G.rows(); ++i) dtheta(i) += G(i, k) * f;
  }
}

}  // namespace rnsim
