/// @file
/// What both backends' per-phase reports share: the task constraints and joint limits a
/// phase is checked against (TaskConstraints) and what the checks found (PhaseChecks, a base of
/// the planar and the spatial PhaseReport) and the record of a joint limit exceeded (LimitViolation).
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace rnsim {

/// A joint limit (URDF <limit> or the plan's joint_limits) exceeded in a phase.
struct LimitViolation {
  int joint = 0;            ///< 0-based joint index
  std::string joint_name;
  std::string kind;         ///< "position", "velocity" or "effort"
  double first_time = 0;    ///< first sample beyond the limit [s]
  double worst = 0;         ///< the value furthest beyond it (SI: rad, rad/s, N m or m, m/s, N)
  double limit = 0;         ///< the bound it crossed (SI)
};

/// A phase's task constraints (plan `constraints:`), as both backends' phases carry them.
struct TaskConstraints {
  /// Max base attitude error allowed [deg]: planar |phi_b - phi_b(0)|, spatial the rotation
  /// angle of the base from its attitude at t = 0 (infinity: none).
  double max_attitude_deg = std::numeric_limits<double>::infinity();
  /// Max |tau_RW| allowed of any wheel [N m] (infinity: none).
  double max_wheel_torque = std::numeric_limits<double>::infinity();
};

/// What a phase's checks found (a base of both backends' PhaseReport): the task
/// constraints, the joint limits, the early stall stop.
struct PhaseChecks {
  double max_attitude_deg = 0;       ///< max base attitude error from t = 0 over the phase [deg] (as TaskConstraints)
  bool constraint_violated = false;  ///< a task constraint, a joint limit, the momentum check or a wheel limit
  std::string constraint_message;    ///< each violation, "; "-separated
  std::vector<LimitViolation> limit_violations;  ///< one per joint and kind, in order of first time
  bool stopped_stalled = false;      ///< ended early by SimOptions::stall_stop_window
  /// Records one violation.
  void violate(const std::string& message) {
    constraint_violated = true;
    constraint_message += (constraint_message.empty() ? "" : "; ") + message;
  }
};

}  // namespace rnsim
