/// @file
/// The planar backend's fill of control/terms.hpp: the floating-base terms at a reduced
/// state r = [phi_b, theta] with the system CoM fixed, in O(n).
#pragma once

#include "rnsim/planar/geometry.hpp"
#include "rnsim/planar/reduced.hpp"
#include "rnsim/planar/serial_chain.hpp"
#include "rnsim/control/terms.hpp"
#include "rnsim/instances.hpp"

namespace rnsim {

namespace detail {
template <typename Scalar>
void floatingBaseTerms(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Scalar& phi_b,
                       const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>& theta,
                       const Eigen::Matrix<Scalar, 2, 1>& com, TaskFrame frame, PlanarTermsTpl<Scalar>& terms);
}  // namespace detail

/// Fills @p terms at base attitude @p phi_b [rad] and joint positions @p theta (dim n)
/// with the system CoM at @p com [m] (inertial frame): H~_w = m~w and H~_wm = m~wm
/// (the angular row of H~, eq. 1), and the end-effector point x with its Jacobian J in
/// @p frame:
///  - TaskFrame::Inertial: x = x_e, J = the theta columns of the end-effector Jacobian
///    with base translation eliminated (reducedEndEffectorJacobian), base attitude held;
///  - TaskFrame::A: x = ^A x_e = R(-phi_b) (x_e - o_1), J = d(^A x_e)/dtheta =
///    R(-phi_b) J_ee,theta: the arm's own Jacobian. Frame {A} translates and rotates with
///    the base, so neither the base translation nor the base attitude enter it.
/// Also leaves in @p data forwardKinematics' fields at the reduced state (data.q included,
/// the base placed so that the system CoM is at @p com) and the row and column 0 of data.Ht
/// (m~w, m~wm). In double, a serial chain of up to detail::kMaxFixedChain revolute joints
/// (ModelTpl::serial_revolute_n) runs the fixed-size kernel
/// detail::serialChainFloatingBaseTerms (closed form, planar/serial_chain.hpp); other models
/// and scalars the general passes (reducedKinematics with the base rows of data.H,
/// reducedInertiaAngularRow and the end-effector Jacobian), which leave more in @p data.
/// The two agree to round-off (tests/unit/planar/test_serial_chain.cpp), in Dual too; Dual
/// (the dynamic mode's pass) keeps the general passes because the dynamic mode's base
/// attitude sits at a noise floor that round-off moves by a factor of ten (BENCHMARKS.md,
/// "Fixed-size floating-base terms"). Allocation-free for a contiguous @p theta (a vector or a
/// segment of one; any other expression is first copied into a vector).
template <typename Scalar, typename DT, typename DC>
void computeFloatingBaseTerms(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Scalar& phi_b,
                              const Eigen::MatrixBase<DT>& theta, const Eigen::MatrixBase<DC>& com, TaskFrame frame,
                              PlanarTermsTpl<Scalar>& terms) {
  const int n = model.nj();
  RNSIM_CHECK_ARGUMENT_SIZE("computeFloatingBaseTerms", "theta", theta.size(), n);
  RNSIM_CHECK_ARGUMENT_SIZE("computeFloatingBaseTerms", "com", com.size(), 2);
  RNSIM_CHECK_ARGUMENT_SIZE("computeFloatingBaseTerms", "terms (joints)", terms.nj(), n);
  detail::floatingBaseTerms<Scalar>(model, data, phi_b, theta.derived(), com.derived(), frame, terms);
}

namespace detail {

/// computeFloatingBaseTerms on concrete argument types (one instantiation per scalar,
/// compiled once for double and Dual in rnsim::instances; theta contiguous, so a vector
/// or a segment of one binds without a copy). Sizes checked by the caller.
template <typename Scalar>
void floatingBaseTerms(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Scalar& phi_b,
                       const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>& theta,
                       const Eigen::Matrix<Scalar, 2, 1>& com, TaskFrame frame, PlanarTermsTpl<Scalar>& terms) {
  const int n = model.nj();
  if constexpr (std::is_same<Scalar, double>::value)  // double only: see the function comment
    if (detail::dispatchSerialChain(model, [&](auto N) {
          detail::serialChainFloatingBaseTerms<decltype(N)::value>(model, data, phi_b, theta, com, frame, terms);
        }))
      return;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& r = data.rrhs;  // scratch of dim nr
  r(0) = phi_b;
  r.tail(n) = theta;
  reducedKinematics(model, data, r, com, /*full_mass_matrix=*/false);
  reducedInertiaAngularRow(model, data);
  terms.theta = theta;
  terms.Hw(0, 0) = data.Ht(0, 0);
  terms.Hwm = data.Ht.row(0).tail(n);
  terms.frame = frame;
  if (frame == TaskFrame::Inertial) {
    reducedEndEffectorJacobian(model, data);
    terms.x = data.ee;
    terms.J = data.J_red.rightCols(n);
  } else {
    endEffectorJacobian(model, data);
    // R(-phi_b) = [[c, s], [-s, c]], with the base's cosine and sine from forwardKinematics
    const Scalar c = data.cs(0, 0), s = data.cs(1, 0);
    const Eigen::Matrix<Scalar, 2, 1> rel = data.ee - data.origin.col(model.frameABody());
    terms.x = planar::rotate(c, Scalar(-s), rel);
    for (int k = 0; k < n; ++k) terms.J.col(k) = planar::rotate(c, Scalar(-s), data.J_ee.col(3 + k));
  }
}

}  // namespace detail

/// The floating-base terms src/instances/terms.cpp compiles (rnsim::instances).
#define RNSIM_PLANAR_TERMS_INSTANCE(PREFIX, S)                                                                    \
  PREFIX void detail::floatingBaseTerms<S>(const ModelTpl<S>&, DataTpl<S>&, const S&,                            \
                                           const Eigen::Ref<const Eigen::Matrix<S, Eigen::Dynamic, 1>>&,          \
                                           const Eigen::Matrix<S, 2, 1>&, TaskFrame, PlanarTermsTpl<S>&);
#ifdef RNSIM_EXTERN_TEMPLATES
RNSIM_INSTANCES(extern template, RNSIM_SCALAR_INSTANCES, RNSIM_PLANAR_TERMS_INSTANCE)
#endif

}  // namespace rnsim
