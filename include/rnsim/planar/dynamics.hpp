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

#include "rnsim/planar/kinematics.hpp"
#include "rnsim/planar/serial_chain.hpp"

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

/// The base rows of H (rows and columns 0-2: x_b, y_b, phi_b against every dof) into
/// data.H, in O(n); the other entries of data.H are left as they were. Enough for the
/// angular row of H~ and the reduced end-effector Jacobian (what the laws need).
/// Requires forwardKinematics.
template <typename Scalar>
void massMatrixBaseRows(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data) {
  compositeInertias(model, data);
  // massMatrix's entries with j = x_b, y_b (unit axes) and j = phi_b (axis through o_0: o_j = 0)
  const auto o0 = data.origin.col(0);
  for (int k = 0; k < model.nq(); ++k) {
    const int b = detail::dofSubtree(model, k);
    const Scalar M = data.sub_mass(b);
    const auto S = data.sub_moment.col(b);
    Scalar hx, hy, hphi;
    if (k < 2) {
      hx = k == 0 ? M : Scalar(0);
      hy = k == 1 ? M : Scalar(0);
      hphi = k == 0 ? -S(1) : S(0);
    } else if (detail::dofIsRotation(model, k)) {
      const Scalar sk = detail::dofSign(model, k);
      const Scalar okx = data.dof_origin(0, k) - o0(0), oky = data.dof_origin(1, k) - o0(1);
      hx = -sk * (S(1) - M * oky);
      hy = sk * (S(0) - M * okx);
      hphi = sk * (data.sub_inertia(b) - okx * S(0) - oky * S(1));
    } else {
      const auto ak = data.dof_axis.col(k);
      hx = M * ak(0);
      hy = M * ak(1);
      hphi = S(0) * ak(1) - S(1) * ak(0);  // perp(S) . a_k
    }
    data.H(0, k) = data.H(k, 0) = hx;
    data.H(1, k) = data.H(k, 1) = hy;
    data.H(2, k) = data.H(k, 2) = hphi;
  }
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
  RNSIM_CHECK_ARGUMENT_SIZE("forwardDynamics", "tau_m", tau_m.size(), model.nj());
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

namespace detail {

/// The articulated-body passes (Featherstone, "Rigid Body Dynamics Algorithms", ch. 7)
/// in planar spatial algebra: 3-vectors, every quantity in inertial-frame coordinates
/// about the inertial origin, so no coordinate transform between bodies is needed.
/// Motion m = [omega; v_O] (v_O: velocity of the body point at the origin), force
/// f = [n_O; f]. Requires forwardKinematics and spatialVelocities; writes the joint
/// accelerations into data.qdd.tail(n) and the base spatial acceleration into
/// data.sa.col(0). The base is free, loaded by the wheel torque @p tau_rw (a pure
/// couple); joint k by tau_m(k). Written out in scalars (symmetric 3 x 3 inertias as
/// their 6 entries): for these tiny sizes that is several times faster than Eigen
/// expressions on blocks.
template <typename Scalar, typename DT>
void articulatedBodyPasses(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Scalar& tau_rw,
                           const Eigen::MatrixBase<DT>& tau_m) {
  const int nb = model.nb();
  auto& A = data.IAs;  // children's articulated inertias [a00 a01 a02 a11 a12 a22] per body
  auto& P = data.pA;   // children's articulated bias forces per body
  A.setZero();
  P.setZero();
  Scalar r[6] = {}, rp[3] = {};  // the base's articulated inertia and bias force
  for (int i = nb - 1; i >= 0; --i) {
    const auto& b = model.bodies[i];
    const Scalar m = b.mass, cx = data.com(0, i), cy = data.com(1, i);
    const Scalar v0 = data.sv(0, i), v1 = data.sv(1, i), v2 = data.sv(2, i);
    // own inertia about the origin [[izz + m|c|^2, -m cy, m cx], [., m, 0], [., 0, m]],
    // momentum h = I v and bias force v x* h, added to the children's
    const Scalar i00 = b.izz + m * (cx * cx + cy * cy), i01 = -m * cy, i02 = m * cx;
    const Scalar h0 = i00 * v0 + i01 * v1 + i02 * v2, h1 = i01 * v0 + m * v1, h2 = i02 * v0 + m * v2;
    const Scalar a00 = A(0, i) + i00, a01 = A(1, i) + i01, a02 = A(2, i) + i02;
    const Scalar a11 = A(3, i) + m, a12 = A(4, i), a22 = A(5, i) + m;
    const Scalar p0 = P(0, i) + v1 * h2 - v2 * h1, p1 = P(1, i) - v0 * h2, p2 = P(2, i) + v0 * h1;
    if (i == 0) {
      r[0] = a00; r[1] = a01; r[2] = a02; r[3] = a11; r[4] = a12; r[5] = a22;
      rp[0] = p0; rp[1] = p1; rp[2] = p2;
      break;
    }
    const int p = b.parent;
    if (b.joint == JointType::Fixed) {  // rigidly attached: everything passes to the parent
      A(0, p) += a00; A(1, p) += a01; A(2, p) += a02; A(3, p) += a11; A(4, p) += a12; A(5, p) += a22;
      P(0, p) += p0; P(1, p) += p1; P(2, p) += p2;
      continue;
    }
    const Scalar s0 = data.S(0, i), s1 = data.S(1, i), s2 = data.S(2, i);
    const Scalar U0 = a00 * s0 + a01 * s1 + a02 * s2;
    const Scalar U1 = a01 * s0 + a11 * s1 + a12 * s2;
    const Scalar U2 = a02 * s0 + a12 * s1 + a22 * s2;
    const Scalar Dinv = Scalar(1) / (s0 * U0 + s1 * U1 + s2 * U2);
    const Scalar u = tau_m(b.dof) - (s0 * p0 + s1 * p1 + s2 * p2);
    data.U(0, i) = U0;
    data.U(1, i) = U1;
    data.U(2, i) = U2;
    data.Dinv(i) = Dinv;
    data.u(i) = u;
    // Ia = IA - U U^T / D, passed to the parent with Ia c + pA + U u / D
    const Scalar w0 = U0 * Dinv, w1 = U1 * Dinv, w2 = U2 * Dinv;
    const Scalar b00 = a00 - U0 * w0, b01 = a01 - U0 * w1, b02 = a02 - U0 * w2;
    const Scalar b11 = a11 - U1 * w1, b12 = a12 - U1 * w2, b22 = a22 - U2 * w2;
    const Scalar c0 = data.cvp(0, i), c1 = data.cvp(1, i), c2 = data.cvp(2, i);
    A(0, p) += b00; A(1, p) += b01; A(2, p) += b02; A(3, p) += b11; A(4, p) += b12; A(5, p) += b22;
    P(0, p) += p0 + b00 * c0 + b01 * c1 + b02 * c2 + w0 * u;
    P(1, p) += p1 + b01 * c0 + b11 * c1 + b12 * c2 + w1 * u;
    P(2, p) += p2 + b02 * c0 + b12 * c1 + b22 * c2 + w2 * u;
  }
  // the free base: IA_0 a_0 + pA_0 = [tau_rw, 0, 0] (Cholesky of the 3 x 3, written out)
  {
    using std::sqrt;
    const Scalar f0 = tau_rw - rp[0], f1 = -rp[1], f2 = -rp[2];
    const Scalar l00 = sqrt(r[0]);
    const Scalar l10 = r[1] / l00, l20 = r[2] / l00;
    const Scalar l11 = sqrt(r[3] - l10 * l10);
    const Scalar l21 = (r[4] - l20 * l10) / l11;
    const Scalar l22 = sqrt(r[5] - l20 * l20 - l21 * l21);
    const Scalar y0 = f0 / l00, y1 = (f1 - l10 * y0) / l11, y2 = (f2 - l20 * y0 - l21 * y1) / l22;
    const Scalar x2 = y2 / l22, x1 = (y1 - l21 * x2) / l11;
    data.sa(0, 0) = (y0 - l10 * x1 - l20 * x2) / l00;
    data.sa(1, 0) = x1;
    data.sa(2, 0) = x2;
  }
  // root to leaves: accelerations
  for (int i = 1; i < nb; ++i) {
    const auto& b = model.bodies[i];
    const int p = b.parent;
    if (b.joint == JointType::Fixed) {
      data.sa.col(i) = data.sa.col(p);
      continue;
    }
    const Scalar e0 = data.sa(0, p) + data.cvp(0, i), e1 = data.sa(1, p) + data.cvp(1, i),
                 e2 = data.sa(2, p) + data.cvp(2, i);
    const Scalar qdd = (data.u(i) - (data.U(0, i) * e0 + data.U(1, i) * e1 + data.U(2, i) * e2)) * data.Dinv(i);
    data.qdd(3 + b.dof) = qdd;
    data.sa(0, i) = e0 + data.S(0, i) * qdd;
    data.sa(1, i) = e1 + data.S(1, i) * qdd;
    data.sa(2, i) = e2 + data.S(2, i) * qdd;
  }
}

/// Joint motion subspaces (data.S) and body spatial velocities (data.sv) for joint rates
/// @p thd (dim n), with the base at spatial velocity @p v0 = [omega_b; v_O]; also the
/// velocity-product accelerations data.cvp = v_i x (S_i thd_i). Requires
/// forwardKinematics.
template <typename Scalar, typename DV>
void spatialVelocities(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::Matrix<Scalar, 3, 1>& v0,
                       const Eigen::MatrixBase<DV>& thd) {
  data.sv.col(0) = v0;
  for (int i = 1; i < model.nb(); ++i) {
    const auto& b = model.bodies[i];
    const int p = b.parent;
    auto S = data.S.col(i);
    if (b.joint == JointType::Fixed) {
      S.setZero();
      data.sv.col(i) = data.sv.col(p);
      data.cvp.col(i).setZero();
      continue;
    }
    if (b.joint == JointType::Revolute) {  // rotation about the joint point o: [1; o_y; -o_x]
      const auto o = data.origin.col(i);
      S << b.axis_sign, b.axis_sign * o(1), -b.axis_sign * o(0);
    } else {  // translation along the axis: [0; a]
      const auto a = data.dof_axis.col(3 + b.dof);
      S << Scalar(0), a(0), a(1);
    }
    const Scalar qd = thd(b.dof);
    const Eigen::Matrix<Scalar, 3, 1> vj = S * qd;
    data.sv.col(i) = data.sv.col(p) + vj;
    const auto v = data.sv.col(i);  // v x vj (motion cross product)
    data.cvp(0, i) = Scalar(0);
    data.cvp(1, i) = -v(0) * vj(2) + v(2) * vj(0);
    data.cvp(2, i) = v(0) * vj(1) - v(1) * vj(0);
  }
}

/// Spatial velocity [omega; v_O] of the base from its origin @p o, the origin's velocity
/// @p vb and the base rate @p w: v_O = v_b - w perp(o).
template <typename Scalar, typename DO, typename DV>
Eigen::Matrix<Scalar, 3, 1> baseSpatialVelocity(const Eigen::MatrixBase<DO>& o, const Eigen::MatrixBase<DV>& vb,
                                                const Scalar& w) {
  return Eigen::Matrix<Scalar, 3, 1>(w, vb(0) + w * o(1), vb(1) - w * o(0));
}

/// data.qdd(0..2) from the base spatial acceleration data.sa.col(0) = [dw; a_O]: the
/// origin's acceleration is a_b = a_O + dw perp(o) + w perp(v_b).
template <typename Scalar, typename DO, typename DV>
void baseAccelerationToQdd(DataTpl<Scalar>& data, const Eigen::MatrixBase<DO>& o, const Eigen::MatrixBase<DV>& vb,
                           const Scalar& w) {
  const auto a0 = data.sa.col(0);
  data.qdd(0) = a0(1) - a0(0) * o(1) - w * vb(1);
  data.qdd(1) = a0(2) + a0(0) * o(0) + w * vb(0);
  data.qdd(2) = a0(0);
}

}  // namespace detail

/// Full forward dynamics by the articulated-body algorithm in planar spatial algebra
/// (O(n), no mass matrix): the same equations as forwardDynamics, H qddot + c =
/// [0, 0, tau_rw, tau_m], solved without forming H. Result in data.qdd (dim nq);
/// returns it. Requires nothing beforehand (runs forwardKinematics itself).
template <typename Scalar, typename DQ, typename DV, typename DT>
const typename DataTpl<Scalar>::VectorX& forwardDynamicsAba(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                                            const Eigen::MatrixBase<DQ>& q,
                                                            const Eigen::MatrixBase<DV>& qd,
                                                            const Scalar& tau_rw,
                                                            const Eigen::MatrixBase<DT>& tau_m) {
  RNSIM_CHECK_ARGUMENT_SIZE("forwardDynamicsAba", "qd", qd.size(), model.nq());
  RNSIM_CHECK_ARGUMENT_SIZE("forwardDynamicsAba", "tau_m", tau_m.size(), model.nj());
  if (detail::dispatchSerialChain(model, [&](auto n) {  // fixed-size kernel (serial_chain.hpp)
        RNSIM_CHECK_DATA("forwardDynamicsAba", model, data);
        RNSIM_CHECK_ARGUMENT_SIZE("forwardDynamicsAba", "q", q.size(), model.nq());
        detail::serialChainForwardDynamics<decltype(n)::value>(model, data, q, qd, tau_rw, tau_m);
      }))
    return data.qdd;
  forwardKinematics(model, data, q);
  const Scalar w = qd(2);
  const auto o = data.origin.col(0);
  const auto vb = qd.template head<2>();
  detail::spatialVelocities(model, data, detail::baseSpatialVelocity(o, vb, w), qd.tail(model.nj()));
  detail::articulatedBodyPasses(model, data, tau_rw, tau_m);
  detail::baseAccelerationToQdd(data, o, vb, w);
  return data.qdd;
}

}  // namespace rnsim
