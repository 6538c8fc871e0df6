/// @file
/// Scratch and result buffers of the spatial algorithms, allocated once per model.
///
/// Internally every per-body quantity is in inertial-frame axes about the base origin
/// (a point fixed in space, coinciding with the base frame origin at this instant):
/// motion vectors [omega; v_O] (v_O: velocity of the body point at the base origin),
/// force vectors [n_O; f], spatial inertias about the base origin. So the passes need no
/// coordinate transform between bodies; only the base's own 6 coordinates are turned
/// into the base frame (Pinocchio's free-flyer order [linear; angular]).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/StdVector>
#include <vector>

#include "rnsim/instances.hpp"
#include "rnsim/math/dual.hpp"
#include "rnsim/spatial/model.hpp"

namespace rnsim::spatial {

/// Every buffer an algorithm writes. Construct once with DataTpl(model); afterwards no
/// algorithm allocates.
template <typename Scalar>
struct DataTpl {
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
  using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;
  template <typename T>
  using Array = std::vector<T, Eigen::aligned_allocator<T>>;

  // forwardKinematics
  Vector3 base_position = Vector3::Zero();  ///< p_b, inertial frame [m]
  Array<Matrix3> R;       ///< body orientations (inertial <- body)
  Array<Vector3> p;       ///< body origins relative to the base origin, inertial axes [m]
  Array<Vector3> com;     ///< body CoMs relative to the base origin, inertial axes [m]
  Array<Vector6> S;       ///< joint motion subspace of each body's joint (0 for fixed)
  Array<Matrix6> I;       ///< body spatial inertias about the base origin
  Scalar mass = Scalar(0);  ///< total mass [kg]

  // forwardVelocities and the dynamics passes
  Array<Vector6> v;       ///< body spatial velocities
  Array<Vector6> a;       ///< body spatial accelerations
  Array<Vector6> c;       ///< velocity-product accelerations v_i x S_i thd_i
  Array<Vector6> f;       ///< RNEA: body forces; ABA: articulated bias forces pA
  Array<Matrix6> Ic;      ///< CRBA: composite inertias; ABA: articulated inertias IA
  Array<Vector6> U;       ///< ABA: IA S
  VectorX Dinv;           ///< ABA: 1 / (S^T IA S) (dim nb)
  VectorX u;              ///< ABA: tau - S^T pA (dim nb)
  Eigen::LLT<Matrix6> llt_base;  ///< ABA: factorization of the base's articulated inertia

  // full dynamics (dim nv)
  MatrixX H;         ///< mass matrix (nv x nv)
  VectorX nle;       ///< nonlinear effects c(q, v)
  VectorX tau;       ///< rnea result, and scratch
  VectorX ddq;       ///< forward dynamics result
  Eigen::LLT<MatrixX> llt;  ///< factorization of H

  // reduced dynamics, r_dot = [w_b, theta_dot] (dim nr = 3 + n)
  MatrixX Ht;        ///< H~ (nr x nr)
  VectorX ct;        ///< c~ (dim nr)
  VectorX rdd;       ///< reduced forward dynamics result (dim nr)
  VectorX q;         ///< full q recovered from a reduced state (dim nq)
  VectorX vfull;     ///< full v recovered from a reduced state (dim nv)
  Eigen::LLT<MatrixX> llt_r;  ///< factorization of Ht

  // Jacobians and momentum
  Eigen::Matrix<Scalar, 6, Eigen::Dynamic> J;     ///< frame Jacobian [linear; angular] (6 x nv)
  Eigen::Matrix<Scalar, 3, Eigen::Dynamic> Jcom;  ///< CoM Jacobian (3 x nv)
  Eigen::Matrix<Scalar, 6, Eigen::Dynamic> Jgen;  ///< generalized Jacobian (6 x n)
  Vector6 hg = Vector6::Zero();   ///< centroidal momentum [P; L] (inertial axes, about the CoM)
  Vector3 com_total = Vector3::Zero();  ///< system CoM, inertial frame [m]

  /// Allocates every buffer for @p model.
  // The constructor from a model, copy, move and destructor are defined below the class (not
  // inline), so that translation units that see the library's `extern template`
  // (RNSIM_EXTERN_TEMPLATES) do not compile them again.
  RNSIM_DECLARE_SPECIAL_MEMBERS(DataTpl, ModelTpl<Scalar>)

};

template <typename Scalar>
DataTpl<Scalar>::DataTpl(const ModelTpl<Scalar>& model) : llt(model.nv()), llt_r(model.nr()) {
  const size_t nb = static_cast<size_t>(model.nb());
  const int nv = model.nv(), nr = model.nr(), n = model.nj();
  R.assign(nb, Matrix3::Identity());
  p.assign(nb, Vector3::Zero());
  com.assign(nb, Vector3::Zero());
  S.assign(nb, Vector6::Zero());
  v.assign(nb, Vector6::Zero());
  a.assign(nb, Vector6::Zero());
  c.assign(nb, Vector6::Zero());
  f.assign(nb, Vector6::Zero());
  U.assign(nb, Vector6::Zero());
  I.assign(nb, Matrix6::Zero());
  Ic.assign(nb, Matrix6::Zero());
  Dinv = u = VectorX::Zero(model.nb());
  H = MatrixX::Zero(nv, nv);
  nle = tau = ddq = vfull = VectorX::Zero(nv);
  q = VectorX::Zero(model.nq());
  Ht = MatrixX::Zero(nr, nr);
  ct = rdd = VectorX::Zero(nr);
  J = Eigen::Matrix<Scalar, 6, Eigen::Dynamic>::Zero(6, nv);
  Jcom = Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, nv);
  Jgen = Eigen::Matrix<Scalar, 6, Eigen::Dynamic>::Zero(6, n);
}

RNSIM_DEFAULTED_SPECIAL_MEMBERS(DataTpl)

#ifdef RNSIM_EXTERN_TEMPLATES  // compiled once in src/instances/models.cpp (rnsim::instances)
RNSIM_INSTANCES(extern template, RNSIM_SCALAR_INSTANCES, RNSIM_DATA_INSTANCE)
#endif

using Data = DataTpl<double>;

}  // namespace rnsim::spatial

/// Throws ArgumentError unless @p data was built for the spatial @p model.
#define RNSIM_CHECK_SPATIAL_DATA(function, model, data)                                      \
  do {                                                                                       \
    RNSIM_CHECK_ARGUMENT_SIZE(function, "data (bodies)", (data).R.size(), (model).nb());     \
    RNSIM_CHECK_ARGUMENT_SIZE(function, "data (dofs)", (data).H.rows(), (model).nv());       \
  } while (false)
