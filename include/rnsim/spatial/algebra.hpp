/// @file
/// Spatial vector algebra (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2) in the
/// ordering the spatial backend uses inside: motion [omega; v], force [n; f], both about
/// one point (the base origin, see spatial/data.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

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
/// rotational inertia @p Ic about the CoM (all in the same axes), written into @p M:
/// [[Ic - m [c]x^2, m [c]x], [-m [c]x, m 1]]. In place, entry by entry: this runs for every
/// body in every kinematics pass.
template <typename Scalar>
void setSpatialInertia(Matrix6Tpl<Scalar>& M, const Scalar& m, const Vector3Tpl<Scalar>& c, const Matrix3Tpl<Scalar>& Ic) {
  // -m [c]x^2 = m (|c|^2 1 - c c^T)
  const Scalar h0 = m * c(0), h1 = m * c(1), h2 = m * c(2);
  const Scalar mc2 = h0 * c(0) + h1 * c(1) + h2 * c(2);
  M(0, 0) = Ic(0, 0) + mc2 - h0 * c(0);
  M(1, 1) = Ic(1, 1) + mc2 - h1 * c(1);
  M(2, 2) = Ic(2, 2) + mc2 - h2 * c(2);
  M(0, 1) = M(1, 0) = Ic(0, 1) - h0 * c(1);
  M(0, 2) = M(2, 0) = Ic(0, 2) - h0 * c(2);
  M(1, 2) = M(2, 1) = Ic(1, 2) - h1 * c(2);
  const Scalar z(0);
  M(0, 3) = z, M(0, 4) = -h2, M(0, 5) = h1;  // m [c]x
  M(1, 3) = h2, M(1, 4) = z, M(1, 5) = -h0;
  M(2, 3) = -h1, M(2, 4) = h0, M(2, 5) = z;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) M(3 + r, k) = M(k, 3 + r);  // -m [c]x = (m [c]x)^T
  M.template bottomRightCorner<3, 3>() = m * Matrix3Tpl<Scalar>::Identity();
}

/// The spatial inertia of setSpatialInertia, returned.
template <typename Scalar>
Matrix6Tpl<Scalar> spatialInertia(const Scalar& m, const Vector3Tpl<Scalar>& c, const Matrix3Tpl<Scalar>& Ic) {
  Matrix6Tpl<Scalar> M;
  setSpatialInertia(M, m, c, Ic);
  return M;
}

}  // namespace rnsim::spatial
