/// @file
/// Reduced dynamics of eq. (1) (PAPER.md): base translation eliminated by linear
/// momentum conservation with zero linear momentum, so the system CoM stays fixed.
/// Reduced coordinates r = [phi_b, theta] (dim nr = 1 + n).
///
/// With p = 0 the base translational velocity is v_b = -H_vr rdot / M (H_vv = M I2), and
/// the reduced equations are the Schur complement of the full ones (Nenchev & Yoshida
/// 1999, "tilde" formulation):
///   H~ = H_rr - H_rv H_vr / M,   c~ = c_r - H_rv c_v / M,
/// H~ = [[m~w, m~wm], [m~wm^T, M~m]], c~ = [c~w; c~m]. The term H Sdot rdot drops out
/// because H_vv is a multiple of the identity.
#pragma once

#include "rnsim/algorithm/dynamics.hpp"

namespace rnsim {

/// Positions of the reduced state: full q (data.q) recovered from r (dim nr) and the
/// fixed system CoM @p com [m]; forward kinematics and the mass matrix at that q
/// (data.origin, data.com, data.ee, data.H, ...). Returns the base position.
template <typename Scalar, typename DR, typename DC>
Eigen::Matrix<Scalar, 2, 1> reducedKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                              const Eigen::MatrixBase<DR>& r,
                                              const Eigen::MatrixBase<DC>& com) {
  data.q(0) = Scalar(0);
  data.q(1) = Scalar(0);
  data.q.tail(model.nj() + 1) = r;
  forwardKinematics(model, data, data.q);
  massMatrix(model, data);  // translation invariant; also fills the composites
  const Eigen::Matrix<Scalar, 2, 1> xb = com - data.sub_moment.col(0) / data.sub_mass(0);
  data.q.template head<2>() = xb;
  data.origin.colwise() += xb;
  data.com.colwise() += xb;
  data.dof_origin.rightCols(model.nq() - 2).colwise() += xb;
  data.ee += xb;
  return xb;
}

/// Base translational velocity that keeps the linear momentum zero, for the current
/// data.H (after reducedKinematics) and reduced velocity @p rd (dim nr).
template <typename Scalar, typename DR>
Eigen::Matrix<Scalar, 2, 1> baseVelocityFromMomentum(const ModelTpl<Scalar>& model,
                                                     const DataTpl<Scalar>& data,
                                                     const Eigen::MatrixBase<DR>& rd) {
  const int nr = model.nj() + 1;
  const Scalar M = data.H(0, 0);
  Eigen::Matrix<Scalar, 2, 1> v;
  v(0) = -data.H.row(0).segment(2, nr).dot(rd) / M;
  v(1) = -data.H.row(1).segment(2, nr).dot(rd) / M;
  return v;
}

/// Reduced inertia H~ = H_rr - H_rv H_vr / M of eq. (1) into data.Ht (nr x nr), from
/// data.H (after reducedKinematics or massMatrix). Position-level only. Returns data.Ht.
template <typename Scalar>
const typename DataTpl<Scalar>::MatrixX& reducedInertia(const ModelTpl<Scalar>& model,
                                                        DataTpl<Scalar>& data) {
  const int nr = model.nj() + 1;
  const Scalar M = data.H(0, 0);
  for (int j = 0; j < nr; ++j) {
    const Scalar hx = data.H(0, 2 + j) / M, hy = data.H(1, 2 + j) / M;
    for (int i = j; i < nr; ++i) {
      const Scalar v = data.H(2 + i, 2 + j) - hx * data.H(0, 2 + i) - hy * data.H(1, 2 + i);
      data.Ht(i, j) = v;
      data.Ht(j, i) = v;
    }
  }
  return data.Ht;
}

/// Every term of eq. (1) at reduced state (r, rd) with system CoM @p com: data.Ht
/// (m~w, m~wm, M~m), data.ct (c~w, c~m), the full q, qdot (data.q, data.qd) and all
/// kinematics. Returns data.Ht.
template <typename Scalar, typename DR, typename DRD, typename DC>
const typename DataTpl<Scalar>::MatrixX& reducedDynamics(const ModelTpl<Scalar>& model,
                                                         DataTpl<Scalar>& data,
                                                         const Eigen::MatrixBase<DR>& r,
                                                         const Eigen::MatrixBase<DRD>& rd,
                                                         const Eigen::MatrixBase<DC>& com) {
  const int nr = model.nj() + 1;
  reducedKinematics(model, data, r, com);
  data.qd.template head<2>() = baseVelocityFromMomentum(model, data, rd);
  data.qd.tail(nr) = rd;
  forwardVelocities(model, data, data.qd);
  nonlinearEffects(model, data);
  reducedInertia(model, data);
  const Scalar M = data.H(0, 0);
  for (int j = 0; j < nr; ++j)
    data.ct(j) = data.c(2 + j) - (data.H(0, 2 + j) * data.c(0) + data.H(1, 2 + j) * data.c(1)) / M;
  return data.Ht;
}

/// Reduced forward dynamics: H~ rddot + c~ = [tau_rw; tau_m] (eq. 1). Result in
/// data.rdd (dim nr); returns it. Also leaves every reducedDynamics output in data.
template <typename Scalar, typename DR, typename DRD, typename DC, typename DT>
const typename DataTpl<Scalar>::VectorX& reducedForwardDynamics(
    const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::MatrixBase<DR>& r,
    const Eigen::MatrixBase<DRD>& rd, const Eigen::MatrixBase<DC>& com, const Scalar& tau_rw,
    const Eigen::MatrixBase<DT>& tau_m) {
  reducedDynamics(model, data, r, rd, com);
  data.rrhs(0) = tau_rw;
  data.rrhs.tail(model.nj()) = tau_m;
  data.rrhs -= data.ct;
  data.llt_r.compute(data.Ht);
  data.rdd = data.rrhs;
  data.llt_r.solveInPlace(data.rdd);
  return data.rdd;
}

/// End-effector Jacobian with base translation eliminated (2 x nr): v_e = J_red rdot
/// under zero linear momentum. Requires reducedKinematics (or reducedDynamics).
template <typename Scalar>
const Eigen::Matrix<Scalar, 2, Eigen::Dynamic>& reducedEndEffectorJacobian(
    const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  const int nr = model.nj() + 1;
  endEffectorJacobian(model, data);
  const Scalar M = data.H(0, 0);
  for (int j = 0; j < nr; ++j)
    data.J_red.col(j) = data.J_ee.col(2 + j) - (data.J_ee.col(0) * data.H(0, 2 + j) +
                                                 data.J_ee.col(1) * data.H(1, 2 + j)) / M;
  return data.J_red;
}

/// Generalized Jacobian (2 x n) of Umetani & Yoshida (1989): v_e = J_gen dtheta when the
/// total linear and angular momentum are zero, i.e. w_b = -m~wm dtheta / m~w (eq. 2).
/// Requires reducedKinematics; computes data.J_red and data.Ht on the way.
template <typename Scalar>
const Eigen::Matrix<Scalar, 2, Eigen::Dynamic>& generalizedJacobian(const ModelTpl<Scalar>& model,
                                                                     DataTpl<Scalar>& data) {
  reducedEndEffectorJacobian(model, data);
  const int n = model.nj();
  reducedInertia(model, data);
  const Scalar mw = data.Ht(0, 0);
  for (int k = 0; k < n; ++k) data.J_gen.col(k) = data.J_red.col(1 + k) - data.J_red.col(0) * (data.Ht(0, 1 + k) / mw);
  return data.J_gen;
}

}  // namespace rnsim
