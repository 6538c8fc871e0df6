/// @file
/// Scratch and result buffers for the algorithms, allocated once per model.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "rnsim/instances.hpp"
#include "rnsim/math/dual.hpp"

#include "rnsim/planar/model.hpp"

namespace rnsim {

/// Every buffer an algorithm writes. Construct once with DataTpl(model); afterwards no
/// algorithm allocates. Positions are in the inertial frame unless noted.
template <typename Scalar>
struct DataTpl {
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Matrix2X = Eigen::Matrix<Scalar, 2, Eigen::Dynamic>;
  using Vector2 = Eigen::Matrix<Scalar, 2, 1>;

  // forwardKinematics
  VectorX angle;    ///< absolute body angle (dim nb) [rad]
  Matrix2X cs;      ///< cosine (row 0) and sine (row 1) of each body angle (2 x nb)
  Matrix2X origin;  ///< body frame origins (2 x nb) [m]
  Matrix2X com;     ///< body CoMs (2 x nb) [m]
  Matrix2X dof_origin;  ///< origin of each generalized dof's axis (2 x nq)
  Matrix2X dof_axis;    ///< prismatic-like dofs: unit axis in the plane (2 x nq)
  Vector2 ee;       ///< end-effector position [m]

  // forwardVelocities (velocity-product accelerations are with qddot = 0)
  VectorX omega;       ///< body angular velocities (dim nb) [rad/s]
  Matrix2X v_origin;   ///< body origin velocities (2 x nb)
  Matrix2X v_com;      ///< body CoM velocities (2 x nb)
  Matrix2X a0_origin;  ///< origin accelerations at qddot = 0 (2 x nb)
  Matrix2X a0_com;     ///< CoM accelerations at qddot = 0 (2 x nb)

  // composite quantities of each subtree, positions relative to the base origin
  VectorX sub_mass;      ///< subtree mass (dim nb)
  Matrix2X sub_moment;   ///< subtree first moment sum m (c - o_0) (2 x nb)
  VectorX sub_inertia;   ///< subtree polar inertia about o_0 (dim nb)
  Matrix2X sub_force;    ///< subtree sum of m a0 (2 x nb)
  VectorX sub_torque;    ///< subtree sum of (c - o_0) x m a0 (dim nb)

  // full dynamics
  MatrixX H;        ///< mass matrix (nq x nq)
  VectorX c;        ///< velocity-dependent terms (dim nq)
  VectorX qdd;      ///< forwardDynamics result (dim nq)
  VectorX rhs;      ///< scratch (dim nq)
  Eigen::LLT<MatrixX> llt;  ///< factorization of H

  // articulated-body forward dynamics (planar spatial algebra, inertial-frame coordinates
  // about the inertial origin: motion [omega; v_O], force [n_O; f])
  using Matrix3X = Eigen::Matrix<Scalar, 3, Eigen::Dynamic>;
  Matrix3X sv;      ///< body spatial velocities (3 x nb)
  Matrix3X sa;      ///< body spatial accelerations (3 x nb)
  Matrix3X S;       ///< joint motion subspace of each body's joint (3 x nb; 0 for fixed)
  Matrix3X cvp;     ///< velocity-product acceleration of each joint (3 x nb)
  Matrix3X pA;      ///< children's contributions to each articulated bias force (3 x nb)
  Matrix3X U;       ///< IA S (3 x nb)
  VectorX Dinv;     ///< 1 / (S^T IA S) (dim nb)
  VectorX u;        ///< tau - S^T pA (dim nb)
  /// children's contributions to each articulated inertia, [a00 a01 a02 a11 a12 a22] (6 x nb)
  Eigen::Matrix<Scalar, 6, Eigen::Dynamic> IAs;

  // reduced (base translation eliminated) dynamics, r = [phi_b, theta]
  MatrixX Ht;       ///< reduced inertia [[m~w, m~wm], [m~wm^T, M~m]] (nr x nr), nr = 1+n
  VectorX ct;       ///< reduced nonlinear terms [c~w; c~m] (dim nr)
  VectorX rdd;      ///< reducedForwardDynamics result (dim nr)
  VectorX rrhs;     ///< scratch (dim nr)
  Eigen::LLT<MatrixX> llt_r;  ///< factorization of Ht
  VectorX q;        ///< full coordinates recovered from a reduced state (dim nq)
  VectorX qd;       ///< full velocities recovered from a reduced state (dim nq)

  // Jacobians
  Eigen::Matrix<Scalar, 2, Eigen::Dynamic> J_ee;   ///< end-effector point Jacobian (2 x nq)
  Eigen::Matrix<Scalar, 3, Eigen::Dynamic> J_body; ///< body CoM Jacobian [v; omega] (3 x nq)
  Eigen::Matrix<Scalar, 2, Eigen::Dynamic> J_red;  ///< EE Jacobian, translation eliminated (2 x nr)
  Eigen::Matrix<Scalar, 2, Eigen::Dynamic> J_gen;  ///< generalized Jacobian (2 x n)

  // (the controllers' scratch is control/workspace.hpp's LawWorkspaceTpl, not here)

  /// Allocates every buffer for @p model.
  // The LLTs are built in place: Eigen's LLT(Index) leaves its status unset, so copying
  // one (as an assignment would) reads an uninitialized enum (UBSan reports it).
  // The constructor from a model, copy, move and destructor are defined below the class (not
  // inline), so that translation units that see the library's `extern template`
  // (RNSIM_EXTERN_TEMPLATES) do not compile them again.
  RNSIM_DECLARE_SPECIAL_MEMBERS(DataTpl, ModelTpl<Scalar>)

};

template <typename Scalar>
DataTpl<Scalar>::DataTpl(const ModelTpl<Scalar>& model) : llt(model.nq()), llt_r(model.nj() + 1) {
  const int nb = model.nb(), nq = model.nq(), nr = 1 + model.nj(), n = model.nj();
  angle = VectorX::Zero(nb);
  origin = cs = com = v_origin = v_com = a0_origin = a0_com = Matrix2X::Zero(2, nb);
  dof_origin = dof_axis = Matrix2X::Zero(2, nq);
  ee.setZero();
  omega = sub_mass = sub_inertia = sub_torque = VectorX::Zero(nb);
  sub_moment = sub_force = Matrix2X::Zero(2, nb);
  sv = sa = S = cvp = pA = U = Matrix3X::Zero(3, nb);
  Dinv = u = VectorX::Zero(nb);
  IAs = Eigen::Matrix<Scalar, 6, Eigen::Dynamic>::Zero(6, nb);
  H = MatrixX::Zero(nq, nq);
  c = qdd = rhs = q = qd = VectorX::Zero(nq);
  Ht = MatrixX::Zero(nr, nr);
  ct = rdd = rrhs = VectorX::Zero(nr);
  J_ee = Eigen::Matrix<Scalar, 2, Eigen::Dynamic>::Zero(2, nq);
  J_body = Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, nq);
  J_red = Eigen::Matrix<Scalar, 2, Eigen::Dynamic>::Zero(2, nr);
  J_gen = Eigen::Matrix<Scalar, 2, Eigen::Dynamic>::Zero(2, n);
}

RNSIM_DEFAULTED_SPECIAL_MEMBERS(DataTpl)

#ifdef RNSIM_EXTERN_TEMPLATES  // compiled once in src/instances/models.cpp (rnsim::instances)
RNSIM_INSTANCES(extern template, RNSIM_SCALAR_INSTANCES, RNSIM_DATA_INSTANCE)
#endif

using Data = DataTpl<double>;

}  // namespace rnsim
