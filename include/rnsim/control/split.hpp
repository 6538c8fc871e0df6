/// @file
/// Split-joint reactionless rates (PAPER.md eq. 7) and the split PTP law (eq. 8): the
/// "attitude joints" (one in the plane, three in space: as many as the base has rotational
/// degrees of freedom) absorb the reaction, the remaining ("free") joints move the
/// end-effector.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "rnsim/check.hpp"
#include "rnsim/errors.hpp"
#include "rnsim/io/format.hpp"
#include "rnsim/math/dual.hpp"

namespace rnsim {

/// Default threshold on attitudeBlockCondition (planar: |m~wm_a| / |m~wm|) below which the
/// attitude joints are considered unable to absorb the reaction (eq. 7 would divide by ~0).
constexpr double kSplitConditionThreshold = 1e-6;

namespace detail {

/// The attitude-joint block M_a (R x R: columns @p a of H~_wm) into @p Ma; throws
/// ControlError for an index out of range or repeated.
template <int R, typename DM>
Eigen::Matrix<typename DM::Scalar, R, R> attitudeBlock(const Eigen::MatrixBase<DM>& mwm, const std::array<int, R>& a) {
  const int n = static_cast<int>(mwm.cols());
  Eigen::Matrix<typename DM::Scalar, R, R> Ma;
  for (int k = 0; k < R; ++k) {
    if (a[k] < 0 || a[k] >= n)
      throw ControlError("split-joint law: attitude joint index " + std::to_string(a[k]) + " out of range [0, " +
                         std::to_string(n - 1) + "]");
    for (int l = 0; l < k; ++l)
      if (a[l] == a[k]) throw ControlError("split-joint law: attitude joint index " + std::to_string(a[k]) + " repeated");
    Ma.col(k) = mwm.col(a[k]);
  }
  return Ma;
}

/// M^-1 b for the attitude block (1 x 1: b / m; 3 x 3: adj(M) b / det M, Dual-evaluable).
template <typename Scalar, int R, typename DB>
Eigen::Matrix<Scalar, R, DB::ColsAtCompileTime> solveBlock(const Eigen::Matrix<Scalar, R, R>& M,
                                                           const Eigen::MatrixBase<DB>& b) {
  static_assert(R == 1 || R == 3, "split-joint law: 1 or 3 attitude joints");
  if constexpr (R == 1) {
    return b / M(0, 0);
  } else {
    Eigen::Matrix<Scalar, 3, 3> adj;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        adj(j, i) = M(i1, j1) * M(i2, j2) - M(i1, j2) * M(i2, j1);
      }
    const Scalar det = M(0, 0) * adj(0, 0) + M(0, 1) * adj(1, 0) + M(0, 2) * adj(2, 0);
    return (adj * b) / det;
  }
}

}  // namespace detail

/// How well the attitude joints @p a can absorb the reaction: (|det M_a| / prod_i
/// |row i of H~_wm|)^(1/R), in [0, 1]: 1 when M_a carries all of H~_wm and its columns are
/// orthogonal, 0 when M_a is singular. R = 1: |m~wm_a| / |m~wm|. NaN if H~_wm is not finite.
template <int R, typename DM>
double attitudeBlockCondition(const Eigen::MatrixBase<DM>& mwm, const std::array<int, R>& a) {
  using std::abs;
  const auto Ma = detail::attitudeBlock<R>(mwm, a);
  double rows = 1;
  for (int i = 0; i < R; ++i) rows *= static_cast<double>(value(mwm.row(i).norm()));
  double det = static_cast<double>(value(Ma(0, 0)));
  if constexpr (R == 3) {
    Eigen::Matrix3d M;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M(i, j) = static_cast<double>(value(Ma(i, j)));
    det = M.col(0).dot(M.col(1).cross(M.col(2)));
  }
  det = std::abs(det);
  if (!std::isfinite(rows) || !std::isfinite(det)) return std::numeric_limits<double>::quiet_NaN();
  return rows > 0 ? std::pow(det / rows, 1.0 / R) : 0.0;
}

/// The R attitude joints (increasing order) with the largest attitudeBlockCondition at
/// @p mwm: the best-conditioned R x R block of H~_wm. Returns the condition in @p condition.
template <int R, typename DM>
std::array<int, R> bestAttitudeJoints(const Eigen::MatrixBase<DM>& mwm, double* condition = nullptr) {
  const int n = static_cast<int>(mwm.cols());
  if (n < R) throw ControlError("split-joint law: " + std::to_string(n) + " joints cannot absorb a reaction of dimension " + std::to_string(R));
  std::array<int, R> a{}, best{};
  for (int k = 0; k < R; ++k) a[k] = k;
  double best_c = -1;
  for (;;) {
    const double c = attitudeBlockCondition<R>(mwm, a);
    if (c > best_c) best_c = c, best = a;
    int k = R - 1;  // next combination in lexicographic order
    while (k >= 0 && a[k] == n - R + k) --k;
    if (k < 0) break;
    ++a[k];
    for (int l = k + 1; l < R; ++l) a[l] = a[l - 1] + 1;
  }
  if (condition) *condition = best_c;
  return best;
}

/// The linear map of eq. (7) with R attitude joints @p a (R = 1 planar, 3 spatial):
/// dtheta = g_w w_b + G dtheta_free, from H~_w w_b + H~_wm dtheta = 0 solved for the
/// attitude joints' rates: dtheta_a = -M_a^-1 (H~_w w_b + M_f dtheta_free).
/// @p Hw: H~_w (R x R); @p mwm: H~_wm (R x n). Writes G (n x (n-R); column k is free joint
/// k in increasing joint order skipping @p a) and g_w (n x R). Throws ControlError when
/// attitudeBlockCondition <= threshold instead of dividing by ~0.
template <int R, typename DH, typename DM, typename DG, typename DW>
void splitJointMap(const Eigen::MatrixBase<DH>& Hw, const Eigen::MatrixBase<DM>& mwm, const std::array<int, R>& a,
                   const Eigen::MatrixBase<DG>& G_out, const Eigen::MatrixBase<DW>& gw_out,
                   double threshold = kSplitConditionThreshold) {
  using Scalar = typename DM::Scalar;
  auto& G = const_cast<Eigen::MatrixBase<DG>&>(G_out);
  auto& gw = const_cast<Eigen::MatrixBase<DW>&>(gw_out);
  const int n = static_cast<int>(mwm.cols());
  const Eigen::Matrix<Scalar, R, R> Ma = detail::attitudeBlock<R>(mwm, a);
  RNSIM_CHECK_ARGUMENT_SIZE("splitJointMap", "G (rows)", G.rows(), n);
  RNSIM_CHECK_ARGUMENT_SIZE("splitJointMap", "G (cols)", G.cols(), n - R);
  RNSIM_CHECK_ARGUMENT_SIZE("splitJointMap", "g_w", gw.rows(), n);
  const double c = attitudeBlockCondition<R>(mwm, a);
  if (!std::isfinite(c))
    throw ControlError("split-joint law: m~wm is not finite (|m~wm| = " + formatNumber(static_cast<double>(value(mwm.norm())), 6) +
                       "): the state or the model's masses and inertias overflowed");
  if (!(c > threshold)) {
    if (R == 1)
      throw ControlError("split-joint law: m~wm of the attitude joint is " + formatNumber(static_cast<double>(value(Ma(0, 0))), 6) +
                         " kg m^2 (|m~wm| = " + formatNumber(static_cast<double>(value(mwm.norm())), 6) +
                         "): the attitude joint cannot absorb the reaction at this posture");
    throw ControlError("split-joint law: the attitude joints' block of H~_wm is singular (condition " + formatNumber(c, 3) +
                       "): these joints cannot absorb the reaction at this posture; choose others");
  }
  G.setZero();  // caller sizes G (n x n-R) and g_w (n x R)
  gw.setZero();
  const Eigen::Matrix<Scalar, R, R> minus_Hw = -Hw;
  const Eigen::Matrix<Scalar, R, R> ga = detail::solveBlock<Scalar, R>(Ma, minus_Hw);
  for (int k = 0; k < R; ++k) gw.row(a[k]) = ga.row(k);
  for (int j = 0, k = 0; j < n; ++j) {
    if (std::find(a.begin(), a.end(), j) != a.end()) continue;
    const Eigen::Matrix<Scalar, R, 1> minus_m = -mwm.col(j);
    const Eigen::Matrix<Scalar, R, 1> col = detail::solveBlock<Scalar, R>(Ma, minus_m);
    for (int l = 0; l < R; ++l) G(a[l], k) = col(l);
    G(j, k) = Scalar(1);
    ++k;
  }
}

/// Planar form of splitJointMap: @p mw = m~w, @p mwm = m~wm (1 x n), attitude joint @p a.
template <typename Scalar, typename DM, typename DG, typename DW>
void splitJointMap(const Scalar& mw, const Eigen::MatrixBase<DM>& mwm, int a, const Eigen::MatrixBase<DG>& G_out,
                   const Eigen::MatrixBase<DW>& gw_out, double threshold = kSplitConditionThreshold) {
  splitJointMap<1>(Eigen::Matrix<Scalar, 1, 1>::Constant(mw), mwm, std::array<int, 1>{a}, G_out, gw_out, threshold);
}

/// Reactionless joint rates of eq. (7) with base angular velocity @p wb (dim R): the
/// attitude joints' rates from the free joints' rates @p dtheta_free (dim n-R). Writes
/// dtheta (n). Allocation-free.
template <int R, typename DH, typename DM, typename DF, typename DB, typename DO>
void splitJointRates(const Eigen::MatrixBase<DH>& Hw, const Eigen::MatrixBase<DM>& mwm, const std::array<int, R>& a,
                     const Eigen::MatrixBase<DF>& dtheta_free, const Eigen::MatrixBase<DB>& wb,
                     const Eigen::MatrixBase<DO>& dtheta_out) {
  using Scalar = typename DM::Scalar;
  auto& dtheta = const_cast<Eigen::MatrixBase<DO>&>(dtheta_out);
  const int n = static_cast<int>(mwm.cols());
  const Eigen::Matrix<Scalar, R, R> Ma = detail::attitudeBlock<R>(mwm, a);
  RNSIM_CHECK_ARGUMENT_SIZE("splitJointRates", "dtheta_free", dtheta_free.size(), n - R);
  RNSIM_CHECK_ARGUMENT_SIZE("splitJointRates", "dtheta", dtheta.size(), n);
  if (!(attitudeBlockCondition<R>(mwm, a) > kSplitConditionThreshold))
    throw ControlError(R == 1 ? "split-joint law: m~wm of the attitude joint is ~0: it cannot absorb the reaction"
                              : "split-joint law: the attitude joints' block of H~_wm is singular: they cannot absorb the reaction");
  Eigen::Matrix<Scalar, R, 1> s = Hw * wb;
  for (int j = 0, k = 0; j < n; ++j) {
    if (std::find(a.begin(), a.end(), j) != a.end()) continue;
    dtheta(j) = dtheta_free(k);
    s += mwm.col(j) * dtheta_free(k);
    ++k;
  }
  const Eigen::Matrix<Scalar, R, 1> minus_s = -s;
  const Eigen::Matrix<Scalar, R, 1> da = detail::solveBlock<Scalar, R>(Ma, minus_s);
  for (int k = 0; k < R; ++k) dtheta(a[k]) = da(k);
}

/// Planar form of splitJointRates: @p mw = m~w, @p mwm = m~wm (1 x n), attitude joint @p a,
/// base rate @p wb.
template <typename Scalar, typename DM, typename DF, typename DO>
void splitJointRates(const Scalar& mw, const Eigen::MatrixBase<DM>& mwm, int a, const Eigen::MatrixBase<DF>& dtheta_free,
                     const Scalar& wb, const Eigen::MatrixBase<DO>& dtheta_out) {
  splitJointRates<1>(Eigen::Matrix<Scalar, 1, 1>::Constant(mw), mwm, std::array<int, 1>{a}, dtheta_free,
                     Eigen::Matrix<Scalar, 1, 1>::Constant(wb), dtheta_out);
}

/// Split Jacobian J^ of eq. (8) (D x (n-R)): end-effector velocity per free-joint rate,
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
    Scalar f = J_split(0, k) * dx(0);  // free joint k
    for (Eigen::Index r = 1; r < J_split.rows(); ++r) f += J_split(r, k) * dx(r);
    f = gain * f;
    for (Eigen::Index i = 0; i < G.rows(); ++i) dtheta(i) += G(i, k) * f;
  }
}

}  // namespace rnsim
