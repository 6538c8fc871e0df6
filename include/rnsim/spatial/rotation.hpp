/// @file
/// Rotations for the spatial backend: unit quaternions stored (x, y, z, w) as in
/// Pinocchio's free-flyer configuration and ROS, rotation matrices, URDF roll-pitch-yaw
/// (R = Rz(yaw) Ry(pitch) Rx(roll), fixed axes x-y-z) and rotation vectors (axis times
/// angle [rad]). Templated on Scalar (double, Dual); no allocation.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace rnsim::spatial {

template <typename Scalar>
using Vector3Tpl = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar>
using Matrix3Tpl = Eigen::Matrix<Scalar, 3, 3>;
/// A quaternion as 4 numbers (x, y, z, w): the layout of q.segment<4>(3).
template <typename Scalar>
using Quat4Tpl = Eigen::Matrix<Scalar, 4, 1>;

/// The skew matrix [v]x with [v]x u = v x u.
template <typename Scalar, typename D>
Matrix3Tpl<Scalar> skew(const Eigen::MatrixBase<D>& v) {
  Matrix3Tpl<Scalar> S;
  S << Scalar(0), -v(2), v(1), v(2), Scalar(0), -v(0), -v(1), v(0), Scalar(0);
  return S;
}

/// The product A B of two 3 x 3 matrices, written out (the kinematics pass does several per
/// body; Eigen's product kernels are not inlined at this size under -O2).
template <typename Scalar, typename DA, typename DB>
inline Matrix3Tpl<Scalar> mul3(const Eigen::MatrixBase<DA>& A, const Eigen::MatrixBase<DB>& B) {
  Matrix3Tpl<Scalar> C;
  C(0, 0) = A(0, 0) * B(0, 0) + A(0, 1) * B(1, 0) + A(0, 2) * B(2, 0);
  C(0, 1) = A(0, 0) * B(0, 1) + A(0, 1) * B(1, 1) + A(0, 2) * B(2, 1);
  C(0, 2) = A(0, 0) * B(0, 2) + A(0, 1) * B(1, 2) + A(0, 2) * B(2, 2);
  C(1, 0) = A(1, 0) * B(0, 0) + A(1, 1) * B(1, 0) + A(1, 2) * B(2, 0);
  C(1, 1) = A(1, 0) * B(0, 1) + A(1, 1) * B(1, 1) + A(1, 2) * B(2, 1);
  C(1, 2) = A(1, 0) * B(0, 2) + A(1, 1) * B(1, 2) + A(1, 2) * B(2, 2);
  C(2, 0) = A(2, 0) * B(0, 0) + A(2, 1) * B(1, 0) + A(2, 2) * B(2, 0);
  C(2, 1) = A(2, 0) * B(0, 1) + A(2, 1) * B(1, 1) + A(2, 2) * B(2, 1);
  C(2, 2) = A(2, 0) * B(0, 2) + A(2, 1) * B(1, 2) + A(2, 2) * B(2, 2);
  return C;
}

/// Rotation matrix of the quaternion @p q = (x, y, z, w), normalised first (so a
/// quaternion off the unit sphere by integration error still gives a rotation).
template <typename Scalar, typename D>
Matrix3Tpl<Scalar> quaternionToMatrix(const Eigen::MatrixBase<D>& q) {
  using std::sqrt;
  const Scalar n = sqrt(q(0) * q(0) + q(1) * q(1) + q(2) * q(2) + q(3) * q(3));
  const Scalar x = q(0) / n, y = q(1) / n, z = q(2) / n, w = q(3) / n;
  Matrix3Tpl<Scalar> R;
  R << Scalar(1) - Scalar(2) * (y * y + z * z), Scalar(2) * (x * y - z * w), Scalar(2) * (x * z + y * w),
      Scalar(2) * (x * y + z * w), Scalar(1) - Scalar(2) * (x * x + z * z), Scalar(2) * (y * z - x * w),
      Scalar(2) * (x * z - y * w), Scalar(2) * (y * z + x * w), Scalar(1) - Scalar(2) * (x * x + y * y);
  return R;
}

/// Unit quaternion (x, y, z, w) of the rotation matrix @p R (Shepperd's method), w >= 0.
template <typename Scalar, typename D>
Quat4Tpl<Scalar> matrixToQuaternion(const Eigen::MatrixBase<D>& R) {
  using std::sqrt;
  Quat4Tpl<Scalar> q;
  const Scalar tr = R(0, 0) + R(1, 1) + R(2, 2);
  if (tr > R(0, 0) && tr > R(1, 1) && tr > R(2, 2)) {
    const Scalar s = Scalar(2) * sqrt(Scalar(1) + tr);
    q << (R(2, 1) - R(1, 2)) / s, (R(0, 2) - R(2, 0)) / s, (R(1, 0) - R(0, 1)) / s, s / Scalar(4);
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const Scalar s = Scalar(2) * sqrt(Scalar(1) + R(0, 0) - R(1, 1) - R(2, 2));
    q << s / Scalar(4), (R(0, 1) + R(1, 0)) / s, (R(0, 2) + R(2, 0)) / s, (R(2, 1) - R(1, 2)) / s;
  } else if (R(1, 1) >= R(2, 2)) {
    const Scalar s = Scalar(2) * sqrt(Scalar(1) + R(1, 1) - R(0, 0) - R(2, 2));
    q << (R(0, 1) + R(1, 0)) / s, s / Scalar(4), (R(1, 2) + R(2, 1)) / s, (R(0, 2) - R(2, 0)) / s;
  } else {
    const Scalar s = Scalar(2) * sqrt(Scalar(1) + R(2, 2) - R(0, 0) - R(1, 1));
    q << (R(0, 2) + R(2, 0)) / s, (R(1, 2) + R(2, 1)) / s, s / Scalar(4), (R(1, 0) - R(0, 1)) / s;
  }
  if (q(3) < Scalar(0)) q = -q;
  return q;
}

/// Rotation matrix of URDF roll-pitch-yaw [rad]: Rz(yaw) Ry(pitch) Rx(roll).
template <typename Scalar>
Matrix3Tpl<Scalar> rpyToMatrix(const Scalar& roll, const Scalar& pitch, const Scalar& yaw) {
  using std::cos;
  using std::sin;
  const Scalar cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch), cy = cos(yaw), sy = sin(yaw);
  Matrix3Tpl<Scalar> R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, sy * cp, sy * sp * sr + cy * cr,
      sy * sp * cr - cy * sr, -sp, cp * sr, cp * cr;
  return R;
}

/// Roll, pitch, yaw [rad] of @p R (the inverse of rpyToMatrix; pitch in [-pi/2, pi/2];
/// at pitch = +-pi/2 roll is set to 0 and yaw carries the rotation).
template <typename Scalar, typename D>
Vector3Tpl<Scalar> matrixToRpy(const Eigen::MatrixBase<D>& R) {
  using std::atan2;
  using std::sqrt;
  const Scalar cp = sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0));
  const Scalar pitch = atan2(-R(2, 0), cp);
  if (cp < Scalar(1e-12)) return Vector3Tpl<Scalar>(Scalar(0), pitch, atan2(-R(0, 1), R(1, 1)));
  return Vector3Tpl<Scalar>(atan2(R(2, 1), R(2, 2)), pitch, atan2(R(1, 0), R(0, 0)));
}

/// Rotation matrix of the rotation vector @p r (axis times angle [rad]; Rodrigues).
template <typename Scalar, typename D>
Matrix3Tpl<Scalar> rotationVectorToMatrix(const Eigen::MatrixBase<D>& r) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Scalar t2 = r(0) * r(0) + r(1) * r(1) + r(2) * r(2);
  const Matrix3Tpl<Scalar> K = skew<Scalar>(r);
  Scalar a, b;  // sin(t)/t, (1 - cos t)/t^2
  if (t2 < Scalar(1e-12)) {
    a = Scalar(1) - t2 / Scalar(6);
    b = Scalar(0.5) - t2 / Scalar(24);
  } else {
    const Scalar t = sqrt(t2);
    a = sin(t) / t;
    b = (Scalar(1) - cos(t)) / t2;
  }
  return Matrix3Tpl<Scalar>::Identity() + a * K + b * K * K;
}

/// Rotation vector (axis times angle, angle in [0, pi]) of the rotation matrix @p R.
template <typename Scalar, typename D>
Vector3Tpl<Scalar> matrixToRotationVector(const Eigen::MatrixBase<D>& R) {
  using std::atan2;
  using std::sqrt;
  const Quat4Tpl<Scalar> q = matrixToQuaternion<Scalar>(R);
  const Scalar s = sqrt(q(0) * q(0) + q(1) * q(1) + q(2) * q(2));
  if (s < Scalar(1e-12)) return Scalar(2) * q.template head<3>();  // small angle: 2 sin(t/2) ~ t
  return (Scalar(2) * atan2(s, q(3)) / s) * q.template head<3>();
}

/// Quaternion product p * q, both (x, y, z, w).
template <typename Scalar, typename DP, typename DQ>
Quat4Tpl<Scalar> quaternionMultiply(const Eigen::MatrixBase<DP>& p, const Eigen::MatrixBase<DQ>& q) {
  Quat4Tpl<Scalar> r;
  r << p(3) * q(0) + p(0) * q(3) + p(1) * q(2) - p(2) * q(1), p(3) * q(1) - p(0) * q(2) + p(1) * q(3) + p(2) * q(0),
      p(3) * q(2) + p(0) * q(1) - p(1) * q(0) + p(2) * q(3), p(3) * q(3) - p(0) * q(0) - p(1) * q(1) - p(2) * q(2);
  return r;
}

/// Time derivative of the quaternion @p q (x, y, z, w) for the angular velocity @p w_b
/// in the rotated (base) frame: qdot = q * (w_b, 0) / 2, plus the norm-restoring term
/// gamma (1 - |q|^2) q, which is zero on the unit sphere and pulls an integrated
/// quaternion back to it (rate @p gamma [1/s]; the rotation itself uses q/|q|, so the
/// term never changes the motion).
template <typename Scalar, typename DQ, typename DW>
Quat4Tpl<Scalar> quaternionRate(const Eigen::MatrixBase<DQ>& q, const Eigen::MatrixBase<DW>& w_b,
                                const Scalar& gamma = Scalar(0)) {
  Quat4Tpl<Scalar> wq;
  wq << w_b(0), w_b(1), w_b(2), Scalar(0);
  const Scalar n2 = q.squaredNorm();
  return Scalar(0.5) * quaternionMultiply<Scalar>(q, wq) + gamma * (Scalar(1) - n2) * q;
}

/// q * exp(dt w_b / 2): the quaternion after rotating for @p dt [s] at the constant
/// body-frame rate @p w_b, exactly on the unit sphere (Pinocchio's integrate on SO(3)).
template <typename Scalar, typename DQ, typename DW>
Quat4Tpl<Scalar> integrateQuaternion(const Eigen::MatrixBase<DQ>& q, const Eigen::MatrixBase<DW>& w_b,
                                     const Scalar& dt) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Vector3Tpl<Scalar> r = dt * w_b;
  const Scalar t = sqrt(r.squaredNorm());
  Quat4Tpl<Scalar> e;
  const Scalar s = t < Scalar(1e-12) ? Scalar(0.5) - t * t / Scalar(48) : sin(t / Scalar(2)) / t;
  e << s * r(0), s * r(1), s * r(2), cos(t / Scalar(2));
  Quat4Tpl<Scalar> out = quaternionMultiply<Scalar>(q, e);
  return out / sqrt(out.squaredNorm());
}

}  // namespace rnsim::spatial
