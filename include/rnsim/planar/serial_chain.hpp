/// @file
/// Fixed-size articulated-body kernels for small serial chains.
///
/// A model whose bodies 1..n form one serial chain of revolute joints (body i's parent is
/// body i-1; the paper's robot and planarChain(n)) has ModelTpl::serial_revolute_n == n,
/// set when the model is built. For n <= kMaxFixedChain, forwardDynamicsAba and
/// reducedForwardDynamicsAba run these kernels instead of the general loops: the same
/// algorithm, step for step (detail::articulatedBodyPasses), with the chain length a
/// compile-time constant, every intermediate in local arrays instead of DataTpl's dynamic
/// matrices, no branch on the joint type, an inline sine and cosine (math/sincos.hpp) and
/// the base's 3 x 3 solved by its adjugate (one division instead of the general passes'
/// Cholesky: three square roots and six divisions in a chain). Positions agree with the
/// general algorithm's to 1e-15 and the accelerations are as accurate as its own (against
/// a long double evaluation; tests/unit/planar/test_serial_chain.cpp). Only the results
/// the general functions document are written back to DataTpl (forwardKinematics'
/// fields, q, qd, qdd, rdd). (Sharing the per-body steps with the general passes through
/// inline helpers cost 20-45 ns per call in both, so each keeps its own written-out copy.)
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include "rnsim/control/terms.hpp"
#include "rnsim/math/sincos.hpp"
#include "rnsim/planar/data.hpp"
#include "rnsim/planar/model.hpp"

#if defined(__clang__)
#define RNSIM_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define RNSIM_UNROLL _Pragma("GCC unroll 8")
#else
#define RNSIM_UNROLL
#endif

namespace rnsim {
namespace detail {

/// Longest chain with a fixed-size kernel (each length is one instantiation).
constexpr int kMaxFixedChain = 6;

/// State of one articulated-body evaluation of a serial chain of N revolute joints, body
/// 0 the base: kinematics, spatial velocities [omega; v_O], and the passes' results.
template <typename Scalar, int N>
struct SerialChainAba {
  static constexpr int B = N + 1;
  Scalar ang[B], c[B], s[B], ox[B], oy[B], cx[B], cy[B];  // angle, cos, sin, origin, CoM
  Scalar ex = Scalar(0), ey = Scalar(0);                  // the end-effector
  Scalar v0[B], v1[B], v2[B], cvp1[B], cvp2[B];           // spatial velocity, v x (S thd)
  Scalar U0[B], U1[B], U2[B], Dinv[B], u[B];              // IA S, 1 / (S^T IA S), tau - S^T pA
  Scalar a0 = Scalar(0), a1 = Scalar(0), a2 = Scalar(0);  // the base's spatial acceleration
  Scalar qdd[N];                                          // joint accelerations

  /// forwardKinematics for base position (@p xb, @p yb), angle @p phi and joints @p th.
  template <typename DT>
  void kinematics(const ModelTpl<Scalar>& model, const Scalar& xb, const Scalar& yb, const Scalar& phi,
                  const Eigen::MatrixBase<DT>& th) {
    ang[0] = phi;
    sinCos(ang[0], s[0], c[0]);
    ox[0] = xb;
    oy[0] = yb;
    const auto& b0 = model.bodies[0];
    cx[0] = ox[0] + (c[0] * b0.com(0) - s[0] * b0.com(1));
    cy[0] = oy[0] + (s[0] * b0.com(0) + c[0] * b0.com(1));
    RNSIM_UNROLL
    for (int i = 1; i < B; ++i) {
      const auto& b = model.bodies[i];
      Scalar a = ang[i - 1] + b.joint_angle;
      ox[i] = ox[i - 1] + (c[i - 1] * b.joint_xy(0) - s[i - 1] * b.joint_xy(1));
      oy[i] = oy[i - 1] + (s[i - 1] * b.joint_xy(0) + c[i - 1] * b.joint_xy(1));
      a += b.axis_sign * th(i - 1);
      ang[i] = a;
      sinCos(a, s[i], c[i]);
      cx[i] = ox[i] + (c[i] * b.com(0) - s[i] * b.com(1));
      cy[i] = oy[i] + (s[i] * b.com(0) + c[i] * b.com(1));
    }
    const auto& f = model.endEffector();
    const int e = f.body;
    ex = ox[e] + (c[e] * f.offset(0) - s[e] * f.offset(1));
    ey = oy[e] + (s[e] * f.offset(0) + c[e] * f.offset(1));
  }

  /// Shifts every position by (@p x, @p y) (placeBaseAtCom).
  void translate(const Scalar& x, const Scalar& y) {
    RNSIM_UNROLL
    for (int i = 0; i < B; ++i) {
      ox[i] += x;
      oy[i] += y;
      cx[i] += x;
      cy[i] += y;
    }
    ex += x;
    ey += y;
  }

  /// The kinematics with the base placed so that the system CoM is at @p com (placeBaseAtCom:
  /// at the origin first, then translated; the base origin is then (ox[0], oy[0])). Returns
  /// 1 / M (one division, off the critical path: M is constant).
  template <typename DT, typename DC>
  Scalar kinematicsAtCom(const ModelTpl<Scalar>& model, const Scalar& phi, const Eigen::MatrixBase<DT>& th,
                         const Eigen::MatrixBase<DC>& com) {
    kinematics(model, Scalar(0), Scalar(0), phi, th);
    Scalar mx(0), my(0), M(0);
    RNSIM_UNROLL
    for (int i = 0; i < B; ++i) {
      const Scalar m = model.bodies[i].mass;
      mx += m * cx[i];
      my += m * cy[i];
      M += m;
    }
    const Scalar inv_m = Scalar(1) / M;
    translate(com(0) - mx * inv_m, com(1) - my * inv_m);
    return inv_m;
  }

  /// spatialVelocities with the base at [@p w; @p vx; @p vy] and joint rates @p thd.
  template <typename DT>
  void velocities(const ModelTpl<Scalar>& model, const Scalar& w, const Scalar& vx, const Scalar& vy,
                  const Eigen::MatrixBase<DT>& thd) {
    v0[0] = w;
    v1[0] = vx;
    v2[0] = vy;
    cvp1[0] = cvp2[0] = Scalar(0);
    RNSIM_UNROLL
    for (int i = 1; i < B; ++i) {
      const Scalar sg = model.bodies[i].axis_sign;
      const Scalar S0 = sg, S1 = sg * oy[i], S2 = -sg * ox[i];
      const Scalar qd = thd(i - 1);
      const Scalar j0 = S0 * qd, j1 = S1 * qd, j2 = S2 * qd;
      v0[i] = v0[i - 1] + j0;
      v1[i] = v1[i - 1] + j1;
      v2[i] = v2[i - 1] + j2;
      cvp1[i] = -v0[i] * j2 + v2[i] * j0;
      cvp2[i] = v0[i] * j1 - v1[i] * j0;
    }
  }

  /// Body @p i's articulated inertia @p a and bias force @p p: its own (about the origin,
  /// bias v x* I v) plus its child's @p A, @p P (articulatedBodyPasses).
  void articulated(const ModelTpl<Scalar>& model, int i, const Scalar (&A)[6], const Scalar (&P)[3], Scalar (&a)[6],
                   Scalar (&p)[3]) const {
    const auto& b = model.bodies[i];
    const Scalar m = b.mass;
    const Scalar i00 = b.izz + m * (cx[i] * cx[i] + cy[i] * cy[i]), i01 = -m * cy[i], i02 = m * cx[i];
    const Scalar h1 = i01 * v0[i] + m * v1[i], h2 = i02 * v0[i] + m * v2[i];  // momentum I v (h0 unused)
    a[0] = A[0] + i00; a[1] = A[1] + i01; a[2] = A[2] + i02;
    a[3] = A[3] + m; a[4] = A[4]; a[5] = A[5] + m;
    p[0] = P[0] + v1[i] * h2 - v2[i] * h1;
    p[1] = P[1] - v0[i] * h2;
    p[2] = P[2] + v0[i] * h1;
  }

  /// The articulated-body passes (articulatedBodyPasses) and the base solve.
  template <typename DT>
  void passes(const ModelTpl<Scalar>& model, const Scalar& tau_rw, const Eigen::MatrixBase<DT>& tau_m) {
    Scalar A[6] = {}, P[3] = {};  // the child's articulated inertia and bias force, for its parent
    Scalar a[6], p[3];
    RNSIM_UNROLL
    for (int i = N; i >= 1; --i) {
      articulated(model, i, A, P, a, p);
      const Scalar a00 = a[0], a01 = a[1], a02 = a[2], a11 = a[3], a12 = a[4], a22 = a[5];
      const Scalar sg = model.bodies[i].axis_sign, s0 = sg, s1 = sg * oy[i], s2 = -sg * ox[i];
      U0[i] = a00 * s0 + a01 * s1 + a02 * s2;
      U1[i] = a01 * s0 + a11 * s1 + a12 * s2;
      U2[i] = a02 * s0 + a12 * s1 + a22 * s2;
      Dinv[i] = Scalar(1) / (s0 * U0[i] + s1 * U1[i] + s2 * U2[i]);
      u[i] = tau_m(i - 1) - (s0 * p[0] + s1 * p[1] + s2 * p[2]);
      const Scalar w0 = U0[i] * Dinv[i], w1 = U1[i] * Dinv[i], w2 = U2[i] * Dinv[i];
      const Scalar b00 = a00 - U0[i] * w0, b01 = a01 - U0[i] * w1, b02 = a02 - U0[i] * w2;
      const Scalar b11 = a11 - U1[i] * w1, b12 = a12 - U1[i] * w2, b22 = a22 - U2[i] * w2;
      const Scalar c0 = Scalar(0), c1 = cvp1[i], c2 = cvp2[i];
      // the general passes add to the parent's zeroed sums (0 + x): kept, so that this pass
      // is theirs operation for operation
      A[0] = Scalar(0) + b00; A[1] = Scalar(0) + b01; A[2] = Scalar(0) + b02;
      A[3] = Scalar(0) + b11; A[4] = Scalar(0) + b12; A[5] = Scalar(0) + b22;
      P[0] = Scalar(0) + (p[0] + b00 * c0 + b01 * c1 + b02 * c2 + w0 * u[i]);
      P[1] = Scalar(0) + (p[1] + b01 * c0 + b11 * c1 + b12 * c2 + w1 * u[i]);
      P[2] = Scalar(0) + (p[2] + b02 * c0 + b12 * c1 + b22 * c2 + w2 * u[i]);
    }
    {  // the free base: IA_0 a_0 = [tau_rw, 0, 0] - pA_0, by the adjugate of the symmetric
       // 3 x 3 (one division on the critical path instead of the general passes' Cholesky
       // with its chain of three square roots and six divisions; as accurate, see the file comment)
      articulated(model, 0, A, P, a, p);
      const Scalar f0 = tau_rw - p[0], f1 = -p[1], f2 = -p[2];
      const Scalar k00 = a[3] * a[5] - a[4] * a[4], k01 = a[2] * a[4] - a[1] * a[5], k02 = a[1] * a[4] - a[2] * a[3];
      const Scalar k11 = a[0] * a[5] - a[2] * a[2], k12 = a[1] * a[2] - a[0] * a[4], k22 = a[0] * a[3] - a[1] * a[1];
      const Scalar inv = Scalar(1) / (a[0] * k00 + a[1] * k01 + a[2] * k02);
      a0 = (k00 * f0 + k01 * f1 + k02 * f2) * inv;
      a1 = (k01 * f0 + k11 * f1 + k12 * f2) * inv;
      a2 = (k02 * f0 + k12 * f1 + k22 * f2) * inv;
    }
    // root to tip: accelerations
    Scalar e0 = a0, e1 = a1, e2 = a2;  // the parent's spatial acceleration
    RNSIM_UNROLL
    for (int i = 1; i < B; ++i) {
      const Scalar sg = model.bodies[i].axis_sign;
      const Scalar f0 = e0 + Scalar(0), f1 = e1 + cvp1[i], f2 = e2 + cvp2[i];
      const Scalar dd = (u[i] - (U0[i] * f0 + U1[i] * f1 + U2[i] * f2)) * Dinv[i];
      qdd[i - 1] = dd;
      e0 = f0 + sg * dd;
      e1 = f1 + (sg * oy[i]) * dd;
      e2 = f2 + (-sg * ox[i]) * dd;
    }
  }

  /// Writes forwardKinematics' results (angle, cs, origin, com, dof_origin, dof_axis, ee).
  void storeKinematics(DataTpl<Scalar>& data) const {
    RNSIM_UNROLL
    for (int i = 0; i < B; ++i) {
      data.angle(i) = ang[i];
      data.cs(0, i) = c[i];
      data.cs(1, i) = s[i];
      data.origin(0, i) = ox[i];
      data.origin(1, i) = oy[i];
      data.com(0, i) = cx[i];
      data.com(1, i) = cy[i];
      data.dof_origin(0, 2 + i) = ox[i];
      data.dof_origin(1, 2 + i) = oy[i];
    }
    data.dof_origin.col(0).setZero();
    data.dof_origin.col(1).setZero();
    data.dof_axis.setZero();
    data.dof_axis(0, 0) = Scalar(1);
    data.dof_axis(1, 1) = Scalar(1);
    data.ee(0) = ex;
    data.ee(1) = ey;
  }

  /// data.qdd from the base spatial acceleration (baseAccelerationToQdd) and the joints'.
  void storeQdd(DataTpl<Scalar>& data, const Scalar& obx, const Scalar& oby, const Scalar& vbx,
                const Scalar& vby, const Scalar& w) const {
    data.qdd(0) = a1 - a0 * oby - w * vby;
    data.qdd(1) = a2 + a0 * obx + w * vbx;
    data.qdd(2) = a0;
    for (int k = 0; k < N; ++k) data.qdd(3 + k) = qdd[k];
  }
};

/// forwardDynamicsAba on a serial revolute chain of N joints (see the file comment).
template <int N, typename Scalar, typename DQ, typename DV, typename DT>
void serialChainForwardDynamics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Eigen::MatrixBase<DQ>& q,
                                const Eigen::MatrixBase<DV>& qd, const Scalar& tau_rw,
                                const Eigen::MatrixBase<DT>& tau_m) {
  SerialChainAba<Scalar, N> k;
  k.kinematics(model, q(0), q(1), q(2), q.template tail<N>());
  const Scalar w = qd(2);
  k.velocities(model, w, qd(0) + w * k.oy[0], qd(1) - w * k.ox[0], qd.template tail<N>());
  k.passes(model, tau_rw, tau_m);
  k.storeKinematics(data);
  k.storeQdd(data, k.ox[0], k.oy[0], qd(0), qd(1), w);
}

/// reducedForwardDynamicsAba on a serial revolute chain of N joints (see the file
/// comment): the base placed at the fixed CoM @p com, its translation from zero momentum.
template <int N, typename Scalar, typename DR, typename DRD, typename DC, typename DT>
void serialChainReducedForwardDynamics(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                       const Eigen::MatrixBase<DR>& r, const Eigen::MatrixBase<DRD>& rd,
                                       const Eigen::MatrixBase<DC>& com, const Scalar& tau_rw,
                                       const Eigen::MatrixBase<DT>& tau_m) {
  SerialChainAba<Scalar, N> k;
  const Scalar inv_m = k.kinematicsAtCom(model, r(0), r.template tail<N>(), com);
  const Scalar xb = k.ox[0], yb = k.oy[0];
  const Scalar w = rd(0);
  k.velocities(model, w, Scalar(0) + w * yb, Scalar(0) - w * xb, rd.template tail<N>());
  Scalar px(0), py(0);
  RNSIM_UNROLL
  for (int i = 0; i <= N; ++i) {  // m (v_O + omega perp(c))
    const Scalar m = model.bodies[i].mass;
    px += m * (k.v1[i] - k.v0[i] * k.cy[i]);
    py += m * (k.v2[i] + k.v0[i] * k.cx[i]);
  }
  const Scalar vbx = -px * inv_m, vby = -py * inv_m;
  RNSIM_UNROLL
  for (int i = 0; i <= N; ++i) {  // add the translation [0; v_b] to every body
    k.v1[i] += vbx;
    k.v2[i] += vby;
    const Scalar wj = i > 0 ? model.bodies[i].axis_sign * rd(i) : Scalar(0);
    k.cvp1[i] += vby * wj;
    k.cvp2[i] -= vbx * wj;
  }
  k.passes(model, tau_rw, tau_m);
  data.q(0) = xb;
  data.q(1) = yb;
  data.q.tail(N + 1) = r;
  data.qd(0) = vbx;
  data.qd(1) = vby;
  data.qd.tail(N + 1) = rd;
  k.storeKinematics(data);
  k.storeQdd(data, xb, yb, vbx, vby, w);
  data.rdd(0) = data.qdd(2);
  data.rdd.tail(N) = data.qdd.tail(N);
}

/// terms.x (x_e inertially, ^A x_e = R(-phi_b) (x_e - o_A) in frame {A}), terms.theta and
/// terms.frame from the kinematics in @p k.
template <int N, typename Scalar, typename DT>
void serialChainTaskPosition(const ModelTpl<Scalar>& model, const SerialChainAba<Scalar, N>& k,
                             const Eigen::MatrixBase<DT>& theta, TaskFrame frame, PlanarTermsTpl<Scalar>& terms) {
  if (frame == TaskFrame::A) {
    const int a = model.frameABody();
    const Scalar rx = k.ex - k.ox[a], ry = k.ey - k.oy[a];
    terms.x(0) = k.c[0] * rx + k.s[0] * ry;
    terms.x(1) = k.c[0] * ry - k.s[0] * rx;
  } else {
    terms.x(0) = k.ex;
    terms.x(1) = k.ey;
  }
  terms.theta = theta;
  terms.frame = frame;
}

/// computeFloatingBaseTerms on a serial revolute chain of N joints (see the file comment):
/// the kinematics with the base at the origin, then translated so that the system CoM is at
/// @p com; then, with S_k the bodies k..N that joint k (axis sign s_k, origin o_k) moves and
/// G = @p com, in closed form instead of through the base rows of H:
///   m~wm_k = s_k sum_{i in S_k} [izz_i + m_i (c_i - G) . (c_i - o_k)],  m~w the same over all
///   bodies about o_0 (the angular momentum about the fixed CoM per unit rate, with the base
///   translation that keeps the CoM still), and the end-effector Jacobian's column k
///   s_k perp(x_e - o_k) (zero if joint k does not move x_e), in frame {A} rotated by
///   R(-phi_b), inertially minus s_k (m_Sk / M) perp(c_Sk - o_k) (the base's compensating
///   translation; c_Sk the CoM of S_k).
/// Leaves in @p data forwardKinematics' fields at that placement (data.q included) and
/// the row and column 0 of data.Ht (m~w, m~wm); nothing else.
template <int N, typename Scalar, typename DT, typename DC>
void serialChainFloatingBaseTerms(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Scalar& phi_b,
                                  const Eigen::MatrixBase<DT>& theta, const Eigen::MatrixBase<DC>& com,
                                  TaskFrame frame, PlanarTermsTpl<Scalar>& terms) {
  SerialChainAba<Scalar, N> k;
  const Scalar inv_m = k.kinematicsAtCom(model, phi_b, theta, com);
  const Scalar xb = k.ox[0], yb = k.oy[0];
  const Scalar gx = com(0), gy = com(1);
  const int e = model.endEffector().body;
  const bool in_a = frame == TaskFrame::A;
  const Scalar c = k.c[0], s = k.s[0];
  // tip to base: sums over S_k of m, m (c - G) and izz + m |c - G|^2 (about G, where the
  // positions are small: no cancellation between large squares)
  Scalar sm(0), dx(0), dy(0), sa(0);
  RNSIM_UNROLL
  for (int j = N; j >= 0; --j) {
    const auto& b = model.bodies[j];
    const Scalar ux = k.cx[j] - gx, uy = k.cy[j] - gy;
    sm += b.mass;
    dx += b.mass * ux;
    dy += b.mass * uy;
    sa += b.izz + b.mass * (ux * ux + uy * uy);
    const Scalar ox = k.ox[j], oy = k.oy[j], rx = gx - ox, ry = gy - oy;
    // sum m_i (c_i - G) . (c_i - o_j) = sum m_i |c_i - G|^2 + (sum m_i (c_i - G)) . (G - o_j)
    const Scalar h = sa + (dx * rx + dy * ry);
    if (j == 0) {
      terms.Hw(0, 0) = h;
      data.Ht(0, 0) = h;
      break;
    }
    const Scalar sg = b.axis_sign;
    terms.Hwm(0, j - 1) = sg * h;
    data.Ht(0, j) = data.Ht(j, 0) = sg * h;
    Scalar jx(0), jy(0);  // perp(x_e - o_j) = (-(y_e - o_jy), x_e - o_jx) if joint j moves x_e
    if (j <= e) {
      jx = oy - k.ey;
      jy = k.ex - ox;
    }
    if (in_a) {
      terms.J(0, j - 1) = sg * (c * jx + s * jy);
      terms.J(1, j - 1) = sg * (c * jy - s * jx);
    } else {  // minus (1 / M) perp(sum m_i (c_i - o_j)), sum m_i (c_i - o_j) = (dx, dy) + m_S (G - o_j)
      const Scalar px = dx + sm * rx, py = dy + sm * ry;
      terms.J(0, j - 1) = sg * (jx + py * inv_m);
      terms.J(1, j - 1) = sg * (jy - px * inv_m);
    }
  }
  serialChainTaskPosition(model, k, theta, frame, terms);
  data.q(0) = xb;
  data.q(1) = yb;
  data.q(2) = phi_b;
  data.q.tail(N) = theta;
  k.storeKinematics(data);
}

/// Runs F<N>() for N = model.serial_revolute_n when a fixed-size kernel exists; false
/// (and nothing run) otherwise.
template <typename Scalar, typename F>
bool dispatchSerialChain(const ModelTpl<Scalar>& model, F&& f) {
  switch (model.serial_revolute_n) {
    case 1: f(std::integral_constant<int, 1>()); return true;
    case 2: f(std::integral_constant<int, 2>()); return true;
    case 3: f(std::integral_constant<int, 3>()); return true;
    case 4: f(std::integral_constant<int, 4>()); return true;
    case 5: f(std::integral_constant<int, 5>()); return true;
    case 6: f(std::integral_constant<int, 6>()); return true;
    default: return false;
  }
}

}  // namespace detail
}  // namespace rnsim
