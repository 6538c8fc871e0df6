/// @file
/// Diagnostics of the PTP laws: singularity measures, stall detection, the accessible
/// area of eq. (10) and frame {A} transforms.
#pragma once

#include "rnsim/instances.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "rnsim/planar/geometry.hpp"
#include "rnsim/errors.hpp"
#include "rnsim/planar/kinematics.hpp"

namespace rnsim {

/// Smallest singular value of a 2 x k matrix (k >= 1), closed form from the 2 x 2
/// Gram matrix J J^T (0 when the rank is below 2, e.g. k = 1).
template <typename DJ>
typename DJ::Scalar smallestSingularValue(const Eigen::MatrixBase<DJ>& J) {
  using Scalar = typename DJ::Scalar;
  using std::sqrt;
  const Eigen::Matrix<Scalar, 2, 2> A = J * J.transpose();
  const Scalar tr = A(0, 0) + A(1, 1);
  const Scalar det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
  Scalar disc = tr * tr / Scalar(4) - det;
  if (disc < Scalar(0)) disc = Scalar(0);
  Scalar lmin = tr / Scalar(2) - sqrt(disc);
  if (lmin < Scalar(0)) lmin = Scalar(0);
  return sqrt(lmin);
}

/// Smallest singular value of a D x k matrix (D fixed, k >= 1, double): the square root of
/// the smallest eigenvalue of the D x D Gram matrix J J^T (0 when the rank is below D).
template <int D>
double smallestSingularValue(const Eigen::Ref<const Eigen::Matrix<double, D, Eigen::Dynamic>>& J) {
  const Eigen::Matrix<double, D, D> A = J * J.transpose();
  const double lmin =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>>(A, Eigen::EigenvaluesOnly).eigenvalues()(0);
  return lmin > 0 ? std::sqrt(lmin) : 0.0;
}
/// Yoshikawa's manipulability sqrt(det(J J^T)) of a D x k matrix (D fixed, double): the
/// product of its singular values (0 when the rank is below D).
template <int D>
double manipulability(const Eigen::Ref<const Eigen::Matrix<double, D, Eigen::Dynamic>>& J) {
  const Eigen::Matrix<double, D, D> A = J * J.transpose();
  const auto ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>>(A, Eigen::EigenvaluesOnly).eigenvalues();
  double w = 1;
  for (int i = 0; i < D; ++i) w *= ev(i) > 0 ? ev(i) : 0.0;
  return std::sqrt(w);
}
/// smallestSingularValue for 3 x k.
inline double smallestSingularValue3(const Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>& J) {
  return smallestSingularValue<3>(J);
}

/// Determinant of a 2 x 2 matrix (e.g. J^_v23 of the paper's 3R arm).
template <typename DJ>
typename DJ::Scalar det2(const Eigen::MatrixBase<DJ>& J) {
  return J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
}

/// The drive ratio of the transposed-Jacobian laws (6) and (8): |J^T dx| / (sigma |dx|)
/// with sigma = sqrt(trace J J^T) (>= sigma_max(J)); 0 when J vanishes, NaN when dx does.
/// Column by column: no temporary of J's width (allocation-free in the samples).
template <typename DJ, typename DX>
double driveRatio(const Eigen::MatrixBase<DJ>& J, const Eigen::MatrixBase<DX>& dx) {
  double drive2 = 0, trace = 0;
  for (Eigen::Index k = 0; k < J.cols(); ++k) {
    const double c = static_cast<double>(J.col(k).dot(dx));
    drive2 += c * c;
    trace += static_cast<double>(J.col(k).squaredNorm());
  }
  const double e = static_cast<double>(dx.norm());
  if (e == 0) return std::numeric_limits<double>::quiet_NaN();
  return trace > 0 ? std::sqrt(drive2) / (std::sqrt(trace) * e) : 0.0;
}

/// Stall test for the transposed-Jacobian laws (6) and (8): the error @p dx is not small
/// (|dx| > @p err_tol [m]) but the joint-space drive J^T dx vanishes relative to it,
/// |J^T dx| <= @p rel_tol * sigma_max(J) * |dx|. Then the law is at an equilibrium short
/// of its target (dx in the null space of J^T).
template <typename DJ, typename DX>
bool isStalled(const Eigen::MatrixBase<DJ>& J, const Eigen::MatrixBase<DX>& dx, double err_tol, double rel_tol) {
  if (static_cast<double>(dx.norm()) <= err_tol) return false;
  return driveRatio(J, dx) <= rel_tol;
}

/// Accessible area of eq. (10) for a serial arm whose first joint on the path to the
/// end-effector is the attitude joint: link lengths l_k between successive joint axes
/// (the last to the end-effector point), R_ex = -l_1 + sum_{k>1} l_k.
struct AccessibleArea {
  double radius = 0;        ///< R_ex [m] (may be <= 0: then no such area)
  double attitude_link = 0; ///< l_1 [m]
  double free_reach = 0;    ///< sum of the free links' lengths [m]
  bool valid = false;       ///< l_1 < free_reach (eq. 10's condition)
};

/// Computes R_ex for @p model. The path from the base to the end-effector must be a
/// chain of revolute joints; throws ModelError otherwise.
inline AccessibleArea accessibleArea(const Model& model) {
  Data data(model);
  forwardKinematics(model, data, Eigen::VectorXd::Zero(model.nq()));
  std::vector<int> chain;  // moving bodies from the base to the EE body
  for (int b = model.endEffector().body; b > 0; b = model.bodies[b].parent)
    if (model.bodies[b].joint != JointType::Fixed) chain.insert(chain.begin(), b);
  if (chain.size() < 2)
    throw ModelError("accessible area: the end-effector chain of '" + model.name + "' needs at least two joints");
  for (int b : chain)
    if (model.bodies[b].joint != JointType::Revolute)
      throw ModelError("accessible area: joint '" + model.bodies[b].joint_name + "' is not revolute");
  AccessibleArea a;
  for (size_t k = 0; k < chain.size(); ++k) {
    const Eigen::Vector2d from = data.origin.col(chain[k]);
    const Eigen::Vector2d to = k + 1 < chain.size() ? Eigen::Vector2d(data.origin.col(chain[k + 1])) : Eigen::Vector2d(data.ee);
    const double l = (to - from).norm();
    if (k == 0) a.attitude_link = l; else a.free_reach += l;
  }
  a.radius = a.free_reach - a.attitude_link;
  a.valid = a.attitude_link < a.free_reach;
  return a;
}

/// Frame {A} (CONVENTIONS.md): origin at the attitude joint's axis (joint 1 for the
/// paper), axes parallel to the base frame. Inertial point @p x -> {A}, given the
/// joint-1 origin @p o1 and base attitude @p phi_b (after forwardKinematics).
template <typename Scalar, typename DX, typename DO>
Eigen::Matrix<Scalar, 2, 1> inertialToA(const Eigen::MatrixBase<DX>& x, const Eigen::MatrixBase<DO>& o1,
                                        const Scalar& phi_b) {
  return planar::rotate(Scalar(-phi_b), Eigen::Matrix<Scalar, 2, 1>(x - o1));
}

/// {A} point @p xa -> inertial frame.
template <typename Scalar, typename DX, typename DO>
Eigen::Matrix<Scalar, 2, 1> aToInertial(const Eigen::MatrixBase<DX>& xa, const Eigen::MatrixBase<DO>& o1,
                                        const Scalar& phi_b) {
  return Eigen::Matrix<Scalar, 2, 1>(o1 + planar::rotate(phi_b, xa));
}

/// The diagnostics src/instances/terms.cpp compiles (rnsim::instances).
#define RNSIM_DIAGNOSTICS_INSTANCES(PREFIX, X) X(PREFIX, 3) X(PREFIX, 6)
#define RNSIM_DIAGNOSTICS_INSTANCE(PREFIX, D)                                                           \
  PREFIX double smallestSingularValue<D>(const Eigen::Ref<const Eigen::Matrix<double, D, Eigen::Dynamic>>&); \
  PREFIX double manipulability<D>(const Eigen::Ref<const Eigen::Matrix<double, D, Eigen::Dynamic>>&);
#ifdef RNSIM_EXTERN_TEMPLATES
RNSIM_INSTANCES(extern template, RNSIM_DIAGNOSTICS_INSTANCES, RNSIM_DIAGNOSTICS_INSTANCE)
#endif

}  // namespace rnsim
