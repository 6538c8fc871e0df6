/// @file
/// Momentum and energy of the spatial model, body by body (independent of the mass
/// matrix): linear momentum, centroidal angular momentum with the wheels' stored
/// momentum, kinetic energy.
#pragma once

#include "rnsim/spatial/kinematics.hpp"

namespace rnsim::spatial {

/// Linear momentum P = M rdot_g [kg m/s], inertial frame. Requires forwardKinematics and
/// forwardVelocities.
template <typename Scalar>
Vector3Tpl<Scalar> linearMomentum(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  Vector3Tpl<Scalar> P = Vector3Tpl<Scalar>::Zero();
  for (int i = 0; i < model.nb(); ++i) {
    const auto w = data.v[i].template head<3>();
    P += model.bodies[i].mass * (data.v[i].template tail<3>() + w.cross(data.com[i]));
  }
  return P;
}

/// Centroidal momentum [P; L] (inertial axes; L about the system CoM) into data.hg and
/// returned: L = sum_i (I_i w_i + m_i (c_i - g) x (cdot_i - gdot)) + R_b sum_k h_k a_k,
/// the wheels' axial momenta @p h (dim nw) [N m s] included (Pinocchio's
/// computeCentroidalMomentum, plus the wheels). Requires forwardKinematics and
/// forwardVelocities.
template <typename Scalar, typename DH>
const Vector6Tpl<Scalar>& centroidalMomentum(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                             const Eigen::MatrixBase<DH>& h) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::centroidalMomentum", "h", h.size(), model.nw());
  const Vector3Tpl<Scalar> g = comFromBase(model, data);
  Vector3Tpl<Scalar> P = Vector3Tpl<Scalar>::Zero(), L = Vector3Tpl<Scalar>::Zero();
  for (int i = 0; i < model.nb(); ++i) {
    const BodyTpl<Scalar>& b = model.bodies[i];
    const Vector3Tpl<Scalar> w = data.v[i].template head<3>();
    const Vector3Tpl<Scalar> vc = data.v[i].template tail<3>() + w.cross(data.com[i]);
    P += b.mass * vc;
    L += data.R[i] * (b.inertia * (data.R[i].transpose() * w)) + b.mass * (data.com[i] - g).cross(vc);
  }
  // sum m (c - g) x (cdot - gdot) = sum m (c - g) x cdot, since sum m (c - g) = 0
  for (int k = 0; k < model.nw(); ++k) L += h(k) * (data.R[0] * model.wheels[k].axis.template cast<Scalar>());
  data.hg << P, L;
  return data.hg;
}

/// Centroidal momentum at (@p q, @p v) with wheel momenta @p h, as
/// centroidalMomentum(model, data, h) after forwardKinematics and forwardVelocities, but
/// without the spatial inertias the momentum does not need (Pinocchio's
/// computeCentroidalMomentum(model, data, q, v)). Returns data.hg.
template <typename Scalar, typename DQ, typename DV, typename DH>
const Vector6Tpl<Scalar>& centroidalMomentum(const ModelTpl<Scalar>& model, DataTpl<Scalar>& data,
                                             const Eigen::MatrixBase<DQ>& q, const Eigen::MatrixBase<DV>& v,
                                             const Eigen::MatrixBase<DH>& h) {
  detail::bodyPlacements(model, data, q, false);
  forwardVelocities(model, data, v);
  return centroidalMomentum(model, data, h);
}

/// Kinetic energy of the bodies sum_i (m_i |cdot_i|^2 + w_i^T I_i w_i) / 2 [J] (the
/// wheels' axial energy h_k^2 / (2 J_k) is wheelEnergy()). Requires forwardKinematics
/// and forwardVelocities.
template <typename Scalar>
Scalar kineticEnergy(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  Scalar T(0);
  for (int i = 0; i < model.nb(); ++i) {
    const BodyTpl<Scalar>& b = model.bodies[i];
    const Vector3Tpl<Scalar> w = data.v[i].template head<3>();
    const Vector3Tpl<Scalar> vc = data.v[i].template tail<3>() + w.cross(data.com[i]);
    const Vector3Tpl<Scalar> wb = data.R[i].transpose() * w;
    T += Scalar(0.5) * (b.mass * vc.squaredNorm() + wb.dot(b.inertia * wb));
  }
  return T;
}

/// Axial kinetic energy of the wheels sum_k h_k^2 / (2 J_k) [J] for momenta @p h.
template <typename Scalar, typename DH>
Scalar wheelEnergy(const ModelTpl<Scalar>& model, const Eigen::MatrixBase<DH>& h) {
  RNSIM_CHECK_ARGUMENT_SIZE("spatial::wheelEnergy", "h", h.size(), model.nw());
  Scalar E(0);
  for (int k = 0; k < model.nw(); ++k) E += h(k) * h(k) / Scalar(2 * model.wheels[k].inertia);
  return E;
}

}  // namespace rnsim::spatial
