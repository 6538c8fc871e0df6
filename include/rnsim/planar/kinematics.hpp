/// @file
/// Forward kinematics, velocities and Jacobians of the full planar model,
/// q = [x_b, y_b, phi_b, theta] (dim model.nq()).
#pragma once

#include "rnsim/planar/geometry.hpp"
#include "rnsim/check.hpp"
#include "rnsim/planar/data.hpp"

namespace rnsim {

/// Body angles, origins, CoMs, dof axes and the end-effector position for q (dim nq).
/// Results in data.angle (and its cosine and sine in data.cs), data.origin, data.com,
/// data.dof_origin, data.dof_axis, data.ee.
template <typename Scalar, typename DQ>
void forwardKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const Eigen::MatrixBase<DQ>& q) {
  RNSIM_CHECK_DATA("forwardKinematics", model, data);
  RNSIM_CHECK_ARGUMENT_SIZE("forwardKinematics", "q", q.size(), model.nq());
  using planar::rotate;
  using std::cos;
  using std::sin;
  const auto& base = model.bodies[0];
  data.angle(0) = q(2);
  data.cs(0, 0) = cos(data.angle(0));  // one sin/cos per body, reused for every rotation
  data.cs(1, 0) = sin(data.angle(0));
  data.origin.col(0) = q.template head<2>();
  data.com.col(0) = data.origin.col(0) + rotate(data.cs(0, 0), data.cs(1, 0), base.com);
  data.dof_origin.col(0).setZero();
  data.dof_origin.col(1).setZero();
  data.dof_axis.col(0) << Scalar(1), Scalar(0);
  data.dof_axis.col(1) << Scalar(0), Scalar(1);
  data.dof_origin.col(2) = data.origin.col(0);
  data.dof_axis.col(2).setZero();
  for (int i = 1; i < model.nb(); ++i) {
    const auto& b = model.bodies[i];
    const int p = b.parent;
    Scalar a = data.angle(p) + b.joint_angle;
    data.origin.col(i) = data.origin.col(p) + rotate(data.cs(0, p), data.cs(1, p), b.joint_xy);
    if (b.joint == JointType::Revolute) a += b.axis_sign * q(3 + b.dof);
    const Scalar c = cos(a), s = sin(a);
    if (b.joint == JointType::Revolute) {
      data.dof_origin.col(3 + b.dof) = data.origin.col(i);
      data.dof_axis.col(3 + b.dof).setZero();
    } else if (b.joint == JointType::Prismatic) {
      const Eigen::Matrix<Scalar, 2, 1> ax = rotate(c, s, b.axis);
      data.origin.col(i) += ax * q(3 + b.dof);
      data.dof_origin.col(3 + b.dof) = data.origin.col(i);
      data.dof_axis.col(3 + b.dof) = ax;
    }
    data.angle(i) = a;
    data.cs(0, i) = c;
    data.cs(1, i) = s;
    data.com.col(i) = data.origin.col(i) + rotate(c, s, b.com);
  }
  const int e = model.endEffector().body;
  data.ee = data.origin.col(e) + rotate(data.cs(0, e), data.cs(1, e), model.endEffector().offset);
}

/// Body velocities and the velocity-product accelerations (qddot = 0) for qdot (dim nq).
/// Requires forwardKinematics at the same q. Results in data.omega, data.v_origin,
/// data.v_com, data.a0_origin, data.a0_com.
template <typename Scalar, typename DV>
void forwardVelocities(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                       const Eigen::MatrixBase<DV>& qd) {
  RNSIM_CHECK_DATA("forwardVelocities", model, data);
  RNSIM_CHECK_ARGUMENT_SIZE("forwardVelocities", "qd", qd.size(), model.nq());
  using planar::perp;
  data.omega(0) = qd(2);
  data.v_origin.col(0) = qd.template head<2>();
  data.a0_origin.col(0).setZero();
  for (int i = 1; i < model.nb(); ++i) {
    const auto& b = model.bodies[i];
    const int p = b.parent;
    const Scalar wp = data.omega(p);
    const Eigen::Matrix<Scalar, 2, 1> r = data.origin.col(i) - data.origin.col(p);
    data.omega(i) = wp;
    data.v_origin.col(i) = data.v_origin.col(p) + wp * perp(r);
    data.a0_origin.col(i) = data.a0_origin.col(p) - wp * wp * r;
    if (b.joint == JointType::Revolute) {
      data.omega(i) += b.axis_sign * qd(3 + b.dof);
    } else if (b.joint == JointType::Prismatic) {
      const Scalar dd = qd(3 + b.dof);
      const auto ax = data.dof_axis.col(3 + b.dof);
      data.v_origin.col(i) += dd * ax;
      data.a0_origin.col(i) += Scalar(2) * wp * dd * perp(ax);
    }
  }
  for (int i = 0; i < model.nb(); ++i) {
    const Eigen::Matrix<Scalar, 2, 1> r = data.com.col(i) - data.origin.col(i);
    const Scalar w = data.omega(i);
    data.v_com.col(i) = data.v_origin.col(i) + w * perp(r);
    data.a0_com.col(i) = data.a0_origin.col(i) - w * w * r;
  }
}

/// Jacobian (2 x nq) of a point @p p [inertial frame] fixed on body @p body:
/// pdot = J qdot. Requires forwardKinematics. Columns of dofs that do not move the body
/// are zero.
template <typename Scalar, typename DP, typename DJ>
void pointJacobian(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int body,
                   const Eigen::MatrixBase<DP>& p, const Eigen::MatrixBase<DJ>& J_out) {
  auto& J = const_cast<Eigen::MatrixBase<DJ>&>(J_out);
  J.setZero();
  for (int k : model.support[body]) {
    if (k == 2 || (k >= 3 && model.bodies[model.dof_body[k - 3]].joint == JointType::Revolute)) {
      const Scalar s = k == 2 ? Scalar(1) : model.bodies[model.dof_body[k - 3]].axis_sign;
      J.col(k) = s * planar::perp(p - data.dof_origin.col(k));
    } else {
      J.col(k) = data.dof_axis.col(k);
    }
  }
}

/// Inertial position [m] of named frame @p frame (an index into model.frames, see
/// Model::frameIndex). Requires forwardKinematics.
template <typename Scalar>
Eigen::Matrix<Scalar, 2, 1> framePosition(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int frame) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    throw ArgumentError("framePosition: frame index " + std::to_string(frame) + " is not in [0, " +
                        std::to_string(model.frames.size()) + ")");
  const FrameTpl<Scalar>& f = model.frames[static_cast<size_t>(frame)];
  return data.origin.col(f.body) + planar::rotate(data.cs(0, f.body), data.cs(1, f.body), f.offset);
}

/// Jacobian (2 x nq) of the position of named frame @p frame into @p J_out: d(position)
/// = J dq. Requires forwardKinematics.
template <typename Scalar, typename DJ>
void frameJacobian(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data, int frame,
                   const Eigen::MatrixBase<DJ>& J_out) {
  const Eigen::Matrix<Scalar, 2, 1> p = framePosition(model, data, frame);
  pointJacobian(model, data, model.frames[static_cast<size_t>(frame)].body, p, J_out);
}

/// End-effector Jacobian (2 x nq) into data.J_ee; returns it. Requires forwardKinematics.
template <typename Scalar>
const Eigen::Matrix<Scalar, 2, Eigen::Dynamic>& endEffectorJacobian(const ModelTpl<Scalar>& model,
                                                                     DataTpl<Scalar>& data) {
  pointJacobian(model, data, model.endEffector().body, data.ee, data.J_ee);
  return data.J_ee;
}

/// CoM Jacobian of body @p body, rows [v_x; v_y; omega] (3 x nq), into data.J_body.
/// Requires forwardKinematics.
template <typename Scalar>
const Eigen::Matrix<Scalar, 3, Eigen::Dynamic>& bodyJacobian(const ModelTpl<Scalar>& model,
                                                              DataTpl<Scalar>& data, int body) {
  pointJacobian(model, data, body, data.com.col(body), data.J_body.template topRows<2>());
  data.J_body.row(2).setZero();
  for (int k : model.support[body]) {
    if (k == 2) data.J_body(2, k) = Scalar(1);
    if (k >= 3 && model.bodies[model.dof_body[k - 3]].joint == JointType::Revolute)
      data.J_body(2, k) = model.bodies[model.dof_body[k - 3]].axis_sign;
  }
  return data.J_body;
}

}  // namespace rnsim
