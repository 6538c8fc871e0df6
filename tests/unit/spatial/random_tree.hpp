// Random spatial robots and states for the spatial backend's tests.
#pragma once

#include <cstdio>
#include <random>
#include <string>

#include "rnsim/spatial.hpp"

namespace rnsim_test {

/// Three draws in order (x, y, z). The order in which a call's arguments are evaluated is
/// unspecified (GCC goes right to left, clang left to right), so Vector3d(u(g), u(g), u(g))
/// would give each compiler other random robots and states.
template <class Distribution>
Eigen::Vector3d draw3(Distribution& u, std::mt19937& g) {
  const double x = u(g), y = u(g), z = u(g);
  return {x, y, z};
}

/// A random physical inertia about the CoM: principal moments that satisfy the triangle
/// inequality, rotated by a random rotation (so it has products of inertia).
inline Eigen::Matrix3d randomInertia(std::mt19937& g, double scale) {
  std::uniform_real_distribution<double> u(0.2, 1.0), r(-2.0, 2.0);
  const double a = u(g), b = u(g), c = u(g);  // a body's principal moments from its second moments
  const Eigen::Vector3d moments(scale * (b + c), scale * (a + c), scale * (a + b));
  const Eigen::Matrix3d R = rnsim::spatial::rotationVectorToMatrix<double>(draw3(r, g));
  return R * moments.asDiagonal() * R.transpose();
}

/// A random tree of @p n bodies on a base: each body's parent is a random earlier body,
/// joints revolute (60 %), prismatic (25 %) or fixed (15 %) with random unit axes,
/// random joint placements (full rpy) and inertias with products of inertia; @p wheels
/// reaction wheels in a pyramid. At least one moving joint.
inline rnsim::spatial::Model randomTree(int n, unsigned seed, int wheels = 0) {
  using namespace rnsim::spatial;
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(2.0, 30.0);
  ModelBuilder b("random_tree_" + std::to_string(n), "base", 500.0, Eigen::Vector3d(0.1, -0.05, 0.02),
                 randomInertia(g, 150.0));
  for (int i = 1; i <= n; ++i) {
    BodySpec s;
    s.name = "b" + std::to_string(i);
    s.parent = i == 1 ? "base" : (std::uniform_int_distribution<int>(0, 2)(g) == 0 ? "base" : "b" + std::to_string(std::uniform_int_distribution<int>(1, i - 1)(g)));
    s.joint_name = "j" + std::to_string(i);
    const double r = std::uniform_real_distribution<double>(0, 1)(g);
    s.joint = i == 1 || r < 0.6 ? rnsim::JointType::Revolute : r < 0.85 ? rnsim::JointType::Prismatic : rnsim::JointType::Fixed;
    const Eigen::Vector3d rpy = draw3(u, g);
    s.joint_rotation = rpyToMatrix<double>(3 * rpy(0), 1.5 * rpy(1), 3 * rpy(2));
    s.joint_origin = draw3(u, g) * 0.8;
    s.axis = draw3(u, g).normalized();
    s.mass = mass(g);
    s.com = draw3(u, g) * 0.4;
    s.inertia = randomInertia(g, 0.05 * s.mass);
    b.addBody(s);
  }
  b.addFrame("tool", "b" + std::to_string(n), Eigen::Vector3d(0.3, 0.1, -0.2), rpyToMatrix<double>(0.3, -0.2, 1.0));
  b.selectEndEffector("tool");
  for (int k = 0; k < wheels; ++k) {
    const double az = 2 * M_PI * k / wheels;
    Wheel w;
    w.name = "rw" + std::to_string(k + 1);
    w.axis = Eigen::Vector3d(std::cos(az) * 0.8, std::sin(az) * 0.8, 0.6);
    w.inertia = 0.05 + 0.01 * k;
    b.addWheel(w);
  }
  return b.build();
}

/// A random configuration (unit quaternion) and velocity of @p m.
inline void randomState(const rnsim::spatial::Model& m, unsigned seed, Eigen::VectorXd& q, Eigen::VectorXd& v,
                        double speed = 1.0) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q.resize(m.nq());
  v.resize(m.nv());
  for (int i = 0; i < m.nq(); ++i) q(i) = u(g);
  for (int i = 0; i < m.nv(); ++i) v(i) = speed * u(g);
  q.segment<4>(3).normalize();
}

/// @p x as "%.3g" (for RecordProperty: the measured figures in the XML report).
inline std::string sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

}  // namespace rnsim_test
