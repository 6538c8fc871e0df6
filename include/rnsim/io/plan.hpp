/// @file
/// Phase plans (YAML, parsed with yaml-cpp in src/ only). The schema is documented key
/// by key in docs/plan.md. Angles are degrees in plans, radians in the returned Plan.
#pragma once

#include <string>
#include <vector>

#include "rnsim/control/registry.hpp"
#include "rnsim/sim/simulator.hpp"

namespace rnsim {

/// A parsed, validated plan, ready for Simulator::run.
struct Plan {
  std::string path;          ///< the plan file
  std::string name;          ///< plan name (default: the file's stem)
  std::string urdf_path;     ///< resolved URDF path
  Model model;               ///< the robot (end-effector as the plan says)
  SimOptions options;        ///< mode, servo, integrator, output period
  Eigen::VectorXd theta0;    ///< initial joint angles [rad]
  Eigen::VectorXd dtheta0;   ///< initial joint rates [rad/s]
  std::vector<Phase> phases;
  std::vector<std::string> warnings;  ///< e.g. a PTP target outside the accessible area, a deprecated spelling
  std::vector<std::string> notes;     ///< what the parser chose (e.g. attitude_joints: auto), one line each
  /// Source locations for validatePlan's messages ("FILE:LINE:COL: KEY"; empty when the
  /// plan was built in code): the initial joints, and each phase's end-effector goal.
  std::string initial_where;
  std::string output_where;  ///< simulation.output_dt, if given
  std::vector<std::string> goal_where;
  /// Default CSV path: the plan's directory and stem with ".csv".
  std::string defaultCsvPath() const;
};

/// Reads and validates @p path. Throws PlanError (plan problems; message
/// "FILE:LINE:COL: KEY: what is wrong (got VALUE)") or ModelError (the URDF). Nothing
/// is written.
Plan loadPlan(const std::string& path);

/// As loadPlan, from YAML text; @p path names the source in messages and anchors
/// relative URDF paths.
Plan loadPlanString(const std::string& yaml, const std::string& path);

/// As loadPlanString for a plan without a `model` key, on @p model (a robot built in code).
Plan loadPlanString(const std::string& yaml, const std::string& path, const Model& model);

/// One phase mapping (as an element of a plan's `phases`, YAML text) on @p model: its
/// controller from the registry with its keys, goal, payload and wheel checked as in plans
/// (PlanError "PATH:LINE:COL: KEY: ..."). For building a law without a plan file.
Phase loadPhaseString(const std::string& yaml, const std::string& path, const Model& model);

/// Checks a parsed plan against its model, the checks that need the robot's geometry
/// (loadPlan calls it; run, check and sweeps see the same messages):
///  - every end-effector target within the arm's reach from joint 1 (PlanError);
///  - the start posture not singular for the first phase's PTP law (PlanError), and a
///    warning when it is near-singular (sigma_min < 0.05 m);
///  - a warning for a transposed-Jacobian PTP target outside the accessible area (eq. 10);
///  - the trajectory CSV's estimated size (samples x columns) within
///    options.max_output_gb (PlanError otherwise: a tiny output_dt or a huge duration).
/// Returns the warnings.
std::vector<std::string> validatePlan(const Plan& plan);

/// Overrides @p plan's simulation mode (`rnsim run --mode`, `rnsim.run(mode=...)`; the
/// spatial backend's overrideSimMode is the same check): PlanError "PLAN: phase 'P':
/// controller 'C' is torque-driven: it needs --mode dynamic" if a phase cannot run in
/// @p mode. @p option names the override in the message ("--mode" or "mode").
void overrideSimMode(Plan& plan, SimMode mode, const std::string& option);

}  // namespace rnsim
