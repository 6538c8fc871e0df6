/// @file
/// The spatial model with the base translation eliminated by linear-momentum
/// conservation (../shared/SPATIAL.md, eq. 1 in 3D), for zero linear momentum (the
/// system CoM stays where it is).
///
/// Reduced state: positions s = [quaternion of the base (x, y, z, w) (4), theta (n)]
/// (dim 4 + n) with the fixed system CoM g, velocities r_dot = [w_b (base frame), theta_dot]
/// (dim nr = 3 + n). The base position follows from g, its linear velocity from P = 0:
/// v_b = -H_vr r_dot / M (H_vv = M I_3 in the base frame). The reduced equations are the
/// Schur complement of the full ones, exactly:
///   H~ r_ddot + c~ = tau_r,   H~ = H_rr - H_rv H_vr / M,   c~ = c_r - H_rv c_v / M,
/// tau_r = [base moment n_b (3); joint torques (n)]. The first three rows are the angular
/// momentum about the CoM in the base frame: L_b = H~_w w_b + H~_wm theta_dot (+ the
/// wheels' momentum).
#pragma once

#include "rnsim/spatial/dynamics.hpp"
#include "rnsim/spatial/momentum.hpp"

namespace rnsim::spatial {

/// Full coordinates of a reduced state: data.q = [p_b, s] with p_b placing the system CoM
/// at @p g [m]; forward kinematics at that q. @p s: [quaternion, theta] (dim 4 + n).
/// Returns data.q.
template <typename Scalar, typename DS, typename DG>
const typename DataTpl<Scalar>::VectorX& placeBaseAtCom(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                        const Eigen::MatrixBase<DS>& s, const Eigen::MatrixBase<DG>& g) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::placeBaseAtCom", "s", s.size(), 4 + model.nj());
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::placeBaseAtCom", "g", g.size(), 3);
  data.q.template head<3>().setZero();
  data.q.tail(4 + model.nj()) = s;
  forwardKinematics(model, data, data.q);
  data.base_position = g - comFromBase(model, data);  // the body positions are relative to it
  data.q.template head<3>() = data.base_position;
  return data.q;
}

/// Full velocity data.vfull = [v_b, r_dot] with the base linear velocity v_b (base frame)
/// that makes the linear momentum zero, and the body velocities at it (data.v, data.c).
/// Requires forwardKinematics (placeBaseAtCom). Returns data.vfull.
template <typename Scalar, typename DR>
const typename DataTpl<Scalar>::VectorX& baseVelocityFromMomentum(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                                  const Eigen::MatrixBase<DR>& rd) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::baseVelocityFromMomentum", "rd", rd.size(), model.nr());
  data.vfull.template head<3>().setZero();
  data.vfull.tail(model.nr()) = rd;
  forwardVelocities(model, data, data.vfull);
  // a base translation at v_w (inertial axes) adds v_w to every body's v_O: P = P' + M v_w
  const Vector3Tpl<Scalar> vw = -linearMomentum(model, data) / data.mass;
  data.vfull.template head<3>() = data.R[0].transpose() * vw;
  for (int i = 0; i < model.nb(); ++i) {
    data.v[i].template tail<3>() += vw;
    const int k = model.bodies[i].dof;
    if (k >= 0) data.c[i] = crossMotion<Scalar>(data.v[i], (data.S[i] * data.vfull(6 + k)).eval());
  }
  return data.vfull;
}

/// H~ = H_rr - H_rv H_vr / M (nr x nr) into data.Ht from data.H (after massMatrix).
/// Returns data.Ht.
template <typename Scalar>
const typename DataTpl<Scalar>::MatrixX& reducedInertia(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  const int nr = model.nr();
  const auto Hvr = data.H.block(0, 3, 3, nr);
  data.Ht = data.H.bottomRightCorner(nr, nr);
  data.Ht.noalias() -= (Scalar(1) / data.mass) * (Hvr.transpose() * Hvr);
  return data.Ht;
}

/// The angular rows of H~ (rows and columns 0-2 of data.Ht: H~_w and H~_wm, the terms the
/// reactionless laws read) from the base rows of data.H, O(n); the rest of data.Ht is
/// left as it was. Requires massMatrixBaseRows or massMatrix.
template <typename Scalar>
void reducedInertiaAngularRow(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  const int nr = model.nr();
  const auto Hv = data.H.block(0, 3, 3, nr);  // H_vr (linear base rows against r)
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < nr; ++j)
      data.Ht(i, j) = data.Ht(j, i) = data.H(3 + i, 3 + j) - Hv.col(i).dot(Hv.col(j)) / data.mass;
}

/// H~_w and H~_wm at positions @p s with the system CoM at @p g: placeBaseAtCom,
/// massMatrixBaseRows' passes, reducedInertiaAngularRow; O(n). data.Ht rows 0-2 (and
/// columns 0-2) are set, data.H's base rows, data.q and the kinematics. Returns data.Ht.
template <typename Scalar, typename DS, typename DG>
const typename DataTpl<Scalar>::MatrixX& reducedAngularTerms(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                             const Eigen::MatrixBase<DS>& s, const Eigen::MatrixBase<DG>& g) {
  placeBaseAtCom(model, data, s, g);
  detail::crbaPasses(model, data, false);
  reducedInertiaAngularRow(model, data);
  return data.Ht;
}

/// Every term of the reduced equations at (s, r_dot) with the system CoM at @p g:
/// data.Ht (H~), data.ct (c~), data.q and data.vfull (the full state), data.H, data.nle.
/// Returns data.Ht.
template <typename Scalar, typename DS, typename DR, typename DG>
const typename DataTpl<Scalar>::MatrixX& reducedDynamics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                         const Eigen::MatrixBase<DS>& s, const Eigen::MatrixBase<DR>& rd,
                                                         const Eigen::MatrixBase<DG>& g) {
  placeBaseAtCom(model, data, s, g);  // the one forward-kinematics pass
  baseVelocityFromMomentum(model, data, rd);
  detail::rneaPasses(model, data, DataTpl<Scalar>::VectorX::Zero(model.nv()));  // a nullary expression: no allocation
  data.nle = data.tau;
  detail::crbaPasses(model, data);
  reducedInertia(model, data);
  const int nr = model.nr();
  const Vector3Tpl<Scalar> cv = data.nle.template head<3>() / data.mass;
  data.ct = data.nle.tail(nr);
  data.ct.noalias() -= data.H.block(0, 3, 3, nr).transpose() * cv;
  return data.Ht;
}

/// Reduced forward dynamics by the Schur complement and a dense Cholesky factorization:
/// r_ddot = H~^-1 (tau_r - c~) into data.rdd (dim nr); returns it. @p tau_r: [n_b; tau_m].
template <typename Scalar, typename DS, typename DR, typename DG, typename DT>
const typename DataTpl<Scalar>::VectorX& reducedForwardDynamics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                                const Eigen::MatrixBase<DS>& s,
                                                                const Eigen::MatrixBase<DR>& rd,
                                                                const Eigen::MatrixBase<DG>& g,
                                                                const Eigen::MatrixBase<DT>& tau_r) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::reducedForwardDynamics", "tau_r", tau_r.size(), model.nr());
  reducedDynamics(model, data, s, rd, g);
  data.llt_r.compute(data.Ht);
  data.rdd = data.llt_r.solve(tau_r - data.ct);
  return data.rdd;
}

/// Reduced forward dynamics by the articulated-body algorithm (O(n), no H~): the base
/// placed by the CoM, v_b from P = 0, then the articulated-body passes with the base force
/// zero (one kinematics and one velocity pass in all).
/// r_ddot into data.rdd (dim nr); returns it. Also leaves data.q, data.vfull, data.ddq.
template <typename Scalar, typename DS, typename DR, typename DG, typename DT>
const typename DataTpl<Scalar>::VectorX& reducedForwardDynamicsAba(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                                   const Eigen::MatrixBase<DS>& s,
                                                                   const Eigen::MatrixBase<DR>& rd,
                                                                   const Eigen::MatrixBase<DG>& g,
                                                                   const Eigen::MatrixBase<DT>& tau_r) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::reducedForwardDynamicsAba", "tau_r", tau_r.size(), model.nr());
  placeBaseAtCom(model, data, s, g);
  baseVelocityFromMomentum(model, data, rd);
  data.tau.template head<3>().setZero();
  data.tau.tail(model.nr()) = tau_r;
  detail::abaPasses(model, data, data.tau);
  data.rdd = data.ddq.tail(model.nr());
  return data.rdd;
}

/// Jacobian of frame @p frame (6 x nr into @p Jr, rows [linear; angular], inertial axes)
/// with respect to r_dot = [w_b, theta_dot], the base translation eliminated by P = 0:
/// J_r = J_(:, 3:) - J_(:, 0:3) H_vr / M. Its joint columns are the J_v of the
/// reactionless laws (../shared/SPATIAL.md). Requires massMatrix (or reducedDynamics).
template <typename Scalar, typename DJ>
void reducedFrameJacobian(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, int frame, Eigen::MatrixBase<DJ>& Jr) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::reducedFrameJacobian", "Jr rows", Jr.rows(), 6);
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::reducedFrameJacobian", "Jr columns", Jr.cols(), model.nr());
  frameJacobian(model, data, frame, data.J);
  const int nr = model.nr();
  const Eigen::Matrix<Scalar, 6, 3> Jv = data.J.template leftCols<3>() / data.mass;
  Jr = data.J.rightCols(nr);
  Jr.noalias() -= Jv * data.H.block(0, 3, 3, nr);
}

/// Generalized Jacobian of frame @p frame (Umetani & Yoshida 1989; 6 x n into data.Jgen,
/// returned): frame velocity for joint rates theta_dot with the whole momentum of the
/// system zero (no wheels spinning): J* = J_m - J_b H_bb^-1 H_bm. Requires massMatrix.
/// Uses data.J as scratch.
template <typename Scalar>
const Eigen::Matrix<Scalar, 6, Eigen::Dynamic>& generalizedJacobian(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                                    int frame) {
  frameJacobian(model, data, frame, data.J);
  data.llt_base.compute(data.H.template topLeftCorner<6, 6>());
  const int n = model.nj();
  data.Jgen = data.H.topRightCorner(6, n);
  data.llt_base.solveInPlace(data.Jgen);  // H_bb^-1 H_bm
  data.J.rightCols(n).noalias() -= data.J.template leftCols<6>() * data.Jgen;
  data.Jgen = data.J.rightCols(n);
  return data.Jgen;
}

}  // namespace rnsim::spatial
