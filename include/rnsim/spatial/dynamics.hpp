/// @file
/// Dynamics of the full spatial model (q dim nq = 7 + n, v dim nv = 6 + n):
///   H(q) vdot + c(q, v) = tau,
/// tau = [base force f_b (3), base moment n_b (3), both in the base frame and about the
/// base origin; joint torques/forces (n)]. A free-floating robot has f_b = 0; the
/// reaction wheels put the couple wheelBaseMoment() into n_b.
///
/// Algorithms (Featherstone, "Rigid Body Dynamics Algorithms"): the composite-rigid-body
/// algorithm for H (ch. 6), the recursive Newton-Euler algorithm for tau and c (ch. 5),
/// the articulated-body algorithm for vdot (ch. 7, O(n)); all in inertial axes about the
/// base origin (spatial/data.hpp), allocation-free, templated on Scalar.
#pragma once

#include "rnsim/spatial/kinematics.hpp"

namespace rnsim::spatial {

namespace detail {

// Base coordinates: local [v_b; w_b] -> inertial-axes spatial [omega; v_O] is
// T = [[0, R], [R, 0]]; T^T maps a force [n; f] to the generalized base force [R^T f; R^T n].
template <typename Scalar>
Vector6Tpl<Scalar> baseForceToLocal(const Matrix3Tpl<Scalar>& R, const Vector6Tpl<Scalar>& f) {
  Vector6Tpl<Scalar> t;
  t << R.transpose() * f.template tail<3>(), R.transpose() * f.template head<3>();
  return t;
}

template <typename Scalar, typename D>
Vector6Tpl<Scalar> baseLocalToSpatial(const Matrix3Tpl<Scalar>& R, const Eigen::MatrixBase<D>& x) {
  Vector6Tpl<Scalar> s;
  s << R * x.template segment<3>(3), R * x.template head<3>();
  return s;
}

}  // namespace detail

/// The couple the reaction wheels exert on the base [N m], base frame: -(sum_k tau_k a_k
/// + w_b x sum_k h_k a_k) (the motor reactions and the gyroscopic torque of the stored
/// momentum). @p h: wheel momenta (dim nw) [N m s], @p tau_w: motor torques (dim nw) [N m].
template <typename Scalar, typename DW, typename DH, typename DT>
Vector3Tpl<Scalar> wheelBaseMoment(const ModelTpl<Scalar>& model, const Eigen::MatrixBase<DW>& w_b,
                                   const Eigen::MatrixBase<DH>& h, const Eigen::MatrixBase<DT>& tau_w) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::wheelBaseMoment", "h", h.size(), model.nw());
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::wheelBaseMoment", "tau_w", tau_w.size(), model.nw());
  Vector3Tpl<Scalar> hv = Vector3Tpl<Scalar>::Zero(), tv = Vector3Tpl<Scalar>::Zero();
  for (int k = 0; k < model.nw(); ++k) {
    const Vector3Tpl<Scalar> a = model.wheels[k].axis.template cast<Scalar>();
    hv += h(k) * a;
    tv += tau_w(k) * a;
  }
  const Vector3Tpl<Scalar> w = w_b;
  return -(tv + w.cross(hv));
}

namespace detail {

// The composite-rigid-body passes into data.H; requires forwardKinematics. With
// @p joint_block false only the base rows and columns (0-5) are written, in O(n); the
// rest of data.H is left as it was.
template <typename Scalar>
void crbaPasses(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, bool joint_block = true) {
  for (int i = 0; i < model.nb(); ++i) data.Ic[i] = data.I[i];
  for (int i = model.nb() - 1; i > 0; --i) data.Ic[model.bodies[i].parent] += data.Ic[i];
  auto& H = data.H;
  if (joint_block) H.setZero();
  const Matrix3Tpl<Scalar>& R = data.R[0];
  for (int i = model.nb() - 1; i > 0; --i) {
    const int k = model.bodies[i].dof;
    if (k < 0) continue;
    const Vector6Tpl<Scalar> F = data.Ic[i].lazyProduct(data.S[i]);
    if (joint_block) H(6 + k, 6 + k) = data.S[i].dot(F);
    for (int j = model.bodies[i].parent; joint_block && j > 0; j = model.bodies[j].parent) {
      const int kj = model.bodies[j].dof;
      if (kj < 0) continue;
      H(6 + kj, 6 + k) = H(6 + k, 6 + kj) = data.S[j].dot(F);
    }
    const Vector6Tpl<Scalar> hb = detail::baseForceToLocal<Scalar>(R, F);
    H.col(6 + k).template head<6>() = hb;
    H.row(6 + k).template head<6>() = hb.transpose();
  }
  Matrix6Tpl<Scalar> T = Matrix6Tpl<Scalar>::Zero();
  T.template topRightCorner<3, 3>() = R;
  T.template bottomLeftCorner<3, 3>() = R;
  H.template topLeftCorner<6, 6>() = T.transpose() * data.Ic[0] * T;
}

// The Newton-Euler passes for accelerations @p a into data.tau; requires forwardKinematics
// and forwardVelocities.
template <typename Scalar, typename DA>
void rneaPasses(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::MatrixBase<DA>& a) {
  data.a[0] = detail::baseLocalToSpatial<Scalar>(data.R[0], a);
  data.f[0] = data.I[0].lazyProduct(data.a[0]) + crossForce<Scalar>(data.v[0], data.I[0].lazyProduct(data.v[0]));
  for (int i = 1; i < model.nb(); ++i) {
    const BodyTpl<Scalar>& b = model.bodies[i];
    data.a[i] = data.a[b.parent] + data.c[i];
    if (b.dof >= 0) data.a[i] += data.S[i] * a(6 + b.dof);
    data.f[i] = data.I[i].lazyProduct(data.a[i]) + crossForce<Scalar>(data.v[i], data.I[i].lazyProduct(data.v[i]));
  }
  for (int i = model.nb() - 1; i > 0; --i) {
    const BodyTpl<Scalar>& b = model.bodies[i];
    if (b.dof >= 0) data.tau(6 + b.dof) = data.S[i].dot(data.f[i]);
    data.f[b.parent] += data.f[i];
  }
  data.tau.template head<6>() = detail::baseForceToLocal<Scalar>(data.R[0], data.f[0]);
}

// The articulated-body passes for generalized forces @p tau into data.ddq; requires
// forwardKinematics and forwardVelocities. (6 x 6 times 6 products as lazyProduct: unrolled
// coefficient by coefficient, faster at this size than Eigen's general product kernel.)
template <typename Scalar, typename DT>
void abaPasses(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::MatrixBase<DT>& tau) {
  for (int i = 0; i < model.nb(); ++i) {
    data.Ic[i] = data.I[i];
    data.f[i] = crossForce<Scalar>(data.v[i], data.I[i].lazyProduct(data.v[i]));
  }
  data.f[0] -= detail::baseLocalToSpatial<Scalar>(data.R[0], tau);  // the base's applied wrench
  for (int i = model.nb() - 1; i > 0; --i) {
    const BodyTpl<Scalar>& b = model.bodies[i];
    if (b.dof < 0) {  // rigidly attached: its inertia and bias force pass to the parent
      data.Ic[b.parent] += data.Ic[i];
      data.f[b.parent] += data.f[i];
      continue;
    }
    data.U[i] = data.Ic[i].lazyProduct(data.S[i]);
    data.Dinv(i) = Scalar(1) / data.S[i].dot(data.U[i]);
    data.u(i) = tau(6 + b.dof) - data.S[i].dot(data.f[i]);
    data.Ic[i].noalias() -= (data.Dinv(i) * data.U[i]) * data.U[i].transpose();
    data.f[i].noalias() += data.Ic[i].lazyProduct(data.c[i]) + (data.u(i) * data.Dinv(i)) * data.U[i];
    data.Ic[b.parent] += data.Ic[i];
    data.f[b.parent] += data.f[i];
  }
  data.llt_base.compute(data.Ic[0]);
  data.a[0] = -data.llt_base.solve(data.f[0]);
  for (int i = 1; i < model.nb(); ++i) {
    const BodyTpl<Scalar>& b = model.bodies[i];
    data.a[i] = data.a[b.parent] + data.c[i];
    if (b.dof < 0) continue;
    const Scalar qdd = (data.u(i) - data.U[i].dot(data.a[i])) * data.Dinv(i);
    data.ddq(6 + b.dof) = qdd;
    data.a[i] += data.S[i] * qdd;
  }
  data.ddq.template head<6>() = detail::baseForceToLocal<Scalar>(data.R[0], data.a[0]);  // T^T = T^-1
}

}  // namespace detail

/// Mass matrix H(q) (nv x nv, symmetric positive definite) by the composite-rigid-body
/// algorithm into data.H; returns it. Runs forwardKinematics.
template <typename Scalar, typename DQ>
const typename DataTpl<Scalar>::MatrixX& massMatrix(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                    const Eigen::MatrixBase<DQ>& q) {
  forwardKinematics(model, data, q);
  detail::crbaPasses(model, data);
  return data.H;
}

/// The base rows and columns of H(q) (0-5: the base against every coordinate) into
/// data.H, in O(n); the other entries of data.H are left as they were. Enough for the
/// angular rows of H~ and the reduced Jacobians (what the laws need). Runs forwardKinematics.
template <typename Scalar, typename DQ>
void massMatrixBaseRows(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::MatrixBase<DQ>& q) {
  forwardKinematics(model, data, q);
  detail::crbaPasses(model, data, false);
}

/// Inverse dynamics by the recursive Newton-Euler algorithm: tau = H(q) a + c(q, v)
/// (dim nv) into data.tau; returns it. Runs forwardKinematics and forwardVelocities.
template <typename Scalar, typename DQ, typename DV, typename DA>
const typename DataTpl<Scalar>::VectorX& inverseDynamics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                         const Eigen::MatrixBase<DQ>& q, const Eigen::MatrixBase<DV>& v,
                                                         const Eigen::MatrixBase<DA>& a) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::inverseDynamics", "a", a.size(), model.nv());
  forwardKinematics(model, data, q);
  forwardVelocities(model, data, v);
  detail::rneaPasses(model, data, a);
  return data.tau;
}

/// Nonlinear effects c(q, v) (Coriolis, centrifugal; no gravity in orbit) into data.nle:
/// inverseDynamics at zero acceleration. Returns data.nle.
template <typename Scalar, typename DQ, typename DV>
const typename DataTpl<Scalar>::VectorX& nonlinearEffects(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                          const Eigen::MatrixBase<DQ>& q, const Eigen::MatrixBase<DV>& v) {
  data.nle = inverseDynamics(model, data, q, v, DataTpl<Scalar>::VectorX::Zero(model.nv()));  // a nullary expression: no allocation
  return data.nle;
}

/// Forward dynamics by the articulated-body algorithm (O(n), no mass matrix):
/// vdot = H^-1 (tau - c) into data.ddq (dim nv); returns it. @p tau as in the file
/// comment (dim nv). Runs forwardKinematics and forwardVelocities.
template <typename Scalar, typename DQ, typename DV, typename DT>
const typename DataTpl<Scalar>::VectorX& forwardDynamicsAba(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                            const Eigen::MatrixBase<DQ>& q, const Eigen::MatrixBase<DV>& v,
                                                            const Eigen::MatrixBase<DT>& tau) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::forwardDynamicsAba", "tau", tau.size(), model.nv());
  forwardKinematics(model, data, q);
  forwardVelocities(model, data, v);
  detail::abaPasses(model, data, tau);
  return data.ddq;
}

/// Forward dynamics by the mass matrix and a dense Cholesky factorization (independent of
/// the articulated-body algorithm): vdot = H^-1 (tau - c) into data.ddq; returns it.
template <typename Scalar, typename DQ, typename DV, typename DT>
const typename DataTpl<Scalar>::VectorX& forwardDynamics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                         const Eigen::MatrixBase<DQ>& q, const Eigen::MatrixBase<DV>& v,
                                                         const Eigen::MatrixBase<DT>& tau) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::forwardDynamics", "tau", tau.size(), model.nv());
  nonlinearEffects(model, data, q, v);
  massMatrix(model, data, q);
  data.llt.compute(data.H);
  data.ddq = data.llt.solve(tau - data.nle);
  return data.ddq;
}

}  // namespace rnsim::spatial
