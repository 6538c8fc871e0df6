/// @file
/// Phase plans (YAML, parsed with yaml-cpp in src/ only). The schema is documented key
/// by key in docs/plan.md. Angles are degrees in plans, radians in the returned Plan.
#pragma once

#include <string>
#include <vector>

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
  std::vector<std::string> warnings;  ///< e.g. a PTP target outside the accessible area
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

/// Names of the controllers a plan may use.
const std::vector<std::string>& controllerNames();

}  // namespace rnsim
