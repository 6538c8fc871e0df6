/// @file
/// Phase plans for spatial robots (`model.backend: spatial`, or a URDF that is not
/// planar): torque-driven phases (controllers `torque` and `joint_pd`), reaction wheels,
/// payload capture. Schema: docs/spatial.md. YAML is parsed in src/ only.
#pragma once

#include <string>
#include <vector>

#include "rnsim/backend.hpp"
#include "rnsim/sim/spatial_simulator.hpp"

namespace rnsim {

/// The backend of the plan at @p path: model.backend if given (planar, spatial, auto),
/// else (auto) planar if its URDF is planar (urdfIsPlanar), spatial otherwise. Throws
/// PlanError for unreadable YAML or a missing model.urdf (the full parse reports the rest).
Backend planBackend(const std::string& path);
/// As planBackend, for the plan text @p yaml read from @p path (relative URDF paths).
Backend planBackendString(const std::string& yaml, const std::string& path);

}  // namespace rnsim

namespace rnsim::spatial {

/// A parsed, checked spatial plan, ready for Simulator::run.
struct Plan {
  std::string path;        ///< the plan file
  std::string name;        ///< plan name (default: the file's stem)
  std::string urdf_path;   ///< resolved URDF path
  std::string wheels_path; ///< resolved wheel sidecar file (empty: none or inline)
  Model model;             ///< the robot with its wheels
  SimOptions options;
  InitialState initial;
  std::vector<TorquePhase> phases;
  /// What to fix (a deprecated spelling), one line each, as planar plans' warnings;
  /// `rnsim` and `rnsim check` print them to stderr ("rnsim: warning: ...").
  std::vector<std::string> warnings;
  /// What the parser chose for the user (e.g. `attitude_joints: auto`), one line each;
  /// the report and `rnsim check` print them ("note: ...").
  std::vector<std::string> notes;
  /// Default CSV path: the plan's directory and stem with ".csv".
  std::string defaultCsvPath() const;
};

/// Reads and checks a spatial plan. PlanError "FILE:LINE:COL: KEY: what is wrong (got
/// VALUE)" for plan problems (unknown keys, wrong types or sizes, NaN, non-positive
/// durations, an unknown joint or frame, an output estimated beyond max_output_gb);
/// model problems from the URDF come as PlanError at model.urdf. Nothing is written.
Plan loadPlan(const std::string& path);

/// As loadPlan, from YAML text (@p path names the source and anchors relative paths).
Plan loadPlanString(const std::string& yaml, const std::string& path);

/// Overrides @p plan's simulation mode as rnsim::overrideSimMode does for planar plans;
/// also PlanError if the kinematic mode meets `formulation: full`.
void overrideSimMode(Plan& plan, SimMode mode, const std::string& option);

/// One phase mapping (YAML text, as in a plan's `phases`) for @p model, through the
/// controller registry: PlanError as loadPlan. @p theta_start: the posture at the phase
/// start if known (then `attitude_joints: auto` resolves and the attitude joints are
/// checked there), else empty. Python's rnsim.spatial.make_controller reads laws so.
TorquePhase loadPhaseString(const std::string& yaml, const std::string& path, const Model& model,
                            const Eigen::VectorXd& theta_start = Eigen::VectorXd());

/// The controllers a spatial plan may name (the registry's spatial ones, for --help and
/// errors).
std::vector<std::string> controllerNames();

}  // namespace rnsim::spatial
