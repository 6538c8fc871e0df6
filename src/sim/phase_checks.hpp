// Internal (src/sim): what both phase runners (src/planar/simulator.cpp with
// src/planar/metrics.cpp, src/spatial/simulator.cpp) do the same way over either backend's
// Model (jointLimits, jointName, bodies[dof_body[k]].joint): the joint-limit and
// task-constraint checks, the early end of a phase (PhaseStop), the phase loop's error
// prefixes (runPhases).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rnsim/errors.hpp"
#include "rnsim/io/format.hpp"
#include "rnsim/joint.hpp"
#include "rnsim/sim/report.hpp"
#include "rnsim/sim/stall_watch.hpp"

namespace rnsim::sim {

/// Checks a phase's samples against the model's joint limits (position, velocity, effort):
/// one LimitViolation per joint and kind, with the first time and the worst value.
template <typename ModelT>
class JointLimitWatch {
 public:
  explicit JointLimitWatch(const ModelT& model) : model_(model) {
    for (int k = 0; k < model.nj(); ++k) any_ = any_ || model.jointLimits(k).any();
  }
  /// One sample at time @p t (a NaN value, e.g. lean samples' torques, is never beyond).
  void record(double t, const Eigen::VectorXd& theta, const Eigen::VectorXd& dtheta, const Eigen::VectorXd& tau,
              std::vector<LimitViolation>& out) const {
    for (int k = 0; any_ && k < model_.nj(); ++k) {
      const JointLimits& l = model_.jointLimits(k);
      if (theta(k) < l.lower) note(out, k, "position", theta(k), l.lower, t);
      if (theta(k) > l.upper) note(out, k, "position", theta(k), l.upper, t);
      if (std::abs(dtheta(k)) > l.velocity) note(out, k, "velocity", dtheta(k), l.velocity, t);
      if (std::abs(tau(k)) > l.effort) note(out, k, "effort", tau(k), l.effort, t);
    }
  }
  /// The report's line for @p v, in plan units (deg, deg/s, N m; m, m/s, N).
  std::string message(const LimitViolation& v) const {
    const bool prismatic = model_.bodies[model_.dof_body[v.joint]].joint == JointType::Prismatic;
    const char* unit = v.kind == "position" ? (prismatic ? "m" : "deg")
                       : v.kind == "velocity" ? (prismatic ? "m/s" : "deg/s")
                                              : (prismatic ? "N" : "N m");
    const double f = v.kind == "effort" || prismatic ? 1.0 : 180.0 / M_PI;
    return "joint '" + v.joint_name + "' " + v.kind + " limit " + formatNumber(v.limit * f, 6) + " " + unit +
           " exceeded from t = " + formatNumber(v.first_time, 6) + " s (worst " + formatNumber(v.worst * f, 6) + " " +
           unit + ")";
  }

 private:
  void note(std::vector<LimitViolation>& out, int joint, const char* what, double value, double bound, double t) const {
    for (LimitViolation& v : out)
      if (v.joint == joint && v.kind == what) {
        if (std::abs(value) - std::abs(v.limit) > std::abs(v.worst) - std::abs(v.limit)) {
          v.worst = value;
          v.limit = bound;
        }
        return;
      }
    out.push_back({joint, model_.jointName(joint), what, t, value, bound});
  }
  const ModelT& model_;
  bool any_ = false;  // any joint limit to check (none: record() does nothing)
};

/// The end-of-phase checks both backends make, into @p rep (a PhaseChecks): the task
/// constraints @p c against the phase's largest attitude error (rep.max_attitude_deg) and
/// wheel torque @p peak_wheel_torque [N m]; the momentum drift @p drift [N m s] against
/// @p drift_tolerance of @p scale [N m s]; every joint limit exceeded (@p limits).
template <typename ModelT>
void finishChecks(PhaseChecks& rep, const TaskConstraints& c, double peak_wheel_torque, double drift, double scale,
                  double drift_tolerance, const JointLimitWatch<ModelT>& limits) {
  if (rep.max_attitude_deg > c.max_attitude_deg)
    rep.violate("max |base attitude| " + formatNumber(rep.max_attitude_deg, 6) + " deg > " +
                formatNumber(c.max_attitude_deg, 6) + " deg");
  if (peak_wheel_torque > c.max_wheel_torque + 1e-12)
    rep.violate("peak |tau_RW| " + formatNumber(peak_wheel_torque, 6) + " N m > " + formatNumber(c.max_wheel_torque, 6) +
                " N m");
  if (drift > drift_tolerance * scale + 1e-9)
    rep.violate("angular momentum drift " + formatNumber(drift, 3) + " N m s > " + formatNumber(drift_tolerance, 3) +
                " of the momentum scale " + formatNumber(scale, 3) +
                " N m s: the integration is inaccurate (tighten integrator.rtol)");
  for (const LimitViolation& v : rep.limit_violations) rep.violate(limits.message(v));
}

/// When a phase ends before its duration, from one sample's end-effector error @p error [m]
/// (NaN: no target) and drive ratio @p rho: below @p stop_error (> 0; sweeps stop a
/// converged case there), or stalled (StallWatch, when @p stall_window > 0 and the phase's
/// law has a target: @p watch).
class PhaseStop {
 public:
  PhaseStop(double stop_error, bool watch, double stall_window, double stall_after, double duration, double tolerance,
            double stall_rel_tol, double dt)
      : stop_error_(stop_error), stall_(watch ? stall_window : 0, stall_after, duration, tolerance, stall_rel_tol, dt) {}
  /// True if the phase ends at this sample (phase time @p tp [s]).
  bool update(double tp, double error, double rho) {
    if (stop_error_ > 0 && error < stop_error_) return true;
    stopped_stalled = stall_.update(tp, error, rho);
    return stopped_stalled;
  }
  bool stopped_stalled = false;  ///< the last update ended the phase as stalled

 private:
  double stop_error_;
  StallWatch stall_;
};

/// Runs phases 0 .. count - 1 by @p run_one(i) (which advances @p t), prefixing a
/// ControlError, IntegrationError or ModelError with "phase 'NAME' at t = T s: " (@p name_of(i)).
template <typename NameOf, typename RunOne>
void runPhases(size_t count, NameOf&& name_of, const double& t, RunOne&& run_one) {
  for (size_t i = 0; i < count; ++i) {
    const auto where = [&] { return "phase '" + std::string(name_of(i)) + "' at t = " + formatNumber(t, 6) + " s: "; };
    try {
      run_one(i);
    } catch (const ControlError& e) {
      throw ControlError(where() + e.what());
    } catch (const IntegrationError& e) {
      throw IntegrationError(where() + e.what());
    } catch (const ModelError& e) {
      throw ModelError(where() + e.what());
    }
  }
}

}  // namespace rnsim::sim
