/// @file
/// Simulation of a spatial free-floating robot, integrated by CVODE: joint torques from
/// an open-loop or a joint-PD law or the servo of a reactionless rate law (the spatial
/// laws of control/laws.hpp), reaction-wheel motor torques, a payload captured at a phase
/// start.
///
/// Two formulations of the same equations:
///  - Reduced (default): the base translation eliminated by zero linear momentum (the
///    system CoM fixed); state y = [quaternion (4), theta (n), w_b (3), theta_dot (n), h (nw)].
///  - Full: the 6-DOF base integrated; y = [p_b (3), quaternion (4), theta (n), v_b (3),
///    w_b (3), theta_dot (n), h (nw)]. Linear momentum and CoM are then conserved only to
///    the integration error (their drift measures it).
/// The quaternion is integrated as four states with the norm-restoring term of
/// quaternionRate (gain SimOptions::quaternion_gain); every use normalises it.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rnsim/control/rate_law.hpp"
#include "rnsim/control/registry.hpp"  // kDefaultJointToleranceDeg
#include "rnsim/control/servo.hpp"
#include "rnsim/control/wheel.hpp"
#include "rnsim/sim/integrator.hpp"
#include "rnsim/sim/mode.hpp"
#include "rnsim/sim/report.hpp"
#include "rnsim/spatial/model.hpp"

namespace rnsim::spatial {

/// How the base translation is handled (see the file comment).
enum class Formulation { Reduced, Full };
inline const char* formulationName(Formulation f) { return f == Formulation::Reduced ? "reduced" : "full"; }

/// A rigid payload attached to a frame at the start of a phase, at rest in the inertial
/// frame before (generalized momentum H v is conserved across the attachment, so the
/// system's linear and angular momentum are too).
struct Payload {
  int frame = -1;                                      ///< frame it is attached to (-1: none)
  double mass = 0;                                     ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       ///< CoM in the frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   ///< about its CoM, frame axes [kg m^2]
};

/// One phase: a joint torque law (open loop, joint PD, or the servo of a reactionless rate
/// law) and the wheels' motor torques, with its task constraints (TaskConstraints,
/// rnsim/sim/report.hpp).
struct TorquePhase : TaskConstraints {
  /// OpenLoop: tau = torque. JointPd: PD on a quintic reference. Rate: the joints follow
  /// the rate law's command through the servo of CONVENTIONS.md (joint accelerations
  /// d/dt(cmd) + (cmd - theta_dot) / T_s, the feed-forward exact from a Dual evaluation of
  /// the law; the joint torques are the computed torques that realise them). Rate phases
  /// need the reduced formulation.
  enum class Law { OpenLoop, JointPd, Rate };
  std::string name;
  double duration = 0;                ///< [s], > 0
  Law law = Law::OpenLoop;
  Eigen::VectorXd torque;             ///< OpenLoop: joint torques/forces (dim n) [N m or N]
  Eigen::VectorXd goal;               ///< JointPd, Rate with joint goals: goal positions (dim n) [rad or m]; NaN: not driven
  Eigen::VectorXd kp, kd;             ///< JointPd: tau = kp (ref - theta) + kd (ref_dot - theta_dot), per joint
  double ramp_time = 0;               ///< JointPd: quintic reference from the start posture over this [s]; 0: a step
  Eigen::VectorXd wheel_torque;       ///< motor torque of each wheel (dim nw) [N m]; clipped at the wheel's limit
  Payload payload;                    ///< attached at the phase start (frame -1: none)
  std::shared_ptr<const RateLaw> rate_law;  ///< Rate: the law (control/laws.hpp, task dimension 3)
  /// Rate, instead of rate_law: a pose law (task dimension 6: end-effector position and
  /// orientation, control/laws.hpp's spatial::Pose* laws).
  std::shared_ptr<const PoseRateLaw> pose_law;
  /// Rate, dynamic mode: the wheels hold the phase-start attitude by the three-axis law of
  /// control/wheel.hpp (feed-forward of the joints' reaction, PD on the attitude error,
  /// pseudo-inverse allocation), each wheel saturated at its max_torque, and a wheel at its
  /// max_momentum gets no torque that would raise |h_k|; wheel_torque is then ignored.
  /// Kinematic mode: ideal wheels, the base held exactly (w_b = 0) and h the minimum-norm
  /// momentum that keeps the total (plus what h held in the null space of the axes).
  bool wheel_attitude = false;
  WheelAttitudeParams wheel_gains;
  double goal_tolerance = 1e-3;       ///< Rate with an end-effector target: reached within this [m]
  double orientation_tolerance = 1e-3;  ///< pose_law: and the orientation within this [rad]
  /// Joint goals (JointPd, Rate with `goal`): reached when every driven joint ends within
  /// this of its goal [rad or m] (goal.tolerance_deg; as planar joint goals).
  double joint_tolerance = kDefaultJointToleranceDeg * M_PI / 180;
  /// Controller name for reports ("torque", "joint_pd" or the rate law's kind).
  std::string controllerName() const {
    return law == Law::OpenLoop ? "torque"
           : law == Law::JointPd ? "joint_pd"
           : rate_law            ? rate_law->kind()
           : pose_law            ? pose_law->kind()
                                 : "rate";
  }
  /// Rate: the law's frame and whether it has an end-effector target (of either law).
  bool hasTarget() const { return law == Law::Rate && (rate_law ? rate_law->target() != nullptr : pose_law && pose_law->target() != nullptr); }
};

/// Simulation settings.
struct SimOptions {
  Formulation formulation = Formulation::Reduced;
  /// How rate-law phases realise their command: Dynamic (the servo; torque phases too) or
  /// Kinematic (theta_dot = the command exactly, w_b from the conserved angular momentum:
  /// every phase must then be a rate-law phase, the velocity entries of the state are
  /// set from the positions, the joint torques are 0).
  SimMode mode = SimMode::Dynamic;
  IntegratorOptions integrator;
  double output_dt = 0.01;        ///< sample period [s]
  double quaternion_gain = 1.0;   ///< gamma of the quaternion's norm-restoring term [1/s]
  double servo_time_constant = kDefaultServoTimeConstant;  ///< T_s of rate-law phases' servo [s]
  double stall_rel_tol = 1e-3;    ///< isStalled() relative tolerance (control/diagnostics.hpp)
  /// If > 0: a rate-law phase with an end-effector target ends early at the first sample
  /// whose error is below this [m] (sweeps stop a converged case there).
  double stop_error = 0;
  /// If > 0: a rate-law phase with an end-effector target ends early as stalled once it
  /// has met the stall test for this long [s] without progress (StallWatch,
  /// rnsim/sim/stall_watch.hpp; sweeps' `stall_stop_window`), as planar SimOptions. For
  /// pose laws the watch (as stop_error) reads the position error, the drive ratio the
  /// whole error: a stall of the orientation alone runs to the phase's end.
  double stall_stop_window = 0;
  /// Phase time before which StallWatch never ends a phase [s] (the law's ramp).
  double stall_stop_after = 0;
  /// Lean samples (sweeps), as planar SimOptions::lean_samples: skip what only the
  /// trajectory output and the drift figures need -- the frames, the CoM, the momenta, the
  /// energy and the momentum scale (Sample::frames empty, the rest NaN; the drift figures
  /// and the momentum-drift check then see nothing); the rest is as usual.
  bool lean_samples = false;
  /// A phase whose angular momentum drifts by more than this fraction of the system's
  /// momentum scale (PhaseReport::momentum_scale, plus 1e-9 N m s) violates a constraint:
  /// the integration is not to be trusted (tighten rtol). As planar SimOptions.
  double momentum_drift_tolerance = 1e-6;
  /// Largest trajectory CSV a plan may ask for [GB] (simulation.max_output_gb; checked
  /// when the plan is read, as planar SimOptions::max_output_gb).
  double max_output_gb = 4;
};

/// The state at t = 0.
struct InitialState {
  Eigen::VectorXd theta;                                   ///< joint positions (dim n) [rad or m]
  Eigen::VectorXd dtheta;                                  ///< joint rates (dim n); empty: 0
  Eigen::Vector3d w_b = Eigen::Vector3d::Zero();           ///< base angular velocity, base frame [rad/s]
  Eigen::Vector4d quaternion = Eigen::Vector4d(0, 0, 0, 1);  ///< base orientation (x, y, z, w)
  Eigen::VectorXd h;                                       ///< wheel momenta (dim nw) [N m s]; empty: 0
};

/// One output sample (inertial frame, SI units).
struct Sample {
  double t = 0;
  int phase = 0;
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  ///< base frame origin [m]
  Eigen::Vector4d quaternion = Eigen::Vector4d(0, 0, 0, 1);  ///< normalised (x, y, z, w)
  double quaternion_norm = 1;                                ///< |q| of the integrated state
  Eigen::Vector3d w_b = Eigen::Vector3d::Zero();             ///< base frame [rad/s]
  Eigen::Vector3d v_b = Eigen::Vector3d::Zero();             ///< base origin velocity, base frame [m/s]
  Eigen::VectorXd theta, dtheta, tau;                        ///< joints (dim n)
  Eigen::VectorXd h, tau_w;                                  ///< wheels (dim nw)
  Eigen::Matrix3Xd frames;                                   ///< origin of every model frame (3 x frames) [m]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();             ///< system CoM [m]
  Eigen::Vector3d P = Eigen::Vector3d::Zero();               ///< linear momentum [kg m/s]
  Eigen::Vector3d L = Eigen::Vector3d::Zero();               ///< angular momentum about the CoM, wheels included [N m s]
  double energy = 0;                                         ///< kinetic energy, wheels' axial energy included [J]
  /// Rate-law phases with an end-effector target: |x_des - x_e| [m] and the smallest
  /// singular value of the law's task Jacobian (J_FAR, J^ or J_v) [m]; NaN otherwise.
  double ee_error = std::numeric_limits<double>::quiet_NaN();
  double sigma_min = std::numeric_limits<double>::quiet_NaN();
  double manipulability = std::numeric_limits<double>::quiet_NaN();  ///< sqrt(det(J J^T)) of that Jacobian
  /// Pose laws: the rotation angle from the end-effector's orientation to the target's [rad]; NaN otherwise.
  double ee_orientation_error = std::numeric_limits<double>::quiet_NaN();
  /// The end-effector target's position in the inertial frame (a frame-{A} target where {A} is
  /// at this sample) [m]; NaN without a target.
  Eigen::Vector3d target = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double momentum_scale = 0;  ///< sum over bodies of |I w| + |m (c - g) x cdot| + sum |h_k| [N m s] (drift reference)
  /// The law's drive ratio |J^T dx| / (sqrt(trace J J^T) |dx|) (its task Jacobian J and
  /// error dx, metres and radians; the stall measure of isStalled); NaN without a target.
  double drive_ratio = std::numeric_limits<double>::quiet_NaN();
};

/// Per-phase figures (with what the checks found: PhaseChecks, rnsim/sim/report.hpp:
/// max_attitude_deg = the base's largest rotation angle from its attitude at t = 0, the
/// task constraints, joint limits, the momentum drift and the wheels' momentum limits,
/// stopped_stalled).
struct PhaseReport : PhaseChecks {
  std::string name, controller;
  double t_start = 0, t_end = 0;
  double max_attitude_change_deg = 0;  ///< max rotation angle of the base from its phase-start attitude [deg]
  double max_P_drift = 0;              ///< max |P - P(run start)| [kg m/s]
  double max_L_drift = 0;              ///< max |L - L(run start)| [N m s]
  double max_com_drift = 0;            ///< max |CoM - CoM(phase start)| [m] (a capture moves the CoM)
  double max_energy_drift = std::numeric_limits<double>::quiet_NaN();  ///< torque-free phases: max |E - E(phase start)| [J]
  double momentum_scale = 0;           ///< max Sample::momentum_scale [N m s]
  double max_quaternion_norm_error = 0;  ///< max ||q| - 1|
  double final_joint_error = std::numeric_limits<double>::quiet_NaN();  ///< joint goals: max |goal - theta| at the end
  double final_ee_error = std::numeric_limits<double>::quiet_NaN();     ///< Rate with a target: |x_des - x_e| at the end [m]
  /// Pose laws: the rotation angle from the end-effector's orientation to the target's at the end [rad].
  double final_orientation_error = std::numeric_limits<double>::quiet_NaN();
  /// Rate with a target: final_ee_error <= goal_tolerance (and the orientation's); joint
  /// goals: final_joint_error <= joint_tolerance; true without a goal. JSON: also
  /// goal_reached (deprecated).
  bool goal_met = true;
  /// The phase has a goal (a joint goal or an end-effector target; JSON has_goal, the
  /// report's goal column), as the planar PhaseReport::has_goal.
  bool hasGoal() const { return !std::isnan(final_joint_error) || !std::isnan(final_ee_error); }
  /// Rate with a target not reached: the transposed-Jacobian drive |J^T dx| vanishes
  /// relative to |dx| at the end (isStalled with SimOptions::stall_rel_tol): the law is at
  /// an equilibrium short of its target. final_drive is |J^T dx| there [m^2].
  bool stalled = false;
  double final_drive = 0;
  double min_sigma = std::numeric_limits<double>::quiet_NaN();  ///< min Sample::sigma_min over the phase [m]
  double min_manipulability = std::numeric_limits<double>::quiet_NaN();  ///< min Sample::manipulability over the phase
  double peak_joint_rate = 0;          ///< max |theta_dot_k| over the revolute joints at the samples [rad/s]
  double peak_wheel_torque = 0;        ///< max |tau_k| [N m]
  double peak_wheel_momentum = 0;      ///< max |h_k| [N m s]
  bool wheel_momentum_exceeded = false;  ///< some |h_k| beyond its max_momentum
  double wheel_saturation_time = 0;    ///< wheel_attitude: time some wheel was saturated [s] (at the samples)
  long steps = 0, rhs_evals = 0;
  double wall_time = 0;                ///< [s]
};

/// Result of a run.
struct SimResult {
  std::vector<PhaseReport> phases;
  IntegratorStats stats;
  double wall_time = 0;
  /// No phase violated a constraint (PhaseReport::constraint_violated).
  bool constraints_ok() const {
    for (const auto& p : phases)
      if (p.constraint_violated) return false;
    return true;
  }
};

/// Runs a sequence of torque phases. Samples go to a callback at every multiple of
/// output_dt and at each phase's start and end. Errors (IntegrationError, ModelError,
/// ControlError from a law) are prefixed with the phase and time; inputs of the wrong
/// size throw ArgumentError.
class Simulator {
 public:
  Simulator(Model model, SimOptions options);
  ~Simulator();
  SimResult run(const InitialState& initial, const std::vector<TorquePhase>& phases,
                const std::function<void(const Sample&)>& on_sample = {});
  /// The state y of @p initial in this simulator's formulation (layout: file comment).
  Eigen::VectorXd initialState(const InitialState& initial);
  /// y' = f(t, y) for phase @p phase starting at t = 0 from @p y0 (its PD reference
  /// starts there): exactly what CVODE evaluates inside run(). For tests and benchmarks.
  void rhs(const TorquePhase& phase, const Eigen::VectorXd& y0, double t, const Eigen::Ref<const Eigen::VectorXd>& y,
           Eigen::Ref<Eigen::VectorXd> ydot);
  /// The sample at state @p y (as run() records it); a phase not seen before starts at
  /// t = 0 from @p y (its law's phase state, the attitude its wheels hold).
  Sample sample(const TorquePhase& phase, double t, const Eigen::Ref<const Eigen::VectorXd>& y);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rnsim::spatial
