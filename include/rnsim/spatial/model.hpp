/// @file
/// The spatial free-floating multibody model: a 6-DOF base carrying a kinematic tree of
/// bodies on revolute (any unit axis), prismatic (any unit axis) or fixed joints, named
/// frames on any body, and an array of reaction wheels in the base.
///
/// Coordinates follow Pinocchio's free-flyer convention (docs/spatial.md):
///   q = [p_b (3, inertial frame) [m], quaternion of the base (x, y, z, w) (4), theta (n)]
///       (dim nq() = 7 + n);
///   v = [v_b (3), w_b (3), theta_dot (n)] (dim nv() = 6 + n): the linear velocity of the
///       base frame origin and the base angular velocity, both in the base frame.
/// The base frame is the URDF root link's frame (not necessarily its CoM). Bodies are in
/// depth-first preorder (the subtree of body i is [i, last_descendant]); bodies on fixed
/// joints are kept as bodies (their mass counts; frames may sit on them).
///
/// Reaction wheels (a gyrostat, ../shared/SPATIAL.md): axisymmetric rotors fixed in the
/// base. Their mass and transverse inertia belong to the base body's URDF inertial; wheel k
/// adds its spin axis a_k (unit, base frame) and axial inertia J_k, and its state is its
/// axial momentum h_k = J_k (a_k . w_b + Omega_k) [N m s]. A motor torque tau_k gives
/// dh_k/dt = tau_k and acts on the base as -tau_k a_k.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "rnsim/errors.hpp"
#include "rnsim/joint.hpp"

namespace rnsim::spatial {

/// One rigid body and the joint that attaches it to its parent.
template <typename Scalar>
struct BodyTpl {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
  std::string name;        ///< body (URDF link) name
  std::string joint_name;  ///< name of the joint to the parent (empty for the base)
  int parent = -1;         ///< parent body index, -1 for the base
  JointType joint = JointType::Fixed;
  Matrix3 joint_rotation = Matrix3::Identity();  ///< joint frame orientation in the parent frame
  Vector3 joint_origin = Vector3::Zero();        ///< joint frame origin in the parent frame [m]
  Vector3 axis = Vector3::UnitZ();               ///< unit joint axis in the joint (= body) frame
  Scalar mass = Scalar(0);                       ///< [kg]
  Vector3 com = Vector3::Zero();                 ///< centre of mass in the body frame [m]
  Matrix3 inertia = Matrix3::Zero();             ///< rotational inertia about the CoM, body axes [kg m^2]
  JointLimits limits;                            ///< limits of the joint to the parent
  int dof = -1;              ///< index into theta (0-based), -1 for the base and fixed joints
  int last_descendant = -1;  ///< subtree of this body is [index, last_descendant]
};

/// A named frame rigidly attached to a body (a tool frame: end-effector, grasp point).
template <typename Scalar>
struct FrameTpl {
  std::string name;  ///< unique frame name
  int body = 0;      ///< body it is attached to
  Eigen::Matrix<Scalar, 3, 3> rotation = Eigen::Matrix<Scalar, 3, 3>::Identity();  ///< in the body frame
  Eigen::Matrix<Scalar, 3, 1> origin = Eigen::Matrix<Scalar, 3, 1>::Zero();       ///< in the body frame [m]
};

/// A reaction wheel in the base (see the file comment).
struct Wheel {
  std::string name;                                            ///< wheel name (reports, CSV)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();             ///< unit spin axis in the base frame
  double inertia = 0;                                          ///< axial inertia J_k [kg m^2], > 0
  double max_torque = std::numeric_limits<double>::infinity(); ///< |tau_k| limit [N m]
  double max_momentum = std::numeric_limits<double>::infinity(); ///< |h_k| limit [N m s]
};

/// Immutable spatial multibody model. Build it with spatial::ModelBuilder or
/// spatial::loadUrdf().
template <typename Scalar>
struct ModelTpl {
  using Body = BodyTpl<Scalar>;
  std::string name;                      ///< robot name
  std::vector<Body> bodies;              ///< bodies[0] is the base; depth-first preorder
  std::vector<int> dof_body;             ///< dof_body[k]: body moved by joint k
  std::vector<FrameTpl<Scalar>> frames;  ///< named frames (at least the end-effector)
  int ee_frame = 0;                      ///< index into frames of the end-effector
  std::vector<Wheel> wheels;             ///< reaction wheels in the base (may be empty)

  /// Number of moving joints n.
  int nj() const { return static_cast<int>(dof_body.size()); }
  /// Dimension of q, 7 + n.
  int nq() const { return 7 + nj(); }
  /// Dimension of v, 6 + n.
  int nv() const { return 6 + nj(); }
  /// Dimension of the reduced velocity r_dot = [w_b, theta_dot], 3 + n.
  int nr() const { return 3 + nj(); }
  /// Number of bodies (base and bodies on fixed joints included).
  int nb() const { return static_cast<int>(bodies.size()); }
  /// Number of reaction wheels.
  int nw() const { return static_cast<int>(wheels.size()); }
  /// Sum of body masses [kg].
  Scalar totalMass() const {
    Scalar m(0);
    for (const auto& b : bodies) m += b.mass;
    return m;
  }
  /// The end-effector frame.
  const FrameTpl<Scalar>& endEffector() const { return frames[static_cast<size_t>(ee_frame)]; }
  /// Index of the body called @p body_name; ModelError otherwise.
  int bodyIndex(const std::string& body_name) const {
    for (int i = 0; i < nb(); ++i)
      if (bodies[i].name == body_name) return i;
    throw ModelError("model '" + name + "': no link named '" + body_name + "'");
  }
  /// Index of the frame called @p frame_name; ModelError listing the frames otherwise.
  int frameIndex(const std::string& frame_name) const {
    std::string list;
    for (size_t i = 0; i < frames.size(); ++i) {
      if (frames[i].name == frame_name) return static_cast<int>(i);
      list += (i ? ", " : "") + frames[i].name;
    }
    throw ModelError("model '" + name + "': no frame named '" + frame_name + "' (frames: " + list + ")");
  }
  /// Joint index k (0-based, into theta) of the moving joint called @p joint_name.
  int jointIndex(const std::string& joint_name) const {
    for (int k = 0; k < nj(); ++k)
      if (bodies[dof_body[k]].joint_name == joint_name) return k;
    throw ModelError("model '" + name + "': no moving joint named '" + joint_name + "'");
  }
  /// Name of joint k.
  const std::string& jointName(int k) const { return bodies[dof_body[k]].joint_name; }
  /// Limits of joint k.
  const JointLimits& jointLimits(int k) const { return bodies[dof_body[k]].limits; }
  /// True if body a is b or an ancestor of b.
  bool isAncestor(int a, int b) const { return a <= b && b <= bodies[a].last_descendant; }

  /// The same model with every number cast to NewScalar (for Dual evaluation).
  template <typename NewScalar>
  ModelTpl<NewScalar> cast() const {
    ModelTpl<NewScalar> m;
    m.name = name;
    m.dof_body = dof_body;
    m.ee_frame = ee_frame;
    m.wheels = wheels;
    for (const auto& f : frames)
      m.frames.push_back({f.name, f.body, f.rotation.template cast<NewScalar>(), f.origin.template cast<NewScalar>()});
    for (const auto& b : bodies) {
      BodyTpl<NewScalar> c;
      c.name = b.name;
      c.joint_name = b.joint_name;
      c.parent = b.parent;
      c.joint = b.joint;
      c.joint_rotation = b.joint_rotation.template cast<NewScalar>();
      c.joint_origin = b.joint_origin.template cast<NewScalar>();
      c.axis = b.axis.template cast<NewScalar>();
      c.mass = NewScalar(b.mass);
      c.com = b.com.template cast<NewScalar>();
      c.inertia = b.inertia.template cast<NewScalar>();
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
using Frame = FrameTpl<double>;

/// Most bodies a spatial model may have (Data keeps dense (6+n)^2 matrices).
constexpr int kMaxBodies = 5000;

/// Description of one body for ModelBuilder::addBody (SI units).
struct BodySpec {
  std::string name;        ///< new body's name (unique)
  std::string parent;      ///< existing body's name
  std::string joint_name;  ///< joint name (unique)
  JointType joint = JointType::Revolute;
  Eigen::Matrix3d joint_rotation = Eigen::Matrix3d::Identity();  ///< joint frame in the parent frame
  Eigen::Vector3d joint_origin = Eigen::Vector3d::Zero();        ///< [m], in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();               ///< nonzero; normalised by the builder
  double mass = 0;                                               ///< [kg]; > 0 on moving joints
  Eigen::Vector3d com = Eigen::Vector3d::Zero();                 ///< CoM in the body frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();             ///< about the CoM, body axes [kg m^2]
  JointLimits limits;                                            ///< none by default
};

/// Programmatic construction of a spatial Model. Validates masses, inertias (symmetric,
/// principal moments >= 0 and satisfying the triangle inequality), axes (nonzero, finite;
/// normalised), rotations (orthonormal), names and the tree; orders the bodies
/// depth-first. Errors are ModelError naming the model and the link, joint or frame.
class ModelBuilder {
 public:
  /// Starts a model whose base is @p base_name with mass [kg], CoM [m] (base frame) and
  /// inertia about the CoM [kg m^2].
  ModelBuilder(std::string model_name, std::string base_name, double mass, const Eigen::Vector3d& com,
               const Eigen::Matrix3d& inertia);
  /// Adds a body under an existing one. Returns *this.
  ModelBuilder& addBody(const BodySpec& spec);
  /// Adds a named frame at @p origin [m] with @p rotation in the frame of body @p body.
  ModelBuilder& addFrame(std::string name, const std::string& body, const Eigen::Vector3d& origin,
                         const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());
  /// Makes the frame @p name (added before or after) the end-effector.
  ModelBuilder& selectEndEffector(const std::string& name);
  /// Adds a reaction wheel (axis nonzero, normalised; inertia > 0; limits > 0).
  ModelBuilder& addWheel(const Wheel& wheel);
  /// Validates and returns the model. Without a chosen end-effector: a frame
  /// "end_effector" at the origin of the last body in depth-first order.
  Model build() const;

 private:
  std::string name_;
  std::vector<BodySpec> specs_;  // specs_[0] is the base
  struct FrameSpec {
    std::string name, body;
    Eigen::Vector3d origin;
    Eigen::Matrix3d rotation;
  };
  std::vector<FrameSpec> frames_;
  std::vector<Wheel> wheels_;
  std::string ee_frame_;
};

/// Checks a rotational inertia about the CoM: finite, symmetric (1e-9 relative),
/// principal moments >= 0 and each at most the sum of the other two (the triangle
/// inequality of a physical body; 1e-9 relative slack). Returns an empty string if it is
/// physical, else what is wrong ("principal moments (a, b, c) ...").
std::string inertiaProblem(const Eigen::Matrix3d& inertia);

/// A copy of @p model with its reaction wheels replaced by @p wheels (checked as
/// ModelBuilder::addWheel does; axes normalised). URDF has no wheel element: plans and
/// sidecar files add them this way.
Model withWheels(const Model& model, const std::vector<Wheel>& wheels);

/// A copy of @p model with a rigid body (mass [kg], CoM @p com [m] and inertia about
/// that CoM @p inertia [kg m^2], both in frame @p frame's axes and origin) merged into
/// the body that frame is on (payload capture). ModelError if the result is not physical.
Model attachBody(const Model& model, int frame, double mass, const Eigen::Vector3d& com,
                 const Eigen::Matrix3d& inertia);

/// A test and benchmark robot: a base (a 2 m cube of @p base_mass, CoM at its centre)
/// carrying a serial chain of @p n revolute links (1 m, 10 kg slender rods along x), axes
/// cycling z, y, x; joint 1 at (0, 0, 1) m. End-effector at the last tip.
Model spatialChain(int n, double base_mass = 1000.0);

namespace detail {
/// ModelError unless the body a moving joint moves has inertia about (or mass along) its
/// axis (the URDF loader checks each joint with it).
void checkJointInertia(const std::string& model, const Body& b);
}  // namespace detail

}  // namespace rnsim::spatial

#ifndef RNSIM_EXTERN_TEMPLATES  // else compiled once in src/instances/models.cpp
#include "rnsim/spatial/model_impl.hpp"
#endif
