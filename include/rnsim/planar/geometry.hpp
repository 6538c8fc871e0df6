/// @file
/// Small planar helpers shared by the algorithms.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace rnsim {
namespace planar {

/// R(angle) v.
template <typename Scalar, typename Derived>
inline Eigen::Matrix<Scalar, 2, 1> rotate(const Scalar& angle, const Eigen::MatrixBase<Derived>& v) {
  using std::cos;
  using std::sin;
  const Scalar c = cos(angle), s = sin(angle);
  return Eigen::Matrix<Scalar, 2, 1>(c * v(0) - s * v(1), s * v(0) + c * v(1));
}

/// R v for R = [[c, -s], [s, c]] (cosine and sine given).
template <typename Scalar, typename Derived>
inline Eigen::Matrix<Scalar, 2, 1> rotate(const Scalar& c, const Scalar& s, const Eigen::MatrixBase<Derived>& v) {
  return Eigen::Matrix<Scalar, 2, 1>(c * v(0) - s * v(1), s * v(0) + c * v(1));
}

/// z x v = (-v_y, v_x).
template <typename Derived>
inline Eigen::Matrix<typename Derived::Scalar, 2, 1> perp(const Eigen::MatrixBase<Derived>& v) {
  return Eigen::Matrix<typename Derived::Scalar, 2, 1>(-v(1), v(0));
}

/// z-component of a x b.
template <typename DA, typename DB>
inline typename DA::Scalar cross(const Eigen::MatrixBase<DA>& a, const Eigen::MatrixBase<DB>& b) {
  return a(0) * b(1) - a(1) * b(0);
}

}  // namespace planar
}  // namespace rnsim
