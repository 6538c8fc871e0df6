/// @file
/// Forward kinematics, frame placements, frame and CoM Jacobians of the spatial model
/// (coordinates: spatial/model.hpp; internal layout: spatial/data.hpp).
#pragma once

#include "rnsim/check.hpp"
#include "rnsim/spatial/algebra.hpp"
#include "rnsim/spatial/data.hpp"

namespace rnsim::spatial {

/// Rotation about the unit axis @p a by @p t [rad].
template <typename Scalar>
Matrix3Tpl<Scalar> axisRotation(const Vector3Tpl<Scalar>& a, const Scalar& t) {
  using std::cos;
  using std::sin;
  const Scalar s = sin(t), c = cos(t), k = Scalar(1) - c;
  Matrix3Tpl<Scalar> R;
  R << c + k * a(0) * a(0), k * a(0) * a(1) - s * a(2), k * a(0) * a(2) + s * a(1),  //
      k * a(0) * a(1) + s * a(2), c + k * a(1) * a(1), k * a(1) * a(2) - s * a(0),   //
      k * a(0) * a(2) - s * a(1), k * a(1) * a(2) + s * a(0), c + k * a(2) * a(2);
  return R;
}

namespace detail {

// Body placements at q (data.base_position, R, p, com, S, mass) and, if @p inertias, the
// spatial inertias data.I (the most expensive part; momentum and Jacobians do without).
template <typename Scalar, typename DQ>
void bodyPlacements(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::MatrixBase<DQ>& q, bool inertias) {
  RNSIM_CHECK_SPATIAL_DATA("spatial::forwardKinematics", model, data);
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::forwardKinematics", "q", q.size(), model.nq());
  data.base_position = q.template head<3>();
  data.R[0] = quaternionToMatrix<Scalar>(q.template segment<4>(3));
  data.p[0].setZero();
  data.S[0].setZero();
  data.mass = Scalar(0);
  for (int i = 0; i < model.nb(); ++i) {
    const BodyTpl<Scalar>& b = model.bodies[i];
    if (i > 0) {
      const int pa = b.parent;
      // 3 x 3 products written out (mul3): several times faster here than Eigen's kernels
      const Matrix3Tpl<Scalar> Rj = mul3<Scalar>(data.R[pa], b.joint_rotation);
      const Vector3Tpl<Scalar> pj = data.p[pa] + data.R[pa] * b.joint_origin;
      const Vector3Tpl<Scalar> a = Rj * b.axis;
      if (b.joint == JointType::Revolute) {
        data.R[i] = mul3<Scalar>(Rj, axisRotation<Scalar>(b.axis, q(7 + b.dof)));
        data.p[i] = pj;
        data.S[i] << a, pj.cross(a);
      } else if (b.joint == JointType::Prismatic) {
        data.R[i] = Rj;
        data.p[i] = pj + a * q(7 + b.dof);
        data.S[i] << Vector3Tpl<Scalar>::Zero(), a;
      } else {
        data.R[i] = Rj;
        data.p[i] = pj;
        data.S[i].setZero();
      }
    }
    data.com[i] = data.p[i] + data.R[i] * b.com;
    if (inertias)
      setSpatialInertia<Scalar>(data.I[i], b.mass, data.com[i],
                                mul3<Scalar>(mul3<Scalar>(data.R[i], b.inertia), data.R[i].transpose()));
    data.mass += b.mass;
  }
}

}  // namespace detail

/// Placement of every body at @p q (dim nq): data.base_position, data.R, data.p, data.com,
/// the joint motion subspaces data.S and the spatial inertias data.I (inertial axes,
/// about the base origin), data.mass. The quaternion is normalised before use.
template <typename Scalar, typename DQ>
void forwardKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::MatrixBase<DQ>& q) {
  detail::bodyPlacements(model, data, q, true);
}

/// The base's spatial velocity (inertial axes, about the base origin) from v's first six
/// entries [v_b; w_b] (base frame).
template <typename Scalar, typename DV>
Vector6Tpl<Scalar> baseSpatialVelocity(const DataTpl<Scalar>& data, const Eigen::MatrixBase<DV>& v) {
  Vector6Tpl<Scalar> v0;
  v0 << data.R[0] * v.template segment<3>(3), data.R[0] * v.template head<3>();
  return v0;
}

/// Body spatial velocities data.v and velocity-product accelerations data.c at @p v
/// (dim nv). Requires forwardKinematics.
template <typename Scalar, typename DV>
void forwardVelocities(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::MatrixBase<DV>& v) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::forwardVelocities", "v", v.size(), model.nv());
  data.v[0] = baseSpatialVelocity(data, v);
  data.c[0].setZero();
  for (int i = 1; i < model.nb(); ++i) {
    const BodyTpl<Scalar>& b = model.bodies[i];
    if (b.dof < 0) {
      data.v[i] = data.v[b.parent];
      data.c[i].setZero();
      continue;
    }
    const Vector6Tpl<Scalar> vj = data.S[i] * v(6 + b.dof);
    data.v[i] = data.v[b.parent] + vj;
    data.c[i] = crossMotion<Scalar>(data.v[i], vj);
  }
}

/// Placement of frame @p frame in the inertial frame after forwardKinematics: its
/// rotation (inertial <- frame) into @p R and its origin [m] into @p x.
template <typename Scalar>
void framePlacement(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int frame, Matrix3Tpl<Scalar>& R,
                    Vector3Tpl<Scalar>& x) {
  RNSIM_CHECK_INDEX("spatial::framePlacement", "frame", frame, model.frames.size());
  const FrameTpl<Scalar>& f = model.frames[frame];
  R = data.R[f.body] * f.rotation;
  x = data.base_position + data.p[f.body] + data.R[f.body] * f.origin;
}

/// Jacobian of the point @p x_rel (relative to the base origin, inertial axes) on body
/// @p body into @p J (6 x nv, rows [linear; angular], inertial axes: Pinocchio's
/// LOCAL_WORLD_ALIGNED). Requires forwardKinematics.
template <typename Scalar, typename DJ>
void pointJacobian(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int body, const Vector3Tpl<Scalar>& x_rel,
                   Eigen::MatrixBase<DJ>& J) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::pointJacobian", "J rows", J.rows(), 6);
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::pointJacobian", "J columns", J.cols(), model.nv());
  J.setZero();
  const Matrix3Tpl<Scalar>& R0 = data.R[0];
  J.template block<3, 3>(0, 0) = R0;
  J.template block<3, 3>(0, 3) = -skew<Scalar>(x_rel) * R0;
  J.template block<3, 3>(3, 3) = R0;
  for (int i = body; i > 0; i = model.bodies[i].parent) {
    const int k = model.bodies[i].dof;
    if (k < 0) continue;
    const auto w = data.S[i].template head<3>();
    J.col(6 + k).template head<3>() = data.S[i].template tail<3>() + w.cross(x_rel);
    J.col(6 + k).template tail<3>() = w;
  }
}

/// Position of frame @p frame's origin in the inertial frame [m]. Requires
/// forwardKinematics.
template <typename Scalar>
Vector3Tpl<Scalar> framePosition(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int frame) {
  RNSIM_CHECK_INDEX("spatial::framePosition", "frame", frame, model.frames.size());
  const FrameTpl<Scalar>& f = model.frames[frame];
  return data.base_position + data.p[f.body] + data.R[f.body] * f.origin;
}

/// Jacobian of frame @p frame's origin velocity and angular velocity into @p J (6 x nv,
/// rows [linear; angular] in inertial axes). Requires forwardKinematics.
template <typename Scalar, typename DJ>
void frameJacobian(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int frame, Eigen::MatrixBase<DJ>& J) {
  RNSIM_CHECK_INDEX("spatial::frameJacobian", "frame", frame, model.frames.size());
  const FrameTpl<Scalar>& f = model.frames[frame];
  pointJacobian(model, data, f.body, (data.p[f.body] + data.R[f.body] * f.origin).eval(), J);
}

/// System CoM relative to the base origin, inertial axes [m]. Requires forwardKinematics.
template <typename Scalar>
Vector3Tpl<Scalar> comFromBase(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  Vector3Tpl<Scalar> s = Vector3Tpl<Scalar>::Zero();
  for (int i = 0; i < model.nb(); ++i) s += model.bodies[i].mass * data.com[i];
  return s / data.mass;
}

/// System CoM in the inertial frame [m]. Requires forwardKinematics.
template <typename Scalar>
Vector3Tpl<Scalar> centerOfMass(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  return data.base_position + comFromBase(model, data);
}

/// Jacobian of the system CoM (3 x nv into data.Jcom; returned): sum_i m_i J_ci / M.
/// Requires forwardKinematics.
template <typename Scalar>
const Eigen::Matrix<Scalar, 3, Eigen::Dynamic>& comJacobian(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  const Vector3Tpl<Scalar> g = comFromBase(model, data);
  const Matrix3Tpl<Scalar>& R0 = data.R[0];
  data.Jcom.setZero();
  data.Jcom.template block<3, 3>(0, 0) = R0;
  data.Jcom.template block<3, 3>(0, 3) = -skew<Scalar>(g) * R0;
  for (int i = 1; i < model.nb(); ++i) {  // joint k moves the CoMs of its subtree
    const int k = model.bodies[i].dof;
    if (k < 0) continue;
    Scalar m(0);
    Vector3Tpl<Scalar> mc = Vector3Tpl<Scalar>::Zero();
    for (int j = i; j <= model.bodies[i].last_descendant; ++j) {
      m += model.bodies[j].mass;
      mc += model.bodies[j].mass * data.com[j];
    }
    const auto w = data.S[i].template head<3>();
    data.Jcom.col(6 + k) = (m * data.S[i].template tail<3>() + w.cross(mc)) / data.mass;
  }
  return data.Jcom;
}

}  // namespace rnsim::spatial
