// Internal (src/ only): reads a controller's keys and goal from a YAML phase mapping by
// the types its registry entry declares (control/registry.hpp), for either backend, and
// builds it through the backend's factory; shared by the plan and sweep parsers.
#pragma once

#include <algorithm>
#include <type_traits>

#include "rnsim/control/registry.hpp"
#include "rnsim/spatial/rotation.hpp"
#include "io/yaml_field.hpp"

namespace rnsim {
namespace yamlio {

/// The backend of a model type.
template <typename AnyModel>
constexpr Backend backendOf() {
  return std::is_same_v<AnyModel, spatial::Model> ? Backend::Spatial : Backend::Planar;
}
/// Task position dimension D (2, 3) and base rotation dimension R (1, 3) of a model type.
template <typename AnyModel>
constexpr int taskDimOf() {
  return backendOf<AnyModel>() == Backend::Spatial ? 3 : 2;
}
template <typename AnyModel>
constexpr int rotDimOf() {
  return backendOf<AnyModel>() == Backend::Spatial ? 3 : 1;
}

/// The spelling of @p ps that @p f uses: its key, its deprecated alias (a warning in
/// @p warnings says so), or "" if neither is there.
inline std::string spelling(const Field& f, const ParamSpec& ps, std::vector<std::string>& warnings) {
  const bool alias = !ps.deprecated_alias.empty() && f.has(ps.deprecated_alias);
  if (!alias) return f.has(ps.key) ? ps.key : std::string();
  if (f.has(ps.key)) f[ps.deprecated_alias].fail("give '" + ps.key + "' only ('" + ps.deprecated_alias + "' is its old spelling)");
  warnings.push_back(f[ps.deprecated_alias].where() + ": deprecated spelling of '" + ps.key + "' (it still works; rename it)");
  return ps.deprecated_alias;
}

/// A Gain: one number > 0 or a list of D numbers > 0.
inline Eigen::VectorXd readGain(const Field& v, int D) {
  if (!v.node().IsSequence()) return Eigen::VectorXd::Constant(1, v.positive());
  const Eigen::VectorXd d = v.vector(D);
  for (int i = 0; i < D; ++i)
    if (!(d(i) > 0)) v.at(static_cast<size_t>(i)).fail("gains must be > 0, got " + v.at(static_cast<size_t>(i)).shown());
  return d;
}

/// JointGains: one number >= 0 for all joints or a list of n numbers >= 0.
inline Eigen::VectorXd readJointGains(const Field& v, int n) {
  if (v.node().IsScalar()) return Eigen::VectorXd::Constant(1, v.nonNegative());
  const Eigen::VectorXd g = v.vector(n);
  for (int k = 0; k < n; ++k)
    if (g(k) < 0) v.at(static_cast<size_t>(k)).fail("gains must be >= 0, got " + v.at(static_cast<size_t>(k)).shown());
  return g;
}

/// A non-empty list of distinct joints (0-based).
template <typename AnyModel>
std::vector<int> readJointList(const Field& v, const AnyModel& m) {
  if (!v.node().IsSequence() || v.size() == 0) v.fail("expected a non-empty list of joints, got " + v.shown());
  std::vector<int> js;
  for (size_t i = 0; i < v.size(); ++i) {
    const int k = jointRef(v.at(i), m);
    if (std::find(js.begin(), js.end(), k) != js.end()) v.at(i).fail("joint listed twice");
    js.push_back(k);
  }
  return js;
}

/// AttitudeJoints: `auto`, or R distinct joints (R = 1: one joint, brackets optional).
template <typename AnyModel>
void readAttitudeJoints(const Field& v, const std::string& key, const AnyModel& m, ControllerParams& p) {
  constexpr int R = rotDimOf<AnyModel>();
  if (v.node().IsScalar() && v.text() == "auto") {
    p.automatic.insert(key);
    return;
  }
  if (R == 1 && v.node().IsScalar()) {
    p.joint_lists[key] = {jointRef(v, m)};
    return;
  }
  if (!v.node().IsSequence() || v.size() != static_cast<size_t>(R))
    v.fail(R == 1 ? "expected a joint (number or name) or auto, got " + v.shown()
                  : "expected " + std::to_string(R) + " joints (numbers or names), got " + v.shown());
  p.joint_lists[key] = readJointList(v, m);
}

/// Reads the keys @p spec declares for @p m's backend from @p f (which may hold other keys
/// too: the caller checks the allowed set). Joint keys are 1-based numbers or names in the
/// file and 0-based in the result; deprecated spellings add a warning to p.warnings.
template <typename AnyModel>
ControllerParams readControllerParams(const Field& f, const ControllerSpec& spec, const AnyModel& m) {
  ControllerParams p;
  p.spec = &spec;
  for (const ParamSpec& ps : spec.params) {
    if (!takes(ps.backends, backendOf<AnyModel>())) continue;
    const std::string spelt = spelling(f, ps, p.warnings);
    if (spelt.empty()) continue;
    const Field v = f[spelt];
    switch (ps.type) {
      case ParamType::Positive: p.numbers[ps.key] = v.positive(); break;
      case ParamType::NonNegative: p.numbers[ps.key] = v.nonNegative(); break;
      case ParamType::Gain: p.gains[ps.key] = readGain(v, taskDimOf<AnyModel>()); break;
      case ParamType::Joint: p.joints[ps.key] = jointRef(v, m); break;
      case ParamType::JointList: p.joint_lists[ps.key] = readJointList(v, m); break;
      case ParamType::JointVector: p.vectors[ps.key] = v.vector(m.nj()); break;
      case ParamType::AttitudeJoints: readAttitudeJoints(v, ps.key, m, p); break;
      case ParamType::JointGains: p.vectors[ps.key] = readJointGains(v, m.nj()); break;
    }
  }
  return p;
}

/// The goal's orientation (orientation_rpy_deg: URDF roll-pitch-yaw, or quaternion:
/// [x, y, z, w], in the goal's frame) into @p t and its tolerance [rad]; none: unchanged.
inline void readOrientation(const Field& goal, GoalTarget& t, double& tolerance) {
  const bool rpy = goal.has("orientation_rpy_deg"), quat = goal.has("quaternion");
  if (rpy && quat) goal["quaternion"].fail("give orientation_rpy_deg or quaternion, not both");
  if (!rpy && !quat) {
    if (goal.has("orientation_tolerance_deg")) goal["orientation_tolerance_deg"].fail("the goal has no orientation");
    return;
  }
  if (rpy) {
    const Eigen::Vector3d a = goal["orientation_rpy_deg"].vector(3) * kDeg;
    t.orientation = spatial::rpyToMatrix<double>(a(0), a(1), a(2));
  } else {
    const Field qf = goal["quaternion"];
    const Eigen::Vector4d q = qf.vector(4);
    if (!(std::abs(q.norm() - 1) < 1e-6)) qf.fail("must be a unit quaternion [x, y, z, w], |q| = " + fmt(q.norm()));
    t.orientation = spatial::quaternionToMatrix<double>(q);
  }
  t.has_orientation = true;
  tolerance = positiveOr(goal, "orientation_tolerance_deg", kDefaultOrientationToleranceDeg) * kDeg;
}

/// The tolerances a phase goal sets: position [m] or joints [rad], orientation [rad].
struct GoalTolerance {
  double position = kDefaultEndEffectorTolerance;
  double orientation = kDefaultOrientationToleranceDeg * kDeg;
  double joints = kDefaultJointToleranceDeg * kDeg;
};

/// The `goal` of an end-effector controller: {ee: D coordinates, frame, tolerance} and,
/// for spatial controllers that take one, an orientation.
template <typename AnyModel>
GoalTarget readEndEffectorGoal(const Field& goal, const ControllerSpec& spec, GoalTolerance& tol) {
  constexpr int D = taskDimOf<AnyModel>();
  const bool orientation = D == 3 && spec.goal_orientation;
  if (orientation)
    goal.allowOnly({"ee", "frame", "tolerance", "orientation_rpy_deg", "quaternion", "orientation_tolerance_deg"});
  else
    goal.allowOnly({"ee", "frame", "tolerance"});
  GoalTarget t;
  const Field ee = goal["ee"];
  if (D == 3 && ee.node().IsSequence() && ee.size() == 2)
    ee.fail("a spatial robot's end-effector goal has 3 coordinates [x, y, z] (m), got 2");
  t.position = ee.vector(D);
  if (goal.has("frame")) {
    t.frame = goal["frame"].choice({"inertial", "A"}) == "A" ? TaskFrame::A : TaskFrame::Inertial;
    if (t.frame == TaskFrame::A && !spec.goal_frame_A)
      goal["frame"].fail("controller '" + spec.name + "' takes inertial targets only");
  }
  tol.position = positiveOr(goal, "tolerance", kDefaultEndEffectorTolerance);
  if (orientation) readOrientation(goal, t, tol.orientation);
  return t;
}

/// The phase's `goal` into @p p by the controller's GoalKind (none: no goal key).
/// Joint goals take tolerance_deg in both backends.
template <typename AnyModel>
void readGoal(const Field& f, const ControllerSpec& spec, ControllerParams& p, GoalTolerance& tol) {
  if (spec.goal == GoalKind::EndEffector) {
    p.target = readEndEffectorGoal<AnyModel>(f["goal"], spec, tol);
  } else if (spec.goal == GoalKind::Joints) {
    const Field goal = f["goal"];
    goal.allowOnly({"joints_deg", "tolerance_deg"});
    p.goal_joints = goal["joints_deg"].vector();
    tol.joints = positiveOr(goal, "tolerance_deg", kDefaultJointToleranceDeg) * kDeg;
  }
}

/// A plan phase's controller: its keys and goal read from the phase mapping @p f (whose
/// keys are checked here: @p common, the controller's for @p m's backend, `goal` if it has
/// one), for a phase of @p duration [s] starting at @p theta_start (empty if unknown; the
/// attitude joints are checked there).
template <typename AnyModel>
ControllerParams readPhaseController(const Field& f, const ControllerSpec& spec, const AnyModel& m,
                                     std::vector<std::string> common, double duration,
                                     const Eigen::VectorXd& theta_start, GoalTolerance& tol) {
  for (const std::string& k : spec.keys(backendOf<AnyModel>())) common.push_back(k);
  if (spec.goal != GoalKind::None) common.push_back("goal");
  f.allowOnly(common);
  ControllerParams p = readControllerParams(f, spec, m);
  p.phase_duration = duration;
  p.theta_start = theta_start;
  p.check_start = true;
  readGoal<AnyModel>(f, spec, p, tol);
  return p;
}

/// Fails at the key @p path ("goal.joints_deg", "" for @p f itself) below @p f, or at the
/// deepest part of it that exists; a key of @p spec may be spelt by its deprecated alias.
[[noreturn]] inline void failAtPath(const Field& f, const std::string& path, const std::string& what,
                                    const ControllerSpec* spec = nullptr) {
  const size_t dot = path.find('.');
  std::string k = path.substr(0, dot);
  const ParamSpec* ps = spec && !k.empty() ? spec->param(k) : nullptr;
  if (ps && !f.has(k) && !ps->deprecated_alias.empty() && f.has(ps->deprecated_alias)) k = ps->deprecated_alias;
  if (k.empty() || !f.has(k)) f.fail(what);
  if (dot == std::string::npos) f[k].fail(what);
  failAtPath(f[k], path.substr(dot + 1), what);
}

/// Builds the controller through the factory of @p m's backend, turning a factory's
/// ParamError into a file:line error at the key it names (relative to @p f).
template <typename AnyModel>
auto buildController(const Field& f, const ControllerSpec& spec, const ControllerParams& p, const AnyModel& m) {
  try {
    if constexpr (backendOf<AnyModel>() == Backend::Spatial)
      return spec.make_spatial(p, m);
    else
      return spec.make(p, m);
  } catch (const ParamError& e) {
    failAtPath(f, e.key, e.what(), &spec);
  }
}

/// The phase's controller named by @p f["controller"] for backend @p b: the registry's,
/// or a one-line error at the key naming the backends that have it.
inline const ControllerSpec& phaseController(const Field& f, Backend b) {
  const Field c = f["controller"];
  const std::string name = c.text();
  const std::vector<std::string> all = controllerNames();
  if (std::find(all.begin(), all.end(), name) == all.end()) c.choice(controllerNames(b));  // lists, suggests
  const ControllerSpec& spec = controller(name);
  if (!spec.supports(b))
    c.fail("'" + name + "' is a " + backendName(b == Backend::Planar ? Backend::Spatial : Backend::Planar) +
           " controller and this robot is " + backendName(b) +
           (b == Backend::Spatial ? " (its URDF leaves the xy plane; model.backend: planar forces the planar reading)"
                                  : " (model.backend: spatial reads a planar robot with the spatial backend)") +
           "; " + backendName(b) + " plans use: " + join(controllerNames(b)));
  return spec;
}

}  // namespace yamlio
}  // namespace rnsim
