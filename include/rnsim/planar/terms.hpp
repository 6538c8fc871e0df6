/// @file
/// The planar backend's fill of control/terms.hpp: the floating-base terms at a reduced
/// state r = [phi_b, theta] with the system CoM fixed, in O(n).
#pragma once

#include "rnsim/planar/geometry.hpp"
#include "rnsim/planar/reduced.hpp"
#include "rnsim/control/terms.hpp"

namespace rnsim {

/// Fills @p terms at base attitude @p phi_b [rad] and joint positions @p theta (dim n)
/// with the system CoM at @p com [m] (inertial frame): H~_w = m~w and H~_wm = m~wm
/// (the angular row of H~, eq. 1), and the end-effector point x with its Jacobian J in
/// @p frame:
///  - TaskFrame::Inertial: x = x_e, J = the theta columns of the end-effector Jacobian
///    with base translation eliminated (reducedEndEffectorJacobian), base attitude held;
///  - TaskFrame::A: x = ^A x_e = R(-phi_b) (x_e - o_1), J = d(^A x_e)/dtheta =
///    R(-phi_b) J_ee,theta: the arm's own Jacobian. Frame {A} translates and rotates with
///    the base, so neither the base translation nor the base attitude enter it.
/// Also leaves in @p data what reducedKinematics and reducedInertiaAngularRow compute (only
/// the base rows of data.H), and data.J_red (inertial frame) or data.J_ee (frame {A}).
/// Allocation-free.
template <typename Scalar, typename DT, typename DC>
void computeFloatingBaseTerms(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data, const Scalar& phi_b,
                              const Eigen::MatrixBase<DT>& theta, const Eigen::MatrixBase<DC>& com, TaskFrame frame,
                              PlanarTermsTpl<Scalar>& terms) {
  const int n = model.nj();
  RNSIM_CHECK_ARGUMENT_SIZE("computeFloatingBaseTerms", "theta", theta.size(), n);
  RNSIM_CHECK_ARGUMENT_SIZE("computeFloatingBaseTerms", "com", com.size(), 2);
  RNSIM_CHECK_ARGUMENT_SIZE("computeFloatingBaseTerms", "terms (joints)", terms.nj(), n);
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

}  // namespace rnsim
