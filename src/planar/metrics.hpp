// Internal (src/sim): the per-phase figures of a PhaseReport, accumulated sample by
// sample, and the end-of-phase goal, stall, constraint and joint-limit checks.
#pragma once

#include "rnsim/sim/simulator.hpp"
#include "sim/phase_checks.hpp"

namespace rnsim::sim {

/// Accumulates one phase's report.
class PhaseMetrics {
 public:
  /// @p phi_start: base attitude at the phase start [rad]; @p L0: total angular momentum.
  PhaseMetrics(const Phase& phase, const Model& model, double t_start, double phi_start, double L0);
  /// One sample of the phase (in time order).
  void record(const Sample& s);
  /// End of the phase at the last recorded sample @p last: goal, stall (from the law's
  /// @p terms and @p ws at the final state), task constraints and joint limits.
  PhaseReport finish(const Sample& last, const PlanarTerms& terms, LawWorkspace& ws, double stall_rel_tol,
                     double drift_tolerance);

 private:
  void finishGoal(const Sample& last, const PlanarTerms& terms, LawWorkspace& ws, double stall_rel_tol);

  const Phase& phase_;
  const Model& model_;
  PhaseReport rep_;
  double phi_start_, L0_, t_prev_ = 0;
  bool first_ = true, sat_prev_ = false;
  JointLimitWatch<Model> limits_;
};

}  // namespace rnsim::sim
