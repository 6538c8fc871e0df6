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

#include "rnsim/planar/dynamics.hpp"

namespace rnsim {

namespace detail {

/// Moves the kinematics computed with the base origin at 0 so that the system CoM is at
/// @p com: @p moment is sum m_i c_i (base at 0), @p mass the total mass. Sets data.q's
/// base position; returns it.
template <typename Scalar, typename DC, typename DM>
Eigen::Matrix<Scalar, 2, 1> placeBaseAtCom(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                           const Eigen::MatrixBase<DC>& com, const Eigen::MatrixBase<DM>& moment,
                                           const Scalar& mass) {
  const Eigen::Matrix<Scalar, 2, 1> xb = com - moment / mass;
  data.q.template head<2>() = xb;
  data.origin.colwise() += xb;
  data.com.colwise() += xb;
  data.dof_origin.rightCols(model.nq() - 2).colwise() += xb;
  data.ee += xb;
  return xb;
}

}  // namespace detail

/// Positions of the reduced state: full q (data.q) recovered from r (dim nr) and the
/// fixed system CoM @p com [m]; forward kinematics and the mass matrix at that q
/// (data.origin, data.com, data.ee, data.H, ...). Returns the base position.
/// With @p full_mass_matrix false only the base rows of data.H are computed
/// (massMatrixBaseRows, O(n)).
template <typename Scalar, typename DR, typename DC>
Eigen::Matrix<Scalar, 2, 1> reducedKinematics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                              const Eigen::MatrixBase<DR>& r,
                                              const Eigen::MatrixBase<DC>& com, bool full_mass_matrix = true) {
  RNSIM_CHECK_ARGUMENT_SIZE("reducedKinematics", "r", r.size(), model.nj() + 1);
  RNSIM_CHECK_ARGUMENT_SIZE("reducedKinematics", "com", com.size(), 2);
  data.q(0) = Scalar(0);
  data.q(1) = Scalar(0);
  data.q.tail(model.nj() + 1) = r;
  forwardKinematics(model, data, data.q);
  if (full_mass_matrix)  // translation invariant; both also fill the composites
    massMatrix(model, data);
  else
    massMatrixBaseRows(model, data);
  return detail::placeBaseAtCom(model, data, com, data.sub_moment.col(0), data.sub_mass(0));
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

/// The angular row of H~ (m~w, m~wm: data.Ht row and column 0) from the base rows of
/// data.H, O(n). The rest of data.Ht is left as it was.
template <typename Scalar>
void reducedInertiaAngularRow(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  const int nr = model.nj() + 1;
  const Scalar M = data.H(0, 0);
  const Scalar hx = data.H(0, 2) / M, hy = data.H(1, 2) / M;
  for (int i = 0; i < nr; ++i)
    data.Ht(i, 0) = data.Ht(0, i) = data.H(2 + i, 2) - hx * data.H(0, 2 + i) - hy * data.H(1, 2 + i);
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
  RNSIM_CHECK_ARGUMENT_SIZE("reducedDynamics", "rd", rd.size(), nr);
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
  RNSIM_CHECK_ARGUMENT_SIZE("reducedForwardDynamics", "tau_m", tau_m.size(), model.nj());
  reducedDynamics(model, data, r, rd, com);
  data.rrhs(0) = tau_rw;
  data.rrhs.tail(model.nj()) = tau_m;
  data.rrhs -= data.ct;
  data.llt_r.compute(data.Ht);
  data.rdd = data.rrhs;
  data.llt_r.solveInPlace(data.rdd);
  return data.rdd;
}

/// Reduced forward dynamics of eq. (1) by the articulated-body algorithm (O(n), no H~):
/// the base position follows from the fixed CoM @p com, its translational velocity from
/// zero linear momentum, and the full free-floating ABA (forwardDynamicsAba's passes)
/// gives rddot = [dw_b, ddtheta], the same as reducedForwardDynamics without forming or
/// factorizing H~. Result in data.rdd (dim nr); returns it. Also leaves the kinematics
/// (data.q, data.qd, data.origin, data.com, data.ee, ...) and data.qdd.
template <typename Scalar, typename DR, typename DRD, typename DC, typename DT>
const typename DataTpl<Scalar>::VectorX& reducedForwardDynamicsAba(
    const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::MatrixBase<DR>& r,
    const Eigen::MatrixBase<DRD>& rd, const Eigen::MatrixBase<DC>& com, const Scalar& tau_rw,
    const Eigen::MatrixBase<DT>& tau_m) {
  using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
  const int n = model.nj(), nb = model.nb();
  RNSIM_CHECK_ARGUMENT_SIZE("reducedForwardDynamicsAba", "r", r.size(), n + 1);
  RNSIM_CHECK_ARGUMENT_SIZE("reducedForwardDynamicsAba", "rd", rd.size(), n + 1);
  RNSIM_CHECK_ARGUMENT_SIZE("reducedForwardDynamicsAba", "com", com.size(), 2);
  RNSIM_CHECK_ARGUMENT_SIZE("reducedForwardDynamicsAba", "tau_m", tau_m.size(), n);
  if (detail::dispatchSerialChain(model, [&](auto k) {  // fixed-size kernel (serial_chain.hpp)
        RNSIM_CHECK_DATA("reducedForwardDynamicsAba", model, data);
        detail::serialChainReducedForwardDynamics<decltype(k)::value>(model, data, r, rd, com, tau_rw, tau_m);
      }))
    return data.rdd;
  data.q(0) = Scalar(0);
  data.q(1) = Scalar(0);
  data.q.tail(n + 1) = r;
  forwardKinematics(model, data, data.q);
  // base position from the fixed CoM (the base origin is at 0 so far)
  Vector2 moment = Vector2::Zero();
  Scalar M(0);
  for (int i = 0; i < nb; ++i) {
    moment += model.bodies[i].mass * data.com.col(i);
    M += model.bodies[i].mass;
  }
  const Vector2 xb = detail::placeBaseAtCom(model, data, com, moment, M);
  // velocities with v_b = 0, then the base translation that makes the momentum zero
  const Scalar w = rd(0);
  detail::spatialVelocities(model, data, detail::baseSpatialVelocity(xb, Vector2::Zero(), w), rd.tail(n));
  Vector2 p = Vector2::Zero();
  for (int i = 0; i < nb; ++i) {  // m (v_O + omega perp(c))
    const auto v = data.sv.col(i);
    const auto c = data.com.col(i);
    p += model.bodies[i].mass * Vector2(v(1) - v(0) * c(1), v(2) + v(0) * c(0));
  }
  const Vector2 vb = -p / M;
  data.qd.template head<2>() = vb;
  data.qd.tail(n + 1) = rd;
  for (int i = 0; i < nb; ++i) {  // add the translation [0; v_b] to every body
    data.sv(1, i) += vb(0);
    data.sv(2, i) += vb(1);
    const Scalar wj = i > 0 && model.bodies[i].joint != JointType::Fixed ? data.S(0, i) * rd(1 + model.bodies[i].dof)
                                                                        : Scalar(0);
    data.cvp(1, i) += vb(1) * wj;  // [0; v_b] x [wj; ...]
    data.cvp(2, i) -= vb(0) * wj;
  }
  detail::articulatedBodyPasses(model, data, tau_rw, tau_m);
  detail::baseAccelerationToQdd(data, xb, vb, w);
  data.rdd(0) = data.qdd(2);
  data.rdd.tail(n) = data.qdd.tail(n);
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
