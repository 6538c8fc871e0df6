/// @file
/// The controller registry: every controller a plan (planar or spatial), a sweep,
/// `rnsim controllers`, docs/plan.md and Python can name is declared here once, with its
/// plan keys (type, default, unit, doc, the backends that take them), its goal, how it
/// drives the joints, what it needs (wheels, dynamic mode) and one factory per backend
/// it supports: task dimension 2 (planar) and 3 (spatial; a pose law of dimension 6 when
/// the goal has an orientation). The factories are one template per law. Each
/// controller's declaration is one file in src/controllers/.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "rnsim/backend.hpp"
#include "rnsim/control/rate_law.hpp"
#include "rnsim/planar/model.hpp"
#include "rnsim/spatial/model.hpp"

namespace rnsim {

/// Type of a controller key's value in a plan. D is the task position dimension (2
/// planar, 3 spatial), R the base's rotational dimension (1 planar, 3 spatial), n the
/// number of joints.
enum class ParamType {
  Positive,        ///< number > 0
  NonNegative,     ///< number >= 0
  Gain,            ///< number > 0 (times the identity) or a list of D numbers > 0 (the diagonal)
  Joint,           ///< joint number 1..n or name; stored 0-based
  JointList,       ///< non-empty list of distinct joints; stored 0-based
  JointVector,     ///< list of n numbers, one per joint (SI units)
  AttitudeJoints,  ///< R distinct joints (one joint may be written without brackets) or `auto`
  JointGains,      ///< one number >= 0 for every joint, or a list of n numbers >= 0
};

/// Name of a parameter type as docs and `rnsim --help` show it.
const char* paramTypeName(ParamType t);

/// Which backends a controller or one of its keys applies to (a bit set).
enum BackendSet : unsigned { kPlanarOnly = 1u, kSpatialOnly = 2u, kBothBackends = 3u };

/// Whether @p set holds backend @p b.
inline bool takes(BackendSet set, Backend b) { return (set & (b == Backend::Planar ? 1u : 2u)) != 0; }

/// One plan key of a controller.
struct ParamSpec {
  std::string key;        ///< key in the phase mapping
  ParamType type;
  double default_value;   ///< NaN: no default (see doc); for lists the default is documented
  std::string unit;       ///< e.g. "1/s", "m^-2 s^-1", "s", "" for none
  std::string doc;        ///< one line
  BackendSet backends = kBothBackends;  ///< the backends whose plans take the key
  /// An older spelling still read, with a one-line deprecation note ("" for none).
  std::string deprecated_alias = {};
  /// Only with a goal that has an orientation (spatial pose goals; never in sweeps).
  bool pose_goal_only = false;
};

/// Default goal tolerances: end-effector goals [m], joint goals [deg] (plan units).
constexpr double kDefaultEndEffectorTolerance = 1e-3;
constexpr double kDefaultOrientationToleranceDeg = 0.1;  ///< spatial pose goals [deg]
constexpr double kDefaultJointToleranceDeg = 0.1;

/// What kind of `goal` mapping a controller takes.
enum class GoalKind {
  None,         ///< no goal key
  Joints,       ///< goal: {joints_deg: [...], tolerance_deg} (metres for prismatic joints)
  EndEffector,  ///< goal: {ee: [x, y(, z)], frame: inertial|A, tolerance; spatial: an orientation}
};

/// How a controller drives the joints.
enum class Drive {
  Rates,           ///< a reactionless rate law (the factory's law; realised by the servo or exactly)
  OpenLoopTorque,  ///< constant joint torques (BuiltController::torque); dynamic mode only
  JointPd,         ///< joint PD on a quintic reference (BuiltController::kp, kd, ramp_time); dynamic mode only
};

/// An end-effector goal as a plan gives it: D coordinates and, for spatial pose goals,
/// an orientation. Converts from and to the laws' EndEffectorTargetTpl.
struct GoalTarget {
  TaskFrame frame = TaskFrame::Inertial;
  Eigen::VectorXd position = Eigen::VectorXd::Zero(2);  ///< [m] in @c frame (2 or 3 coordinates)
  bool has_orientation = false;                          ///< spatial pose goals
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();  ///< R_des in @c frame

  GoalTarget() = default;
  template <int D>
  GoalTarget(const EndEffectorTargetTpl<D>& t) : frame(t.frame), position(t.position) {}  // NOLINT: implicit
  /// The position target of task dimension D (the coordinates must number D).
  template <int D>
  EndEffectorTargetTpl<D> as() const {
    if (position.size() != D)
      throw ControlError("end-effector target has " + std::to_string(position.size()) + " coordinates, expected " +
                         std::to_string(D));
    EndEffectorTargetTpl<D> t;
    t.frame = frame;
    t.position = position;
    return t;
  }
};

/// A controller's parameters that the factory rejects: @c key names the plan key (or
/// "goal.joints_deg", "" for the phase mapping itself) so that the parser can report its
/// file:line.
class ParamError : public PlanError {
 public:
  ParamError(std::string key, const std::string& what) : PlanError(what), key(std::move(key)) {}
  std::string key;
};

/// The parsed values of a phase's controller keys, as the factory receives them.
struct ControllerParams {
  const struct ControllerSpec* spec = nullptr;
  std::map<std::string, double> numbers;                 ///< Positive / NonNegative keys given
  std::map<std::string, Eigen::VectorXd> gains;          ///< Gain keys given: 1 or D diagonal entries
  std::map<std::string, int> joints;                     ///< Joint keys given (0-based)
  std::map<std::string, std::vector<int>> joint_lists;   ///< JointList and AttitudeJoints keys given (0-based)
  std::set<std::string> automatic;                       ///< AttitudeJoints keys given as `auto`
  std::map<std::string, Eigen::VectorXd> vectors;        ///< JointVector keys given; JointGains (1 or n entries)
  GoalTarget target;               ///< GoalKind::EndEffector
  Eigen::VectorXd goal_joints;     ///< GoalKind::Joints: the listed values in plan units (deg or m)
  double phase_duration = 0;       ///< [s]
  /// The posture at the phase start when it is known (a plan's first phase, a sweep's
  /// case), else empty: `attitude_joints: auto` is resolved from it.
  Eigen::VectorXd theta_start;
  /// Check the attitude joints' block at theta_start (plans; sweeps leave a bad start
  /// to the case, which then fails).
  bool check_start = false;
  /// Warnings for the user (a deprecated spelling read, with its file:line); the plans and
  /// sweeps of both backends pass them on as their warnings.
  std::vector<std::string> warnings;

  bool has(const std::string& key) const;
  /// A number key, or its declared default.
  double number(const std::string& key) const;
  /// A Gain key as a D x D diagonal matrix, or its default times the identity.
  template <int D>
  Eigen::Matrix<double, D, D> gain(const std::string& key) const {
    const auto it = gains.find(key);
    if (it == gains.end()) return Eigen::Matrix<double, D, D>::Identity() * number(key);
    if (it->second.size() == 1) return Eigen::Matrix<double, D, D>::Identity() * it->second(0);
    if (it->second.size() != D) throw ParamError(key, "expected 1 or " + std::to_string(D) + " gains");
    return Eigen::Matrix<double, D, 1>(it->second).asDiagonal();
  }
  /// The planar gain(): a Gain key as a 2 x 2 matrix.
  Eigen::Matrix2d gain2(const std::string& key) const { return gain<2>(key); }
  /// A Joint key (0-based), or @p fallback.
  int joint(const std::string& key, int fallback) const;
  /// A JointGains key expanded to @p n entries; ParamError if it is missing.
  Eigen::VectorXd jointGains(const std::string& key, int n) const;
  /// goal_joints for the joints @p joints (0-based, same order) in SI units; ParamError
  /// on "goal.joints_deg" if the count differs. Any model (planar or spatial).
  template <typename AnyModel>
  Eigen::VectorXd goalJointsSI(const std::vector<int>& joints, const AnyModel& m) const;
};

/// What a controller's factory returns for task dimension D (2 planar, 3 spatial).
template <int D>
struct BuiltControllerTpl {
  std::shared_ptr<const RateLawTpl<D>> law;  ///< Drive::Rates (null when pose_law is set)
  /// Drive::Rates, spatial goals with an orientation: the pose law (task dimension 6).
  std::shared_ptr<const RateLawTpl<6>> pose_law;
  /// GoalKind::Joints, Drive::JointPd: the goal of every joint (dim n) [rad or m], NaN for
  /// joints the law does not drive (they are not part of the phase goal).
  Eigen::VectorXd joint_goal;
  Eigen::VectorXd torque;          ///< Drive::OpenLoopTorque: joint torques/forces (dim n) [N m or N]
  Eigen::VectorXd kp, kd;          ///< Drive::JointPd: per-joint gains (dim n)
  double ramp_time = 0;            ///< Drive::JointPd: quintic reference time [s]; 0: a step
  std::vector<std::string> notes;  ///< for the report (e.g. the joints `auto` chose)
};
using BuiltController = BuiltControllerTpl<2>;

/// Plan units of joint k: degrees for revolute joints, metres for prismatic ones. Returns
/// the factor to SI (pi/180 or 1). Keys named *_deg and *_deg_s use it per joint. Any
/// model with bodies[dof_body[k]].joint (planar Model, spatial::Model).
template <typename AnyModel>
inline double planUnitToSI(const AnyModel& m, int k) {
  return m.bodies[m.dof_body[k]].joint == JointType::Prismatic ? 1.0 : M_PI / 180.0;
}

/// One controller, declared once for both backends.
struct ControllerSpec {
  std::string name;                 ///< as in plans ("split_ptp")
  std::string summary;              ///< one line, with the paper's equation
  std::vector<ParamSpec> params;    ///< its keys (besides name, duration, goal, ...)
  GoalKind goal = GoalKind::None;
  bool goal_frame_A = false;        ///< EndEffector goals may be in frame {A}
  bool goal_orientation = false;    ///< spatial EndEffector goals may give an orientation (a pose law)
  bool transposed_ptp = false;      ///< a transposed-Jacobian PTP law: warn outside the accessible area
  bool ptp = false;                 ///< the start posture must not be singular for its task Jacobian
  bool uses_wheel = false;          ///< the reaction wheel(s) hold the base attitude in its phases
  Drive drive = Drive::Rates;       ///< OpenLoopTorque and JointPd need simulation.mode: dynamic
  /// Planar factory (task dimension 2); empty: not a planar controller. Throws ParamError
  /// on bad values.
  std::function<BuiltControllerTpl<2>(const ControllerParams&, const Model&)> make;
  /// Spatial factory (task dimension 3, or 6 with a goal orientation); empty: not spatial.
  std::function<BuiltControllerTpl<3>(const ControllerParams&, const spatial::Model&)> make_spatial;

  /// Only in simulation.mode: dynamic (torque-driven).
  bool needsDynamic() const { return drive != Drive::Rates; }
  /// Whether backend @p b has this controller.
  bool supports(Backend b) const { return b == Backend::Planar ? bool(make) : bool(make_spatial); }
  /// The backends that have it.
  BackendSet backends() const;
  /// The key @p key (or the key whose deprecated alias it is); nullptr if none.
  const ParamSpec* param(const std::string& key) const;
  /// The plan keys backend @p b reads for it (aliases included; pose-goal-only keys
  /// unless @p sweep), without the common phase keys and `goal`.
  std::vector<std::string> keys(Backend b, bool sweep = false) const;
};

/// Every registered controller, in the order docs list them.
const std::vector<ControllerSpec>& controllers();
/// The controller called @p name; PlanError listing the names otherwise.
const ControllerSpec& controller(const std::string& name);
/// Names of the registered controllers.
std::vector<std::string> controllerNames();
/// Names of the controllers backend @p b has.
std::vector<std::string> controllerNames(Backend b);
/// The registry as a Markdown table (docs/plan.md's controller table is this text).
std::string controllerTableMarkdown();

template <typename AnyModel>
Eigen::VectorXd ControllerParams::goalJointsSI(const std::vector<int>& js, const AnyModel& m) const {
  const Eigen::Index k = static_cast<Eigen::Index>(js.size());
  if (goal_joints.size() != k)
    throw ParamError("goal.joints_deg", "expected " + std::to_string(k) + " values (one per controlled joint), got " +
                                            std::to_string(goal_joints.size()));
  Eigen::VectorXd v(k);
  for (Eigen::Index i = 0; i < k; ++i) v(i) = goal_joints(i) * planUnitToSI(m, js[static_cast<size_t>(i)]);
  return v;
}

}  // namespace rnsim
