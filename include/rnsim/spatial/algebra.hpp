/// @file
/// Spatial vector algebra (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2) in the
/// ordering the spatial backend uses inside: motion [omega; v], force [n; f], both about
/// one point (the base origin, see spatial/data.hpp).
#pragma once

#include <Eigen/Core>

#include "rnsim/spatial/rotation.hpp"

namespace rnsim::spatial {

template <typename Scalar>
using Vector6Tpl = Eigen::Matrix<Scalar, 6, 1>;
template <typename Scalar>
using Matrix6Tpl = Eigen::Matrix<Scalar, 6, 6>;

/// Motion cross product m x u (the derivative of a motion vector u carried by a body
/// moving with m).
template <typename Scalar>
Vector6Tpl<Scalar> crossMotion(const Vector6Tpl<Scalar>& m, const Vector6Tpl<Scalar>& u) {
  const auto w = m.template head<3>(), v = m.template tail<3>();
  Vector6Tpl<Scalar> r;
  r.template head<3>() = w.cross(u.template head<3>());
  r.template tail<3>() = w.cross(u.template tail<3>()) + v.cross(u.template head<3>());
  return r;
}

/// Force cross product m x* f.
template <typename Scalar>
Vector6Tpl<Scalar> crossForce(const Vector6Tpl<Scalar>& m, const Vector6Tpl<Scalar>& f) {
  const auto w = m.template head<3>(), v = m.template tail<3>();
  Vector6Tpl<Scalar> r;
  r.template head<3>() = w.cross(f.template head<3>()) + v.cross(f.template tail<3>());
  r.template tail<3>() = w.cross(f.template tail<3>());
  return r;
}

/// Spatial inertia about a point O of a body with mass @p m, CoM @p c (relative to O) and
/// rotational inertia @p Ic about the CoM (all in the same axes):
/// [[Ic - m [c]x^2, m [c]x], [-m [c]x, m 1]].
template <typename Scalar>
Matrix6Tpl<Scalar> spatialInertia(const Scalar& m, const Vector3Tpl<Scalar>& c, const Matrix3Tpl<Scalar>& Ic) {
  const Matrix3Tpl<Scalar> C = skew<Scalar>(c);
  Matrix6Tpl<Scalar> M;
  M.template topLeftCorner<3, 3>() = Ic - m * C * C;
  M.template topRightCorner<3, 3>() = m * C;
  M.template bottomLeftCorner<3, 3>() = -m * C;
  M.template bottomRightCorner<3, 3>() = m * Matrix3Tpl<Scalar>::Identity();
  return M;
}

}  // namespace rnsim::spatial
