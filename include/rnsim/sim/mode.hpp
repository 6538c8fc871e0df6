/// @file
/// How a simulator realises a rate law's command (both backends): kinematic (the joint
/// rates are the command exactly, the base follows from momentum conservation) or dynamic
/// (the CONVENTIONS.md servo on the equations of motion).
#pragma once

namespace rnsim {

/// Kinematic: theta_dot = the command; Dynamic: the computed-torque servo.
enum class SimMode { Kinematic, Dynamic };
/// "kinematic" or "dynamic".
inline const char* simModeName(SimMode m) { return m == SimMode::Kinematic ? "kinematic" : "dynamic"; }

}  // namespace rnsim
