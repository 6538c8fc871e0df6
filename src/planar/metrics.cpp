// Per-phase report: figures accumulated over the samples, goal, stall, constraints and
// joint limits at the end.
#include "planar/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace rnsim::sim {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
}  // namespace

PhaseMetrics::PhaseMetrics(const Phase& phase, const Model& model, double t_start, double phi_start, double L0)
    : phase_(phase), model_(model), phi_start_(phi_start), L0_(L0), limits_(model) {
  rep_.name = phase.name;
  rep_.controller = phase.law ? phase.law->kind() : "torque";
  rep_.t_start = t_start;
}

void PhaseMetrics::record(const Sample& s) {
  const int n = model_.nj();
  const double att = std::abs(s.phi_b) * kRadToDeg;
  rep_.max_attitude_deg = std::max(rep_.max_attitude_deg, att);
  rep_.max_attitude_change_deg = std::max(rep_.max_attitude_change_deg, std::abs(s.phi_b - phi_start_) * kRadToDeg);
  rep_.peak_wheel_torque = std::max(rep_.peak_wheel_torque, std::abs(s.tau_rw));
  if (!first_ && sat_prev_ && s.saturated) rep_.time_saturated += s.t - t_prev_;
  const double last = std::abs(std::remainder(s.theta(n - 1), 2 * M_PI)) * kRadToDeg;
  rep_.min_abs_last_joint_deg = first_ ? last : std::min(rep_.min_abs_last_joint_deg, last);
  rep_.min_sigma = first_ ? s.sigma_min : std::min(rep_.min_sigma, s.sigma_min);
  rep_.momentum_drift = std::max(rep_.momentum_drift, std::abs(s.L_total - L0_));
  rep_.momentum_scale = std::max(rep_.momentum_scale, s.L_scale);
  limits_.record(s.t, s.theta, s.dtheta, s.tau, rep_.limit_violations);
  sat_prev_ = s.saturated;
  t_prev_ = s.t;
  first_ = false;
}

void PhaseMetrics::finishGoal(const Sample& last, const PlanarTerms& terms, LawWorkspace& ws, double stall_rel_tol) {
  const PhaseGoal& g = phase_.goal;
  if (g.kind == PhaseGoal::Kind::Joints) {
    rep_.has_goal = true;
    rep_.error_unit = "rad";
    rep_.final_error = 0;  // over the joints the goal names (NaN entries are free)
    for (int j = 0; j < model_.nj(); ++j)
      if (!std::isnan(g.joints(j))) rep_.final_error = std::max(rep_.final_error, std::abs(last.theta(j) - g.joints(j)));
    rep_.goal_met = rep_.final_error <= g.tolerance;
  } else if (g.kind == PhaseGoal::Kind::EndEffector || (phase_.law && phase_.law->target())) {
    rep_.has_goal = true;
    rep_.error_unit = "m";
    rep_.final_error = last.ee_error;
    rep_.goal_met = rep_.final_error <= g.tolerance;
    if (phase_.law && phase_.law->target() && !rep_.goal_met) {
      // the last sample left the terms in the law's frame at the final state
      const Eigen::Matrix2Xd& J = phase_.law->taskJacobian(terms, ws);
      const Eigen::Vector2d dx = phase_.law->target()->error(terms);
      rep_.final_drive = (J.transpose() * dx).norm();
      rep_.stalled = isStalled(J, dx, g.tolerance, stall_rel_tol);
    }
  }
}

PhaseReport PhaseMetrics::finish(const Sample& last, const PlanarTerms& terms, LawWorkspace& ws, double stall_rel_tol,
                                 double drift_tolerance) {
  rep_.t_end = last.t;
  finishGoal(last, terms, ws, stall_rel_tol);
  finishChecks(rep_, phase_, rep_.peak_wheel_torque, rep_.momentum_drift, rep_.momentum_scale, drift_tolerance, limits_);
  return rep_;
}

}  // namespace rnsim::sim
