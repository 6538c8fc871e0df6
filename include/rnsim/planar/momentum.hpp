/// @file
/// System centre of mass, momenta and kinetic energy of the full model. All require
/// forwardKinematics (and forwardVelocities for the velocity-dependent ones).
#pragma once

#include "rnsim/planar/kinematics.hpp"

namespace rnsim {

/// System centre of mass [m] (inertial frame).
template <typename Scalar>
Eigen::Matrix<Scalar, 2, 1> centerOfMass(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  Eigen::Matrix<Scalar, 2, 1> s = Eigen::Matrix<Scalar, 2, 1>::Zero();
  Scalar m(0);
  for (int i = 0; i < model.nb(); ++i) {
    s += model.bodies[i].mass * data.com.col(i);
    m += model.bodies[i].mass;
  }
  return s / m;
}

/// Total linear momentum [kg m/s].
template <typename Scalar>
Eigen::Matrix<Scalar, 2, 1> linearMomentum(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  Eigen::Matrix<Scalar, 2, 1> p = Eigen::Matrix<Scalar, 2, 1>::Zero();
  for (int i = 0; i < model.nb(); ++i) p += model.bodies[i].mass * data.v_com.col(i);
  return p;
}

/// Angular momentum of the bodies about point @p point [kg m^2/s] (z component). Add the
/// wheel's stored momentum h_w for the total. With zero linear momentum it is the same
/// about every point.
template <typename Scalar, typename DP>
Scalar angularMomentum(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data,
                       const Eigen::MatrixBase<DP>& point) {
  Scalar L(0);
  for (int i = 0; i < model.nb(); ++i) {
    const auto& b = model.bodies[i];
    L += b.mass * planar::cross(data.com.col(i) - point, data.v_com.col(i)) + b.izz * data.omega(i);
  }
  return L;
}

/// Angular momentum about the system CoM.
template <typename Scalar>
Scalar angularMomentumAboutCom(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  return angularMomentum(model, data, centerOfMass(model, data));
}

/// Angular momentum about the base CoM.
template <typename Scalar>
Scalar angularMomentumAboutBase(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  return angularMomentum(model, data, data.com.col(0));
}

/// Kinetic energy [J], summed body by body.
template <typename Scalar>
Scalar kineticEnergy(const ModelTpl<Scalar>& model, const DataTpl<Scalar>& data) {
  Scalar T(0);
  for (int i = 0; i < model.nb(); ++i) {
    const auto& b = model.bodies[i];
    T += Scalar(0.5) * (b.mass * data.v_com.col(i).squaredNorm() + b.izz * data.omega(i) * data.omega(i));
  }
  return T;
}

}  // namespace rnsim
