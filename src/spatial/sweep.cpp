// Sweeps of spatial robots (include/rnsim/sim/spatial_sweep.hpp).
#include "rnsim/sim/spatial_sweep.hpp"

#include <algorithm>
#include <cmath>

#include "rnsim/errors.hpp"
#include "rnsim/spatial/terms.hpp"

namespace rnsim::spatial {

Region classifyTarget(const SweepSpec& spec, const Eigen::Vector3d& t) {
  return t.norm() < spec.reach ? Region::Inside : Region::OutsideReach;
}

CaseResult runCase(const SweepSpec& spec, const SweepCase& c) {
  CaseResult out;
  const SweepLaw& sl = spec.laws.at(static_cast<size_t>(c.law));
  std::vector<TorquePhase> ph(1);
  ph[0].name = sl.kind;
  ph[0].duration = spec.time_limit;
  ph[0].law = TorquePhase::Law::Rate;
  ph[0].goal_tolerance = spec.tolerance;
  const SimOptions opt = sweepCaseOptions(spec, sl);
  try {
    if (c.target_A.size() != 3) throw ModelError("spatial::runCase: a spatial sweep's target has 3 coordinates");
    EndEffectorTarget target;
    target.frame = TaskFrame::A;
    target.position = c.target_A;
    ph[0].rate_law = makePtpLaw(sl, target, spec.model, c.theta0);
    Simulator sim(spec.model, opt);
    InitialState init;
    init.theta = c.theta0;
    const SimResult res = sim.run(init, ph, [&](const Sample& s) {
      if (out.time_to_tol < 0 && s.ee_error < spec.tolerance) out.time_to_tol = s.t;
      out.theta_final = s.theta;
    });
    const PhaseReport& p = res.phases[0];
    out.max_attitude_deg = p.max_attitude_change_deg;
    out.min_sigma = p.min_sigma;
    out.final_error = p.final_ee_error;
    out.final_drive = p.final_drive;
    out.steps = p.steps;
    out.rhs_evals = p.rhs_evals;
    out.outcome = p.goal_met ? Outcome::Reached : p.stalled ? Outcome::Stalled : Outcome::TimedOut;
  } catch (const Error& e) {
    out.outcome = Outcome::Failed;
    out.message = e.what();
  }
  return out;
}

}  // namespace rnsim::spatial
