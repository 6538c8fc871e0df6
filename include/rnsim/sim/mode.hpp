/// @file
/// How a simulator realises a rate law's command (both backends): kinematic (the joint
/// rates are the command exactly, the base follows from momentum conservation) or dynamic
/// (the CONVENTIONS.md servo on the equations of motion).
#pragma once

#include <stdexcept>
#include <string>

namespace rnsim {

/// Kinematic: theta_dot = the command; Dynamic: the computed-torque servo.
enum class SimMode { Kinematic, Dynamic };
/// "kinematic" or "dynamic".
inline const char* simModeName(SimMode m) { return m == SimMode::Kinematic ? "kinematic" : "dynamic"; }

/// The mode named @p name; std::invalid_argument ("mode must be 'kinematic' or 'dynamic',
/// got 'x'") otherwise (Python: ValueError).
inline SimMode simModeFromName(const std::string& name) {
  if (name == "kinematic") return SimMode::Kinematic;
  if (name == "dynamic") return SimMode::Dynamic;
  throw std::invalid_argument("mode must be 'kinematic' or 'dynamic', got '" + name + "'");
}

/// How a user overrides a plan's simulation mode, for messages: @p option "--mode" (the
/// CLI: "--mode dynamic") or "mode" (Python: "mode='dynamic'").
inline std::string modeOverrideText(const std::string& option, SimMode m) {
  return option.rfind("--", 0) == 0 ? option + " " + simModeName(m) : option + "='" + simModeName(m) + "'";
}

}  // namespace rnsim
