/// @file
/// The controller registry: every controller a plan, a sweep, `rnsim --help`, `rnsim
/// check`, docs/plan.md and (later) Python can name is declared here once, with its plan
/// keys (type, default, unit, doc), its goal, what it needs (wheel, dynamic mode) and
/// its factory. Each controller's declaration is one file in src/controllers/.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rnsim/control/rate_law.hpp"
#include "rnsim/planar/model.hpp"

namespace rnsim {

/// Type of a controller key's value in a plan.
enum class ParamType {
  Positive,       ///< number > 0
  NonNegative,    ///< number >= 0
  GainMatrix2,    ///< number > 0 (times the identity) or a list of 2 numbers > 0 (diagonal)
  Joint,          ///< joint number 1..n or name; stored 0-based
  JointList,      ///< non-empty list of distinct joints; stored 0-based
  JointVector,    ///< list of n numbers, one per joint (SI units)
};

/// Name of a parameter type as docs and `rnsim --help` show it.
const char* paramTypeName(ParamType t);

/// One plan key of a controller.
struct ParamSpec {
  std::string key;        ///< key in the phase mapping
  ParamType type;
  double default_value;   ///< NaN: no default (see doc); for lists the default is documented
  std::string unit;       ///< e.g. "1/s", "m^-2 s^-1", "s", "" for none
  std::string doc;        ///< one line
};

/// Default goal tolerances: end-effector goals [m], joint goals [deg] (plan units).
constexpr double kDefaultEndEffectorTolerance = 1e-3;
constexpr double kDefaultOrientationToleranceDeg = 0.1;  ///< spatial pose goals [deg]
constexpr double kDefaultJointToleranceDeg = 0.1;

/// What kind of `goal` mapping a controller takes.
enum class GoalKind {
  None,         ///< no goal key
  Joints,       ///< goal: {joints_deg: [...], tolerance_deg} (metres for prismatic joints)
  EndEffector,  ///< goal: {ee: [x, y], frame: inertial|A, tolerance}
};

/// The parsed values of a phase's controller keys, as the factory receives them.
struct ControllerParams {
  const struct ControllerSpec* spec = nullptr;
  std::map<std::string, double> numbers;                 ///< Positive / NonNegative keys given
  std::map<std::string, Eigen::Matrix2d> gains;          ///< GainMatrix2 keys given
  std::map<std::string, int> joints;                     ///< Joint keys given (0-based)
  std::map<std::string, std::vector<int>> joint_lists;   ///< JointList keys given (0-based)
  std::map<std::string, Eigen::VectorXd> vectors;        ///< JointVector keys given
  EndEffectorTarget target;        ///< GoalKind::EndEffector
  Eigen::VectorXd goal_joints;     ///< GoalKind::Joints: the listed values in plan units (deg or m)
  double phase_duration = 0;       ///< [s]

  bool has(const std::string& key) const;
  /// A number key, or its declared default.
  double number(const std::string& key) const;
  /// A GainMatrix2 key, or its default times the identity.
  Eigen::Matrix2d gain2(const std::string& key) const;
  /// A Joint key (0-based), or @p fallback.
  int joint(const std::string& key, int fallback) const;
  /// goal_joints for the joints @p joints (0-based, same order) in SI units; ParamError
  /// on "goal.joints_deg" if the count differs.
  Eigen::VectorXd goalJointsSI(const std::vector<int>& joints, const Model& m) const;
};

/// A controller's parameters that the factory rejects: @c key names the plan key (or
/// "goal.joints_deg", ...) so that the parser can report its file:line.
class ParamError : public PlanError {
 public:
  ParamError(std::string key, const std::string& what) : PlanError(what), key(std::move(key)) {}
  std::string key;
};

/// What a controller's factory returns.
struct BuiltController {
  std::shared_ptr<const RateLaw> law;  ///< null for open-loop torque
  /// GoalKind::Joints: the goal of every joint (dim n) [rad or m], NaN for joints the
  /// law does not drive (they are not part of the phase goal).
  Eigen::VectorXd joint_goal;
};

/// Plan units of joint k: degrees for revolute joints, metres for prismatic ones. Returns
/// the factor to SI (pi/180 or 1). Keys named *_deg and *_deg_s use it per joint. Any
/// model with bodies[dof_body[k]].joint (planar Model, spatial::Model).
template <typename AnyModel>
inline double planUnitToSI(const AnyModel& m, int k) {
  return m.bodies[m.dof_body[k]].joint == JointType::Prismatic ? 1.0 : M_PI / 180.0;
}

/// One controller, declared once.
struct ControllerSpec {
  std::string name;                 ///< as in plans ("split_ptp")
  std::string summary;              ///< one line, with the paper's equation
  std::vector<ParamSpec> params;    ///< its keys (besides name, duration, goal, ...)
  GoalKind goal = GoalKind::None;
  bool goal_frame_A = false;        ///< EndEffector goals may be in frame {A}
  bool transposed_ptp = false;      ///< a transposed-Jacobian PTP law: warn outside the accessible area
  bool ptp = false;                 ///< the start posture must not be singular for its task Jacobian
  bool uses_wheel = false;          ///< the reaction wheel is on in its phases
  bool needs_dynamic = false;       ///< only in simulation.mode: dynamic
  /// Open-loop joint torques from the JointVector key `torques` (no law).
  bool open_loop_torque = false;
  /// Builds the law (nullptr for open-loop torque); throws ParamError on bad values.
  std::function<BuiltController(const ControllerParams&, const Model&)> make;

  const ParamSpec* param(const std::string& key) const;
};

/// Every registered controller, in the order docs list them.
const std::vector<ControllerSpec>& controllers();
/// The controller called @p name; PlanError listing the names otherwise.
const ControllerSpec& controller(const std::string& name);
/// Names of the registered controllers.
std::vector<std::string> controllerNames();
/// The registry as a Markdown table (docs/plan.md's controller table is this text).
std::string controllerTableMarkdown();

}  // namespace rnsim
