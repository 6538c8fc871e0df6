// Per-phase report: figures accumulated over the samples, goal, stall, constraints and
// joint limits at the end.
#include "planar/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "rnsim/io/format.hpp"

namespace rnsim::sim {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
}  // namespace

PhaseMetrics::PhaseMetrics(const Phase& phase, const Model& model, double t_start, double phi_start, double L0)
    : phase_(phase), model_(model), phi_start_(phi_start), L0_(L0) {
  rep_.name = phase.name;
  rep_.controller = phase.law ? phase.law->kind() : "torque";
  rep_.t_start = t_start;
  for (int k = 0; k < model.nj(); ++k) has_limits_ = has_limits_ || model.jointLimits(k).any();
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
  for (int k = 0; has_limits_ && k < n; ++k) {
    const JointLimits& l = model_.jointLimits(k);
    if (s.theta(k) < l.lower) limit(k, "position", s.theta(k), l.lower, s.t);
    if (s.theta(k) > l.upper) limit(k, "position", s.theta(k), l.upper, s.t);
    if (std::abs(s.dtheta(k)) > l.velocity) limit(k, "velocity", s.dtheta(k), l.velocity, s.t);
    if (std::abs(s.tau(k)) > l.effort) limit(k, "effort", s.tau(k), l.effort, s.t);
  }
  sat_prev_ = s.saturated;
  t_prev_ = s.t;
  first_ = false;
}

// Records a sample beyond a limit: the first time per joint and kind, and the worst value.
void PhaseMetrics::limit(int joint, const char* what, double value, double bound, double t) {
  for (LimitViolation& v : rep_.limit_violations)
    if (v.joint == joint && v.kind == what) {
      if (std::abs(value) - std::abs(v.limit) > std::abs(v.worst) - std::abs(v.limit)) {
        v.worst = value;
        v.limit = bound;
      }
      return;
    }
  rep_.limit_violations.push_back({joint, model_.jointName(joint), what, t, value, bound});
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

void PhaseMetrics::finishConstraints(double drift_tolerance) {
  auto add = [&](const std::string& m) {
    rep_.constraint_violated = true;
    rep_.constraint_message += (rep_.constraint_message.empty() ? "" : "; ") + m;
  };
  if (rep_.max_attitude_deg > phase_.max_attitude_deg)
    add("max |base attitude| " + formatNumber(rep_.max_attitude_deg, 6) + " deg > " +
        formatNumber(phase_.max_attitude_deg, 6) + " deg");
  if (rep_.peak_wheel_torque > phase_.max_wheel_torque + 1e-12)
    add("peak |tau_RW| " + formatNumber(rep_.peak_wheel_torque, 6) + " N m > " + formatNumber(phase_.max_wheel_torque, 6) +
        " N m");
  if (rep_.momentum_drift > drift_tolerance * rep_.momentum_scale + 1e-9)
    add("angular momentum drift " + formatNumber(rep_.momentum_drift, 3) + " N m s > " +
        formatNumber(drift_tolerance, 3) + " of the momentum scale " + formatNumber(rep_.momentum_scale, 3) +
        " N m s: the integration is inaccurate (tighten integrator.rtol)");
  for (const LimitViolation& v : rep_.limit_violations) {
    const bool prismatic = model_.bodies[model_.dof_body[v.joint]].joint == JointType::Prismatic;
    const double sc = prismatic ? 1.0 : kRadToDeg;
    const char* unit = v.kind == "position" ? (prismatic ? "m" : "deg")
                       : v.kind == "velocity" ? (prismatic ? "m/s" : "deg/s")
                                              : (prismatic ? "N" : "N m");
    const double f = v.kind == "effort" ? 1.0 : sc;
    add("joint '" + v.joint_name + "' " + v.kind + " limit " + formatNumber(v.limit * f, 6) + " " + unit +
        " exceeded from t = " + formatNumber(v.first_time, 6) + " s (worst " + formatNumber(v.worst * f, 6) + " " +
        unit + ")");
  }
}

PhaseReport PhaseMetrics::finish(const Sample& last, const PlanarTerms& terms, LawWorkspace& ws, double stall_rel_tol,
                                 double drift_tolerance) {
  rep_.t_end = last.t;
  finishGoal(last, terms, ws, stall_rel_tol);
  finishConstraints(drift_tolerance);
  return rep_;
}

}  // namespace rnsim::sim
