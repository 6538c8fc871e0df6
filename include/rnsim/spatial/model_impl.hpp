/// @file
/// Inline definitions of spatial::ModelBuilder, inertiaProblem, attachBody and
/// spatialChain (included by spatial/model.hpp).
#pragma once

// Header-only use (no RNSIM_EXTERN_TEMPLATES): included by model.hpp, every function inline.
// With rnsim::instances these are compiled once, in src/instances/models.cpp, which defines
// RNSIM_INLINE empty.
#ifndef RNSIM_INLINE
#define RNSIM_INLINE inline
#endif

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "rnsim/io/format.hpp"

namespace rnsim::spatial {

namespace detail {

RNSIM_INLINE std::string num(double v) { return formatNumber(v, 10); }

RNSIM_INLINE std::string vec(const Eigen::Vector3d& v) { return "(" + num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + ")"; }

// The error prefix "model 'M': link 'L'".
RNSIM_INLINE std::string where(const std::string& model, const char* what, const std::string& name) {
  return "model '" + model + "': " + what + " '" + name + "'";
}

RNSIM_INLINE void checkRotation(const std::string& at, const Eigen::Matrix3d& R) {
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
      R.determinant() < 0)
    throw ModelError(at + ": rotation is not orthonormal with determinant +1");
}

RNSIM_INLINE void checkInertial(const std::string& at, double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& I,
                          bool moving) {
  if (!std::isfinite(mass) || mass < 0 || (moving && mass <= 0))
    throw ModelError(at + ": mass must be " + (moving ? "> 0 kg (a moving body needs mass)" : ">= 0 kg") + ", got " +
                     num(mass));
  if (!com.allFinite()) throw ModelError(at + ": CoM offset is not finite");
  const std::string p = inertiaProblem(I);
  if (!p.empty()) throw ModelError(at + ": inertia " + p);
}

}  // namespace detail

RNSIM_INLINE std::string inertiaProblem(const Eigen::Matrix3d& I) {
  if (!I.allFinite()) return "is not finite";
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return "is not symmetric";
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
  const double tol = 1e-9 * std::max(scale, 1e-12);
  const std::string moments = "principal moments " + detail::vec(e) + " kg m^2";
  if (e(0) < -tol) return "has " + moments + ": a negative moment is not physical";
  if (e(0) + e(1) < e(2) - tol)
    return "has " + moments + " failing the triangle inequality (" + detail::num(e(0)) + " + " + detail::num(e(1)) +
           " < " + detail::num(e(2)) + "): no rigid body has them";
  return "";
}

RNSIM_INLINE ModelBuilder::ModelBuilder(std::string model_name, std::string base_name, double mass,
                                  const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia)
    : name_(std::move(model_name)) {
  BodySpec b;
  b.name = std::move(base_name);
  b.joint = JointType::Fixed;
  b.mass = mass;
  b.com = com;
  b.inertia = inertia;
  detail::checkInertial(detail::where(name_, "link", b.name) + " (the base)", mass, com, inertia, true);
  specs_.push_back(b);
}

RNSIM_INLINE ModelBuilder& ModelBuilder::addBody(const BodySpec& s) {
  const std::string at = detail::where(name_, "joint", s.joint_name);
  const JointLimits& l = s.limits;
  if (std::isnan(l.lower) || std::isnan(l.upper) || !(l.lower <= l.upper))
    throw ModelError(at + ": position limits [" + detail::num(l.lower) + ", " + detail::num(l.upper) +
                     "] must satisfy lower <= upper");
  if (!(l.velocity > 0) || !(l.effort > 0)) throw ModelError(at + ": velocity and effort limits must be > 0");
  detail::checkInertial(detail::where(name_, "link", s.name), s.mass, s.com, s.inertia, s.joint != JointType::Fixed);
  for (const BodySpec& o : specs_) {
    if (o.name == s.name) throw ModelError("model '" + name_ + "': duplicate link name '" + s.name + "'");
    if (!s.joint_name.empty() && o.joint_name == s.joint_name)
      throw ModelError("model '" + name_ + "': duplicate joint name '" + s.joint_name + "'");
  }
  if (std::none_of(specs_.begin(), specs_.end(), [&](const BodySpec& o) { return o.name == s.parent; }))
    throw ModelError(at + ": parent link '" + s.parent + "' does not exist (add parents before children)");
  if (!s.joint_origin.allFinite()) throw ModelError(at + ": origin is not finite");
  detail::checkRotation(at + ": origin", s.joint_rotation);
  BodySpec c = s;
  if (c.joint != JointType::Fixed) {
    const double n = c.axis.norm();
    if (!std::isfinite(n) || n < 1e-12) throw ModelError(at + ": axis " + detail::vec(c.axis) + " must be a nonzero vector");
    if (std::abs(n - 1) > 1e-6)
      throw ModelError(at + ": axis " + detail::vec(c.axis) + " has length " + detail::num(n) + ", expected a unit vector");
    c.axis /= n;
  }
  specs_.push_back(c);
  return *this;
}

RNSIM_INLINE ModelBuilder& ModelBuilder::addFrame(std::string name, const std::string& body, const Eigen::Vector3d& origin,
                                            const Eigen::Matrix3d& rotation) {
  for (const FrameSpec& f : frames_)
    if (f.name == name) throw ModelError("model '" + name_ + "': frame '" + name + "' defined twice");
  if (!origin.allFinite()) throw ModelError(detail::where(name_, "frame", name) + ": origin must be finite");
  detail::checkRotation(detail::where(name_, "frame", name), rotation);
  frames_.push_back({std::move(name), body, origin, rotation});
  return *this;
}

RNSIM_INLINE ModelBuilder& ModelBuilder::selectEndEffector(const std::string& name) {
  ee_frame_ = name;
  return *this;
}

namespace detail {

// A validated copy of @p w (axis normalised) for a model that already has @p others.
RNSIM_INLINE Wheel checkedWheel(const std::string& model, const Wheel& w, const std::vector<Wheel>& others) {
  const std::string at = where(model, "wheel", w.name);
  const double n = w.axis.norm();
  if (!std::isfinite(n) || n < 1e-12) throw ModelError(at + ": axis " + vec(w.axis) + " must be a nonzero vector");
  if (!(w.inertia > 0) || !std::isfinite(w.inertia))
    throw ModelError(at + ": axial inertia must be > 0 kg m^2, got " + num(w.inertia));
  if (!(w.max_torque > 0) || !(w.max_momentum > 0))
    throw ModelError(at + ": max_torque and max_momentum must be > 0 (got " + num(w.max_torque) + ", " +
                     num(w.max_momentum) + ")");
  for (const Wheel& o : others)
    if (o.name == w.name) throw ModelError("model '" + model + "': wheel '" + w.name + "' defined twice");
  Wheel c = w;
  c.axis /= n;
  return c;
}

}  // namespace detail

RNSIM_INLINE ModelBuilder& ModelBuilder::addWheel(const Wheel& w) {
  wheels_.push_back(detail::checkedWheel(name_, w, wheels_));
  return *this;
}

RNSIM_INLINE Model withWheels(const Model& model, const std::vector<Wheel>& wheels) {
  Model m = model;
  m.wheels.clear();
  for (const Wheel& w : wheels) m.wheels.push_back(detail::checkedWheel(model.name, w, m.wheels));
  return m;
}

namespace detail {

// A moving joint must be able to accelerate: the body it moves has inertia about (or mass
// along) its axis, else the articulated inertia S^T I S of a leaf is 0.
RNSIM_INLINE void checkJointInertia(const std::string& model, const Body& b) {
  double d;
  if (b.joint == JointType::Revolute) {
    const Eigen::Vector3d r = b.com.cross(b.axis);
    d = b.axis.dot(b.inertia * b.axis) + b.mass * r.squaredNorm();
  } else {
    d = b.mass;
  }
  if (!(d > 1e-12 * std::max(1.0, b.mass)))
    throw ModelError(where(model, "joint", b.joint_name) + ": the link '" + b.name +
                     "' it moves has no inertia about its axis (it could not be accelerated)");
}

}  // namespace detail

RNSIM_INLINE Model ModelBuilder::build() const {
  if (specs_.size() > static_cast<size_t>(kMaxBodies))
    throw ModelError("model '" + name_ + "': " + std::to_string(specs_.size()) + " bodies, more than " +
                     std::to_string(kMaxBodies));
  const std::vector<int> order = rnsim::detail::preorder(specs_);
  std::map<std::string, int> new_index;
  for (int i = 0; i < static_cast<int>(order.size()); ++i) new_index[specs_[order[i]].name] = i;
  Model m;
  m.name = name_;
  for (int i = 0; i < static_cast<int>(order.size()); ++i) {
    const BodySpec& s = specs_[order[i]];
    Body b;
    b.name = s.name;
    b.joint_name = s.joint_name;
    b.parent = i == 0 ? -1 : new_index.at(s.parent);
    b.joint = i == 0 ? JointType::Fixed : s.joint;
    b.joint_rotation = s.joint_rotation;
    b.joint_origin = s.joint_origin;
    b.axis = s.axis;
    b.mass = s.mass;
    b.com = s.com;
    b.inertia = 0.5 * (s.inertia + s.inertia.transpose());
    b.limits = s.limits;
    if (b.joint != JointType::Fixed) {
      detail::checkJointInertia(name_, b);
      b.dof = static_cast<int>(m.dof_body.size());
      m.dof_body.push_back(i);
    }
    m.bodies.push_back(b);
  }
  rnsim::detail::setSubtreeRanges(m.bodies);
  for (const FrameSpec& f : frames_) m.frames.push_back({f.name, m.bodyIndex(f.body), f.rotation, f.origin});
  if (ee_frame_.empty()) {
    m.frames.push_back({"end_effector", m.nb() - 1, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()});
    m.ee_frame = static_cast<int>(m.frames.size()) - 1;
  } else {
    m.ee_frame = m.frameIndex(ee_frame_);
  }
  m.wheels = wheels_;
  return m;
}

RNSIM_INLINE Model attachBody(const Model& model, int frame, double mass, const Eigen::Vector3d& com,
                        const Eigen::Matrix3d& inertia) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    throw ModelError("attachBody: frame index " + std::to_string(frame) + " out of range");
  if (!std::isfinite(mass) || !(mass > 0)) throw ModelError("attachBody: payload mass must be > 0 kg, got " + detail::num(mass));
  const std::string p = inertiaProblem(inertia);
  if (!p.empty() || !com.allFinite()) throw ModelError("attachBody: payload inertia " + (p.empty() ? "CoM not finite" : p));
  const Frame& f = model.frames[frame];
  Model m = model;
  Body& b = m.bodies[f.body];
  const Eigen::Vector3d c_p = f.origin + f.rotation * com;  // payload CoM in the body frame
  const Eigen::Matrix3d I_p = f.rotation * inertia * f.rotation.transpose();
  const double mt = b.mass + mass;
  const Eigen::Vector3d c = (b.mass * b.com + mass * c_p) / mt;
  auto shift = [](double mm, const Eigen::Vector3d& d) {  // parallel axis: m (|d|^2 I - d d^T)
    return (mm * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose())).eval();
  };
  b.inertia = b.inertia + shift(b.mass, b.com - c) + I_p + shift(mass, c_p - c);
  b.mass = mt;
  b.com = c;
  return m;
}

RNSIM_INLINE Model spatialChain(int n, double base_mass) {
  if (n < 1) throw ModelError("spatialChain: need at least one link, got " + std::to_string(n));
  const double bi = base_mass * 8.0 / 12.0;  // cube of side 2 m: m (a^2 + a^2) / 12
  ModelBuilder b("spatial_chain_" + std::to_string(n), "base", base_mass, Eigen::Vector3d::Zero(),
                 bi * Eigen::Matrix3d::Identity());
  const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  for (int i = 1; i <= n; ++i) {
    BodySpec s;
    s.name = "link" + std::to_string(i);
    s.parent = i == 1 ? "base" : "link" + std::to_string(i - 1);
    s.joint_name = "joint" + std::to_string(i);
    s.joint_origin = i == 1 ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d(1, 0, 0);
    s.axis = axes[(i - 1) % 3];
    s.mass = 10;
    s.com = Eigen::Vector3d(0.5, 0, 0);
    s.inertia = Eigen::Vector3d(0.01, 10.0 / 12, 10.0 / 12).asDiagonal();
    b.addBody(s);
  }
  b.addFrame("tip", "link" + std::to_string(n), Eigen::Vector3d(1, 0, 0));
  b.selectEndEffector("tip");
  return b.build();
}

}  // namespace rnsim::spatial
