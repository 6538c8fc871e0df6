/// @file
/// Sweeps of spatial robots: the cases of rnsim/sim/sweep.hpp (start posture, target in
/// frame {A}, law) run by the spatial simulator with the 3-D PTP laws (docs/sweeps.md).
/// The thread pool, the case order, the CSV and the summary are the planar sweeps'.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rnsim/sim/spatial_simulator.hpp"
#include "rnsim/sim/sweep.hpp"
#include "rnsim/spatial/terms.hpp"  // chainReach

namespace rnsim::spatial {

/// A spatial sweep's laws are the planar sweeps' (rnsim::SweepLaw: a registered
/// controller whose goal is an end-effector point in frame {A}, with its keys), built per
/// case by rnsim::makePtpLaw through the registry's spatial factory.
using rnsim::SweepLaw;

/// Integrator steps a spatial sweep's case may take between two samples (by default): a
/// case whose law drives the arm towards a posture where its rates grow without bound (the
/// attitude joints' block of H~_wm nearly singular for eq. 8) needs ever smaller steps and
/// would run for hours; it fails instead (Outcome::Failed, CVODE's "too much work"). Normal
/// cases take a few hundred steps per 0.1 s sample at most.
constexpr long kSweepStepsPerSample = 5000;

/// A spatial sweep's default settings: those of a planar sweep (kinematic mode, BDF at
/// rtol 1e-10, atol 1e-12, samples every 0.1 s) with at most kSweepStepsPerSample steps
/// between samples.
inline SimOptions defaultSweepOptions() {
  const rnsim::SimOptions p = rnsim::defaultSweepOptions();
  SimOptions o;
  o.mode = p.mode;
  o.integrator = p.integrator;
  o.integrator.max_num_steps = kSweepStepsPerSample;
  o.output_dt = p.output_dt;
  return o;
}

/// Everything a spatial sweep needs besides its cases.
struct SweepSpec {
  std::string name;
  Model model;
  std::vector<SweepLaw> laws;
  SimOptions options = defaultSweepOptions();  ///< mode, integrator; output_dt samples time_to_tol
  double time_limit = 60;   ///< [s]
  double tolerance = 1e-3;  ///< success: final error below this [m]
  double reach = 0;         ///< full reach from joint 1 (chainReach) [m]
  /// SimOptions::stall_stop_window of every case [s] (0: each case runs to its time limit
  /// unless it reaches); the wait before it is the law's ramp_time. As the planar SweepSpec.
  double stall_stop_window = 0;
};

/// Inside when |target_A| < reach, else OutsideReach (a spatial sweep has no eq. (10) disc).
Region classifyTarget(const SweepSpec& spec, const Eigen::Vector3d& target_A);

/// Simulates one case (thread-safe: builds its own simulator): one rate-law phase of
/// time_limit from the start posture at rest, ended at the first sample within the
/// tolerance (or, with stall_stop_window, once StallWatch calls it stalled); stalled when
/// the law's drive J^T dx vanishes short of the target (PhaseReport::stalled). max_attitude_deg is the base's largest rotation angle from its
/// start attitude; a law or model error gives Outcome::Failed with the message.
CaseResult runCase(const SweepSpec& spec, const SweepCase& c);

}  // namespace rnsim::spatial
