/// @file
/// The planar free-floating multibody model.
///
/// A model is a free-floating base (generalized coordinates x_b, y_b, phi_b) carrying a
/// kinematic tree of bodies, each attached to its parent by a revolute (axis +-z),
/// prismatic (axis in the plane) or fixed joint. Bodies are stored in depth-first
/// preorder, so the subtree of body i is the contiguous range [i, lastDescendant(i)].
/// The model is immutable once built (see ModelBuilder); every scratch buffer lives in
/// DataTpl. Generalized coordinates: q = [x_b, y_b, phi_b, theta_1..n] (dim nq() = 3+n).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "rnsim/errors.hpp"
#include "rnsim/joint.hpp"

namespace rnsim {

/// One rigid body and the joint that attaches it to its parent.
template <typename Scalar>
struct BodyTpl {
  using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
  std::string name;        ///< body (URDF link) name
  std::string joint_name;  ///< name of the joint to the parent (empty for the base)
  int parent = -1;         ///< parent body index, -1 for the base
  JointType joint = JointType::Fixed;
  Vector2 joint_xy = Vector2::Zero();  ///< joint origin in the parent frame [m]
  Scalar joint_angle = Scalar(0);      ///< joint frame rotation in the parent frame [rad]
  Scalar axis_sign = Scalar(1);        ///< revolute: +1 for +z, -1 for -z
  Vector2 axis = Vector2::UnitX();     ///< prismatic: unit axis in the joint frame
  Scalar mass = Scalar(0);             ///< [kg]
  Vector2 com = Vector2::Zero();       ///< centre of mass in the body frame [m]
  Scalar izz = Scalar(0);              ///< rotational inertia about the CoM [kg m^2]
  JointLimits limits;                  ///< limits of the joint to the parent (moving joints)
  int dof = -1;              ///< index into theta (0-based), -1 for the base and fixed joints
  int last_descendant = -1;  ///< subtree of this body is [index, last_descendant]
};

/// A named point rigidly attached to a body (a tool frame: end-effector, camera, grasp
/// point). A model can carry several (dual-arm robots); one is the end-effector that
/// the plans' end-effector tasks use.
template <typename Scalar>
struct FrameTpl {
  std::string name;                                            ///< unique frame name
  int body = 0;                                                ///< body it is attached to
  Eigen::Matrix<Scalar, 2, 1> offset = Eigen::Matrix<Scalar, 2, 1>::Zero();  ///< in the body frame [m]
};

/// Immutable planar multibody model. Build it with ModelBuilder or loadUrdf().
template <typename Scalar>
struct ModelTpl {
  using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
  using Body = BodyTpl<Scalar>;

  std::string name;               ///< robot name
  std::vector<Body> bodies;       ///< bodies[0] is the base; depth-first preorder
  std::vector<int> dof_body;      ///< dof_body[k]: body moved by joint k
  /// support[b]: generalized velocity indices (into qdot, dim nq()) that move body b,
  /// root first: {0, 1, 2, then the joint dofs on the path to b}.
  std::vector<std::vector<int>> support;
  std::vector<FrameTpl<Scalar>> frames;  ///< named points on bodies (at least the end-effector)
  int ee_frame = 0;                       ///< index into frames of the end-effector
  /// First moving body on the path from the base to the end-effector (its joint is the
  /// origin of frame {A}; joint 1 for the paper), -1 if there is none. Set by build().
  int first_ee_joint_body = -1;
  /// n when bodies 1..n form one serial chain of revolute joints (body i's parent is body
  /// i-1, joint i-1), 0 otherwise. Set by build(); selects the fixed-size articulated-body
  /// kernels of serial_chain.hpp for n <= 6. The structure (parents, joint types) must not
  /// be edited after build.
  int serial_revolute_n = 0;

  /// The end-effector frame.
  const FrameTpl<Scalar>& endEffector() const { return frames[static_cast<size_t>(ee_frame)]; }
  /// Index of the frame called @p frame_name; ModelError listing the frames otherwise.
  int frameIndex(const std::string& frame_name) const {
    std::string list;
    for (size_t i = 0; i < frames.size(); ++i) {
      if (frames[i].name == frame_name) return static_cast<int>(i);
      list += (i ? ", " : "") + frames[i].name;
    }
    throw ModelError("model '" + name + "': no frame named '" + frame_name + "' (frames: " + list + ")");
  }
  /// Number of actuated joints n (revolute + prismatic).
  int nj() const { return static_cast<int>(dof_body.size()); }
  /// Number of generalized coordinates of the full model, 3 + n.
  int nq() const { return 3 + nj(); }
  /// Number of bodies, including the base and bodies on fixed joints.
  int nb() const { return static_cast<int>(bodies.size()); }
  /// Sum of body masses [kg].
  Scalar totalMass() const {
    Scalar m(0);
    for (const auto& b : bodies) m += b.mass;
    return m;
  }
  /// Index of the body called @p body_name; throws ModelError naming it otherwise.
  int bodyIndex(const std::string& body_name) const {
    for (int i = 0; i < nb(); ++i)
      if (bodies[i].name == body_name) return i;
    throw ModelError("model '" + name + "': no link named '" + body_name + "'");
  }
  /// Joint index k (0-based, into theta) of the joint called @p joint_name.
  int jointIndex(const std::string& joint_name) const {
    for (int k = 0; k < nj(); ++k)
      if (bodies[dof_body[k]].joint_name == joint_name) return k;
    throw ModelError("model '" + name + "': no moving joint named '" + joint_name + "'");
  }
  /// Limits of joint k (0-based).
  const JointLimits& jointLimits(int k) const { return bodies[dof_body[k]].limits; }
  /// Name of joint k.
  const std::string& jointName(int k) const { return bodies[dof_body[k]].joint_name; }
  /// Body whose joint is the origin of frame {A}: the first moving joint on the path
  /// from the base to the end-effector (joint 1 for the paper's robot). Throws
  /// ModelError if there is none.
  int frameABody() const {
    if (first_ee_joint_body < 0) throw ModelError("model '" + name + "' has no moving joint before the end-effector");
    return first_ee_joint_body;
  }
  /// True if body a is b or an ancestor of b.
  bool isAncestor(int a, int b) const { return a <= b && b <= bodies[a].last_descendant; }

  /// The same model with every number cast to NewScalar (for float or Dual evaluation).
  template <typename NewScalar>
  ModelTpl<NewScalar> cast() const {
    ModelTpl<NewScalar> m;
    m.name = name;
    m.dof_body = dof_body;
    m.support = support;
    for (const auto& f : frames) m.frames.push_back({f.name, f.body, f.offset.template cast<NewScalar>()});
    m.ee_frame = ee_frame;
    m.first_ee_joint_body = first_ee_joint_body;
    m.serial_revolute_n = serial_revolute_n;
    m.bodies.reserve(bodies.size());
    for (const auto& b : bodies) {
      BodyTpl<NewScalar> c;
      c.name = b.name;
      c.joint_name = b.joint_name;
      c.parent = b.parent;
      c.joint = b.joint;
      c.joint_xy = b.joint_xy.template cast<NewScalar>();
      c.joint_angle = NewScalar(b.joint_angle);
      c.axis_sign = NewScalar(b.axis_sign);
      c.axis = b.axis.template cast<NewScalar>();
      c.mass = NewScalar(b.mass);
      c.com = b.com.template cast<NewScalar>();
      c.izz = NewScalar(b.izz);
      c.limits = b.limits;
      c.dof = b.dof;
      c.last_descendant = b.last_descendant;
      m.bodies.push_back(c);
    }
    return m;
  }
};

using Model = ModelTpl<double>;
using Body = BodyTpl<double>;

/// Most bodies a model may have: Data keeps dense mass matrices and their factorizations
/// ((3+n)^2 doubles each), so a model far beyond any real robot is refused up front.
constexpr int kMaxBodies = 5000;

/// Description of one body for ModelBuilder::addBody.
struct BodySpec {
  std::string name;        ///< new body's name (unique)
  std::string parent;      ///< existing body's name
  std::string joint_name;  ///< joint name (unique)
  JointType joint = JointType::Revolute;
  Eigen::Vector2d joint_xy = Eigen::Vector2d::Zero();  ///< joint origin in parent frame [m]
  double joint_angle = 0;                              ///< joint frame yaw in parent [rad]
  double axis_sign = 1;                                ///< revolute: +1 (+z) or -1 (-z)
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();     ///< prismatic axis (joint frame)
  double mass = 0;                                     ///< [kg], > 0
  Eigen::Vector2d com = Eigen::Vector2d::Zero();       ///< CoM in body frame [m]
  double izz = 0;                                      ///< about the CoM [kg m^2], >= 0
  JointLimits limits;                                  ///< joint limits (SI), none by default
};

/// Programmatic construction of a Model. Validates masses, inertias, names and the tree,
/// and orders the bodies depth-first. Errors are ModelError naming the body or joint.
class ModelBuilder {
 public:
  /// Starts a model whose base is @p base_name with the given inertial data.
  ModelBuilder(std::string model_name, std::string base_name, double mass,
               const Eigen::Vector2d& com, double izz);
  /// Adds a body under an existing one. Returns *this for chaining.
  ModelBuilder& addBody(const BodySpec& spec);
  /// Adds a named frame: a point @p offset [m] in the frame of body @p body.
  ModelBuilder& addFrame(std::string name, const std::string& body, const Eigen::Vector2d& offset);
  /// Adds a frame (as addFrame) and makes it the end-effector.
  ModelBuilder& setEndEffector(const std::string& body, const Eigen::Vector2d& offset,
                               std::string name = "end_effector");
  /// Makes the existing frame @p name the end-effector.
  ModelBuilder& selectEndEffector(const std::string& name);
  /// Validates and returns the model (bodies in depth-first preorder).
  Model build() const;

 private:
  std::string name_;
  std::vector<BodySpec> specs_;  // specs_[0] is the base (parent empty)
  std::set<std::string> link_names_, joint_names_;  // for O(log n) duplicate checks
  struct FrameSpec {
    std::string name, body;
    Eigen::Vector2d offset;
  };
  std::vector<FrameSpec> frames_;
  std::string ee_frame_;  // empty: the base origin
};

/// A copy of @p model with a point mass @p mass [kg] rigidly attached at @p point [m]
/// in the frame of body @p body (CoM and izz updated by the parallel-axis theorem).
/// Used for a captured payload (PAPER.md, Phase IV). A negative mass removes mass; the
/// result must keep a positive body mass (ModelError otherwise).
Model addPointMass(const Model& model, int body, const Eigen::Vector2d& point, double mass);

/// A chain of @p n identical revolute links on a base, for tests and benchmarks: each
/// link of length @p link_length and mass @p link_mass (uniform rod), the base a square
/// plate as in CONVENTIONS.md, joint 1 at (0, 0.3) with rpy (0 0 pi), EE at the last tip.
Model planarChain(int n, double link_length = 1.0, double link_mass = 20.0,
                  double base_mass = 1000.0, double base_izz = 60.0);

}  // namespace rnsim

#ifndef RNSIM_EXTERN_TEMPLATES  // else compiled once in src/instances/models.cpp
#include "rnsim/planar/model_impl.hpp"
#endif
