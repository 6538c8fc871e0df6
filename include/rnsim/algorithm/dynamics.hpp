/// @file
/// Mass matrix, velocity-dependent terms and forward dynamics of the full planar model
/// (generalized coordinates q = [x_b, y_b, phi_b, theta], dim nq = 3 + n).
///
/// The mass matrix uses subtree (composite) mass, first moment and polar inertia, so
/// H_jk for an ancestor dof j of dof k is a closed form of the subtree of k (planar
/// composite-rigid-body algorithm, Featherstone, "Rigid Body Dynamics Algorithms",
/// ch. 6, specialised to 3-vector planar algebra). c(q, qdot) is inverse dynamics at
/// qddot = 0 (planar RNEA, ch. 5). Both are O(n * depth) and allocation-free.
#pragma once

#include "rnsim/algorithm/kinematics.hpp"

namespace rnsim {

namespace detail {

/// True if generalized dof k acts like a rotation (phi_b or a revolute joint).
template <typename Scalar>
inline bool dofIsRotation(const ModelTpl<Scalar>& model, int k) {
  return k == 2 || (k >= 3 && model.bodies[model.dof_body[k - 3]].joint == JointType::Revolute);
}
/// Sign of a rotation dof (axis +z or -z).
template <typename Scalar>
inline Scalar dofSign(const ModelTpl<Scalar>& model, int k) {
  return k < 3 ? Scalar(1) : model.bodies[model.dof_body[k - 3]].axis_sign;
}
/// Body whose subtree generalized dof k moves.
template <typename Scalar>
inline int dofSubtree(const ModelTpl<Scalar>& model, int k) {
  return k < 3 ? 0 : model.dof_body[k - 3];
}

}  // namespace detail

/// Subtree masses, first moments and polar inertias about the base origin
/// (data.sub_mass, data.sub_moment, data.sub_inertia). Requires forwardKinematics.
template <typename Scalar>
void compositeInertias(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  const auto o0 = data.origin.col(0);
  for (int i = 0; i < model.nb(); ++i) {
    const auto& b = model.bodies[i];
    const Eigen::Matrix<Scalar, 2, 1> r = data.com.col(i) - o0;
    data.sub_mass(i) = b.mass;
    data.sub_moment.col(i) = b.mass * r;
    data.sub_inertia(i) = b.izz + b.mass * r.squaredNorm();
  }
  for (int i = model.nb() - 1; i > 0; --i) {
    const int p = model.bodies[i].parent;
    data.sub_mass(p) += data.sub_mass(i);
    data.sub_moment.col(p) += data.sub_moment.col(i);
    data.sub_inertia(p) += data.sub_inertia(i);
  }
}

/// Mass matrix H(q) (nq x nq, symmetric positive definite) into data.H; returns it.
/// Requires forwardKinematics at q.
template <typename Scalar>
const typename DataTpl<Scalar>::MatrixX& massMatrix(const ModelTpl<Scalar>& model,
                                                    DataTpl<Scalar>& data) {
  using planar::perp;
  compositeInertias(model, data);
  const auto o0 = data.origin.col(0);
  const int nq = model.nq();
  for (int k = 0; k < nq; ++k) {
    const int b = detail::dofSubtree(model, k);
    const Scalar M = data.sub_mass(b);
    const auto S = data.sub_moment.col(b);
    const Scalar J = data.sub_inertia(b);
    const bool rk = detail::dofIsRotation(model, k);
    const Eigen::Matrix<Scalar, 2, 1> ok = data.dof_origin.col(k) - o0;
    const auto ak = data.dof_axis.col(k);
    const Scalar sk = detail::dofSign(model, k);
    for (int j : model.support[b]) {
      if (j > k) break;
      const bool rj = detail::dofIsRotation(model, j);
      const Eigen::Matrix<Scalar, 2, 1> oj = data.dof_origin.col(j) - o0;
      const auto aj = data.dof_axis.col(j);
      Scalar h;
      if (rj && rk) {
        h = detail::dofSign(model, j) * sk * (J - (oj + ok).dot(S) + M * oj.dot(ok));
      } else if (!rj && rk) {
        h = sk * aj.dot(perp(S - M * ok));
      } else if (rj && !rk) {
        h = detail::dofSign(model, j) * perp(S - M * oj).dot(ak);
      } else {
        h = M * aj.dot(ak);
      }
      data.H(j, k) = h;
      data.H(k, j) = h;
    }
  }
  // Entries between dofs on different branches stay at the zero DataTpl set them to.
  return data.H;
}

/// Velocity-dependent generalized forces c(q, qdot) (Coriolis and centrifugal, dim nq)
/// into data.c; returns it. Requires forwardKinematics and forwardVelocities.
template <typename Scalar>
const typename DataTpl<Scalar>::VectorX& nonlinearEffects(const ModelTpl<Scalar>& model,
                                                          DataTpl<Scalar>& data) {
  const auto o0 = data.origin.col(0);
  for (int i = 0; i < model.nb(); ++i) {
    const Eigen::Matrix<Scalar, 2, 1> f = model.bodies[i].mass * data.a0_com.col(i);
    data.sub_force.col(i) = f;
    data.sub_torque(i) = planar::cross(data.com.col(i) - o0, f);
  }
  for (int i = model.nb() - 1; i > 0; --i) {
    const int p = model.bodies[i].parent;
    data.sub_force.col(p) += data.sub_force.col(i);
    data.sub_torque(p) += data.sub_torque(i);
  }
  for (int k = 0; k < model.nq(); ++k) {
    const int b = detail::dofSubtree(model, k);
    const auto F = data.sub_force.col(b);
    if (detail::dofIsRotation(model, k)) {
      data.c(k) = detail::dofSign(model, k) *
                  (data.sub_torque(b) - planar::cross(data.dof_origin.col(k) - o0, F));
    } else {
      data.c(k) = data.dof_axis.col(k).dot(F);
    }
  }
  return data.c;
}

/// Full forward dynamics H qddot + c = [0, 0, tau_rw, tau_m]: no external force on the
/// base, a reaction-wheel torque @p tau_rw [N m] on it and joint torques @p tau_m
/// (dim n). Result in data.qdd (dim nq); returns it. Factorizes H with a dense Cholesky,
/// independently of the reduced formulation.
template <typename Scalar, typename DQ, typename DV, typename DT>
const typename DataTpl<Scalar>::VectorX& forwardDynamics(const ModelTpl<Scalar>& model,
                                                         DataTpl<Scalar>& data,
                                                         const Eigen::MatrixBase<DQ>& q,
                                                         const Eigen::MatrixBase<DV>& qd,
                                                         const Scalar& tau_rw,
                                                         const Eigen::MatrixBase<DT>& tau_m) {
  forwardKinematics(model, data, q);
  forwardVelocities(model, data, qd);
  massMatrix(model, data);
  nonlinearEffects(model, data);
  data.rhs(0) = Scalar(0);
  data.rhs(1) = Scalar(0);
  data.rhs(2) = tau_rw;
  data.rhs.tail(model.nj()) = tau_m;
  data.rhs -= data.c;
  data.llt.compute(data.H);
  data.qdd = data.rhs;
  data.llt.solveInPlace(data.qdd);
  return data.qdd;
}

}  // namespace rnsim
