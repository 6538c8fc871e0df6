/// @file
/// Phase-by-phase simulation of a free-floating robot under the reactionless laws,
/// integrated by CVODE in either of two modes (CONVENTIONS.md):
///  - kinematic: joint rates equal the command exactly; the base attitude rate follows
///    from angular momentum conservation (eq. 2, with the wheel's stored momentum);
///  - dynamic: eq. (1) with a computed-torque joint servo tracking the command with time
///    constant T_s and the exact feed-forward d/dt(dtheta_ref) (forward-mode AD).
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rnsim/control/diagnostics.hpp"
#include "rnsim/control/rate_law.hpp"
#include "rnsim/control/servo.hpp"
#include "rnsim/control/wheel.hpp"
#include "rnsim/math/dual.hpp"
#include "rnsim/sim/integrator.hpp"
#include "rnsim/sim/mode.hpp"
#include "rnsim/sim/report.hpp"

namespace rnsim {

/// What a phase should achieve (for the report; the law drives the motion).
struct PhaseGoal {
  enum class Kind { None, Joints, EndEffector };
  Kind kind = Kind::None;
  Eigen::VectorXd joints;          ///< Joints: goal angles [rad] (n)
  EndEffectorTarget target;        ///< EndEffector: target
  double tolerance = 1e-3;         ///< [m] or [rad]
};

/// One phase of a plan (with its task constraints: TaskConstraints, rnsim/sim/report.hpp).
struct Phase : TaskConstraints {
  std::string name;
  double duration = 0;                 ///< [s], > 0
  std::shared_ptr<const RateLaw> law;  ///< joint-rate command; null: open-loop torque
  Eigen::VectorXd torque;              ///< open-loop joint torques (dynamic mode, law null)
  bool wheel = false;                  ///< reaction-wheel attitude control active
  WheelParams wheel_params;
  double payload_mass = 0;             ///< point mass added at the end-effector at the start [kg]
  PhaseGoal goal;
};

/// Simulation settings.
struct SimOptions {
  SimMode mode = SimMode::Dynamic;
  double servo_time_constant = kDefaultServoTimeConstant;  ///< T_s [s] (dynamic mode)
  IntegratorOptions integrator;
  double output_dt = 0.01;            ///< sample period of the output [s]
  double stall_rel_tol = 1e-3;        ///< isStalled() relative tolerance
  /// A phase whose angular momentum drifts by more than this fraction of the system's
  /// momentum scale (plus 1e-9 N m s) violates a constraint: the integration is not to be
  /// trusted (tighten rtol). The scale is the largest Sample::L_scale of the phase.
  double momentum_drift_tolerance = 1e-6;
  /// Largest trajectory CSV a plan may ask for [GB] (estimated before simulating from the
  /// durations, output_dt and the column count; validatePlan refuses more).
  double max_output_gb = 4;
  /// If > 0: a phase with an end-effector target ends early at the first sample whose
  /// error is below this [m] (sweeps stop a converged case there).
  double stop_error = 0;
  /// If > 0: a phase with an end-effector target and a rate law ends early as stalled
  /// once it has met the stall test for this long [s] without progress (StallWatch,
  /// rnsim/sim/stall_watch.hpp; sweeps' `stall_stop_window`). 0: phases run to their end.
  double stall_stop_window = 0;
  /// Phase time before which StallWatch never ends a phase [s] (the law's ramp).
  double stall_stop_after = 0;
  /// Lean samples (sweeps): rate-law phases skip what only the trajectory output needs --
  /// the joint torques and the total angular momentum (Sample::tau, L_total are NaN, so
  /// the momentum-drift check and the effort limits see nothing); the rest is as usual.
  bool lean_samples = false;
};

/// One output sample (inertial frame, SI units, radians).
struct Sample {
  double t = 0;
  int phase = 0;
  double phi_b = 0, w_b = 0;
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  Eigen::VectorXd theta, dtheta, tau;
  Eigen::Vector2d ee = Eigen::Vector2d::Zero(), ee_A = Eigen::Vector2d::Zero();
  double ee_error = std::numeric_limits<double>::quiet_NaN();  ///< |x_des - x_e| [m], NaN without target
  Eigen::Vector2d target = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< inertial [m]
  Eigen::Matrix2Xd joint_positions;  ///< inertial position of each moving joint's axis (2 x n) [m]
  double tau_rw = 0;
  bool saturated = false;
  double h_w = 0;        ///< wheel stored momentum [N m s]
  double L_total = 0;    ///< bodies + wheel angular momentum [N m s]
  double L_coupling = 0; ///< coupling angular momentum m~wm dtheta [N m s]
  /// Momentum scale |m~w w_b| + sum_j |m~wm_j dtheta_j| + |h_w| [N m s]: the size of the
  /// terms whose sum L_total is (the drift check is relative to it).
  double L_scale = 0;
  double sigma_min = 0;  ///< smallest singular value of the phase's task Jacobian [m]
  /// The law's drive ratio |J^T dx| / (sqrt(trace J J^T) |dx|) (its task Jacobian J and
  /// error dx; the stall measure of isStalled); NaN without a rate law with a target.
  double drive_ratio = std::numeric_limits<double>::quiet_NaN();
};

/// Per-phase figures (with what the checks found: PhaseChecks, rnsim/sim/report.hpp:
/// max_attitude_deg = max |phi_b - phi_b(0)|, constraints, joint limits, stopped_stalled).
struct PhaseReport : PhaseChecks {
  std::string name, controller;
  double t_start = 0, t_end = 0;
  double max_attitude_change_deg = 0; ///< max |phi_b - phi_b(phase start)| [deg]
  double peak_wheel_torque = 0;       ///< max |tau_RW| [N m]
  double time_saturated = 0;          ///< time with the wheel at its limit [s] (sampled)
  double final_error = std::numeric_limits<double>::quiet_NaN();  ///< [m] or [rad]
  std::string error_unit;             ///< "m", "rad" or ""
  bool has_goal = false, goal_met = false, stalled = false;
  double final_drive = 0;             ///< |J^T dx_e| at the end (stall measure)
  double min_abs_last_joint_deg = 0;  ///< min |theta_n| wrapped to [-180, 180] (theta_3 for the paper) [deg]
  double min_sigma = 0;               ///< min smallest singular value [m]
  double momentum_drift = 0;          ///< max |L_total - L_total(0)| [N m s]
  double momentum_scale = 0;          ///< max Sample::L_scale over the phase [N m s]
  long steps = 0, rhs_evals = 0;
  double wall_time = 0;               ///< [s]
};

/// Result of a run.
struct SimResult {
  std::vector<PhaseReport> phases;
  IntegratorStats stats;
  double wall_time = 0;
  bool constraints_ok() const {
    for (const auto& p : phases)
      if (p.constraint_violated) return false;
    return true;
  }
};

/// Runs a sequence of phases. Samples are delivered to a callback at every multiple of
/// output_dt and at the end of every phase. Errors: IntegrationError from CVODE,
/// ControlError from a law (e.g. a singular split), both prefixed with phase and time.
class Simulator {
 public:
  Simulator(Model model, SimOptions options);
  ~Simulator();
  /// Simulates from rest at theta0 (joint angles [rad]); dtheta0 is the initial joint
  /// rate (dynamic mode; the base rate follows from zero angular momentum).
  SimResult run(const Eigen::VectorXd& theta0, const Eigen::VectorXd& dtheta0, const std::vector<Phase>& phases,
                const std::function<void(const Sample&)>& on_sample = {});

  /// The equations of motion run() integrates, for benchmarks and checks: starts
  /// @p phase (at t = 0, at rest at joint angles @p theta0 [rad], as run() would start a
  /// plan with it) and returns the state y. Layout: kinematic mode [phi_b, theta, h_w]
  /// (dim n + 2); dynamic mode [phi_b, theta, w_b, dtheta, h_w] (dim 2 n + 3); radians,
  /// rad/s, N m s. @p phase must outlive the following rhs() calls.
  Eigen::VectorXd startPhase(const Eigen::VectorXd& theta0, const Phase& phase);
  /// y' = f(t, y) of the phase started by startPhase (t: run time [s]); exactly what CVODE
  /// evaluates inside run(). Allocation-free.
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> ydot);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool started_ = false;  // startPhase was called (rhs may be evaluated)
};

}  // namespace rnsim
