/// @file
/// Inline definitions of ModelBuilder, addPointMass and planarChain (included by
/// model.hpp; kept apart so the declarations stay readable).
#pragma once

// Header-only use (no RNSIM_EXTERN_TEMPLATES): included by model.hpp, every function inline.
// With rnsim::instances these are compiled once, in src/instances/models.cpp, which defines
// RNSIM_INLINE empty.
#ifndef RNSIM_INLINE
#define RNSIM_INLINE inline
#endif

#include "rnsim/io/format.hpp"
#include <cmath>
#include <functional>
#include <map>
#include <sstream>


namespace rnsim {

namespace detail {

RNSIM_INLINE std::string num(double v) { return formatNumber(v, 10); }

RNSIM_INLINE void checkInertial(const std::string& model, const BodySpec& s) {
  if (!std::isfinite(s.mass) || s.mass <= 0)
    throw ModelError("model '" + model + "': link '" + s.name + "': mass must be > 0 kg, got " + detail::num(s.mass));
  if (!std::isfinite(s.izz) || s.izz < 0)
    throw ModelError("model '" + model + "': link '" + s.name + "': izz must be >= 0 kg m^2, got " + detail::num(s.izz));
  if (!s.com.allFinite())
    throw ModelError("model '" + model + "': link '" + s.name + "': CoM offset is not finite");
}

}  // namespace detail

RNSIM_INLINE ModelBuilder::ModelBuilder(std::string model_name, std::string base_name, double mass,
                           const Eigen::Vector2d& com, double izz)
    : name_(std::move(model_name)) {
  BodySpec b;
  b.name = std::move(base_name);
  b.joint = JointType::Fixed;
  b.mass = mass;
  b.com = com;
  b.izz = izz;
  detail::checkInertial(name_, b);
  specs_.push_back(b);
  link_names_.insert(specs_.back().name);
}

RNSIM_INLINE ModelBuilder& ModelBuilder::addBody(const BodySpec& s) {
  const JointLimits& l = s.limits;
  if (std::isnan(l.lower) || std::isnan(l.upper) || !(l.lower <= l.upper))
    throw ModelError("model '" + name_ + "': joint '" + s.joint_name + "': position limits [" + detail::num(l.lower) +
                     ", " + detail::num(l.upper) + "] must satisfy lower <= upper");
  if (!(l.velocity > 0) || !(l.effort > 0))
    throw ModelError("model '" + name_ + "': joint '" + s.joint_name + "': velocity and effort limits must be > 0 (got " +
                     detail::num(l.velocity) + ", " + detail::num(l.effort) + ")");
  detail::checkInertial(name_, s);
  if (link_names_.count(s.name)) throw ModelError("model '" + name_ + "': duplicate link name '" + s.name + "'");
  if (!s.joint_name.empty() && joint_names_.count(s.joint_name))
    throw ModelError("model '" + name_ + "': duplicate joint name '" + s.joint_name + "'");
  if (!link_names_.count(s.parent))
    throw ModelError("model '" + name_ + "': joint '" + s.joint_name + "': parent link '" + s.parent +
                     "' does not exist (add parents before children)");
  if (!s.joint_xy.allFinite() || !std::isfinite(s.joint_angle))
    throw ModelError("model '" + name_ + "': joint '" + s.joint_name + "': origin is not finite");
  BodySpec c = s;
  if (c.joint == JointType::Revolute && std::abs(std::abs(c.axis_sign) - 1.0) > 1e-12)
    throw ModelError("model '" + name_ + "': joint '" + s.joint_name + "': revolute axis sign must be +1 or -1, got " +
                     detail::num(c.axis_sign));
  if (c.joint == JointType::Prismatic) {
    const double n = c.axis.norm();
    if (!(n > 1e-12) || !std::isfinite(n))
      throw ModelError("model '" + name_ + "': joint '" + s.joint_name + "': prismatic axis must be a nonzero vector in the plane");
    c.axis /= n;
  }
  specs_.push_back(c);
  link_names_.insert(c.name);
  if (!c.joint_name.empty()) joint_names_.insert(c.joint_name);
  return *this;
}

RNSIM_INLINE ModelBuilder& ModelBuilder::addFrame(std::string name, const std::string& body, const Eigen::Vector2d& offset) {
  for (const FrameSpec& f : frames_)
    if (f.name == name) throw ModelError("model '" + name_ + "': frame '" + name + "' defined twice");
  if (!offset.allFinite()) throw ModelError("model '" + name_ + "': frame '" + name + "': offset must be finite");
  frames_.push_back({std::move(name), body, offset});
  return *this;
}

RNSIM_INLINE ModelBuilder& ModelBuilder::setEndEffector(const std::string& body, const Eigen::Vector2d& offset,
                                                  std::string name) {
  ee_frame_ = name;
  return addFrame(std::move(name), body, offset);
}

RNSIM_INLINE ModelBuilder& ModelBuilder::selectEndEffector(const std::string& name) {
  ee_frame_ = name;
  return *this;
}

RNSIM_INLINE Model ModelBuilder::build() const {
  if (specs_.size() > static_cast<size_t>(kMaxBodies))
    throw ModelError("model '" + name_ + "': " + std::to_string(specs_.size()) + " bodies, more than " +
                     std::to_string(kMaxBodies) + " (Data holds dense (3+n)^2 matrices: a 20,000-link model would need "
                     "tens of GB)");
  std::map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(specs_.size()); ++i) index[specs_[i].name] = i;
  Model m;
  m.name = name_;
  const std::vector<int> order = detail::preorder(specs_);  // depth-first, iterative
  std::map<int, int> new_index;
  for (int i = 0; i < static_cast<int>(order.size()); ++i) new_index[order[i]] = i;
  for (int i = 0; i < static_cast<int>(order.size()); ++i) {
    const BodySpec& s = specs_[order[i]];
    Body b;
    b.name = s.name;
    b.joint_name = s.joint_name;
    b.parent = i == 0 ? -1 : new_index.at(index.at(s.parent));
    b.joint = i == 0 ? JointType::Fixed : s.joint;
    b.joint_xy = s.joint_xy;
    b.joint_angle = s.joint_angle;
    b.axis_sign = s.axis_sign < 0 ? -1.0 : 1.0;
    b.axis = s.axis;
    b.mass = s.mass;
    b.com = s.com;
    b.izz = s.izz;
    b.limits = s.limits;
    if (b.joint != JointType::Fixed) {
      b.dof = static_cast<int>(m.dof_body.size());
      m.dof_body.push_back(i);
    }
    m.bodies.push_back(b);
  }
  detail::setSubtreeRanges(m.bodies);
  // support of a body: its parent's, then its own dof (parents come first in preorder)
  m.support.resize(m.nb());
  m.support[0] = {0, 1, 2};
  for (int i = 1; i < m.nb(); ++i) {
    m.support[i] = m.support[m.bodies[i].parent];
    if (m.bodies[i].dof >= 0) m.support[i].push_back(3 + m.bodies[i].dof);
  }
  for (const FrameSpec& f : frames_) m.frames.push_back({f.name, m.bodyIndex(f.body), f.offset});
  if (ee_frame_.empty()) {  // no end-effector given: the base origin
    m.frames.push_back({"end_effector", 0, Eigen::Vector2d::Zero()});
    m.ee_frame = static_cast<int>(m.frames.size()) - 1;
  } else {
    m.ee_frame = m.frameIndex(ee_frame_);
  }
  for (int b = m.endEffector().body; b > 0; b = m.bodies[b].parent)
    if (m.bodies[b].joint != JointType::Fixed) m.first_ee_joint_body = b;
  bool serial = m.nb() > 1;
  for (int i = 1; i < m.nb(); ++i)
    serial = serial && m.bodies[i].parent == i - 1 && m.bodies[i].joint == JointType::Revolute && m.bodies[i].dof == i - 1;
  m.serial_revolute_n = serial ? m.nb() - 1 : 0;
  return m;
}

RNSIM_INLINE Model addPointMass(const Model& model, int body, const Eigen::Vector2d& point, double mass) {
  if (body < 0 || body >= model.nb())
    throw ModelError("addPointMass: body index " + std::to_string(body) + " out of range");
  if (!std::isfinite(mass) || !point.allFinite())
    throw ModelError("addPointMass: mass and point must be finite");
  Model m = model;
  Body& b = m.bodies[body];
  const double mt = b.mass + mass;
  if (!(mt > 0))
    throw ModelError("addPointMass: link '" + b.name + "' would have mass " + detail::num(mt) + " kg (must stay > 0)");
  const Eigen::Vector2d c = (b.mass * b.com + mass * point) / mt;
  double izz = b.izz + b.mass * (b.com - c).squaredNorm() + mass * (point - c).squaredNorm();
  if (izz < 0) izz = 0;  // only reachable by removing more than was added (round-off)
  if (!std::isfinite(mt) || !std::isfinite(izz) || !c.allFinite() || !std::isfinite(m.totalMass() + mass))
    throw ModelError("addPointMass: a point mass of " + detail::num(mass) + " kg on link '" + b.name +
                     "' makes the model's mass or inertia non-finite");
  b.mass = mt;
  b.com = c;
  b.izz = izz;
  return m;
}

RNSIM_INLINE Model planarChain(int n, double link_length, double link_mass, double base_mass, double base_izz) {
  if (n < 1) throw ModelError("planarChain: need at least one link, got " + std::to_string(n));
  ModelBuilder b("planar_chain_" + std::to_string(n), "base", base_mass, Eigen::Vector2d::Zero(), base_izz);
  for (int i = 1; i <= n; ++i) {
    BodySpec s;
    s.name = "link" + std::to_string(i);
    s.parent = i == 1 ? "base" : "link" + std::to_string(i - 1);
    s.joint_name = "joint" + std::to_string(i);
    s.joint = JointType::Revolute;
    s.joint_xy = i == 1 ? Eigen::Vector2d(0, 0.3) : Eigen::Vector2d(link_length, 0);
    s.joint_angle = i == 1 ? M_PI : 0.0;
    s.mass = link_mass;
    s.com = Eigen::Vector2d(link_length / 2, 0);
    s.izz = link_mass * link_length * link_length / 12.0;
    b.addBody(s);
  }
  b.setEndEffector("link" + std::to_string(n), Eigen::Vector2d(link_length, 0));
  return b.build();
}

}  // namespace rnsim
