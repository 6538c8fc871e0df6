/// @file
/// Early end of a point-to-point phase that has stalled (sweeps: `stall_stop_window`).
///
/// The transposed-Jacobian laws (6) and (8) drive the error dx down at the rate
/// d/dt (|dx|^2 / 2) = -k |J^T dx|^2 (k the law's gain, J its task Jacobian), so a case
/// whose drive ratio rho = |J^T dx| / (sigma(J) |dx|) (sigma(J) = sqrt(trace J J^T); driveRatio) is
/// small sits near an equilibrium short of its target; the end-of-phase test isStalled()
/// classifies exactly that (rho <= stall_rel_tol with |dx| > tolerance). A case that will be
/// classified stalled at its time limit spends most of its run there. StallWatch declares
/// the phase stalled at the first sample where, over the last `window` seconds (after the
/// law's ramp):
///   1. every sample met the end-of-phase stall test (rho <= rel_tol, |dx| > tolerance),
///   2. rho has not grown (rho now <= rho a window ago): the posture is not leaving the
///      stall set, and
///   3. the last window's progress, extrapolated linearly to the time limit, closes less
///      than 10 % of the remaining gap |dx| - tolerance (near a stable equilibrium the
///      progress rate only falls, so the extrapolation bounds the rest of the run).
/// It is a rule, not a proof: a trajectory can creep along a stall set and leave it later.
/// docs/sweeps.md lists the cases whose outcome differs from a full run on the shipped sweeps.
#pragma once

#include <cmath>
#include <vector>

namespace rnsim {

class StallWatch {
 public:
  /// @p window [s] (<= 0: never stops), @p after [s] phase time before which it never
  /// stops (the law's ramp), @p time_limit [s] of the phase, @p tolerance [m] of the goal,
  /// @p rel_tol the stall test's relative tolerance, @p dt the sample period [s].
  StallWatch(double window, double after, double time_limit, double tolerance, double rel_tol, double dt)
      : window_(window), after_(after), limit_(time_limit), tol_(tolerance), rel_tol_(rel_tol) {
    if (window_ > 0) hist_.resize(static_cast<size_t>(std::lround(window_ / dt)) + 1);
  }

  /// One sample at phase time @p tp with error @p error [m] and drive ratio @p rho (NaN:
  /// none); true if the phase is to end here as stalled.
  bool update(double tp, double error, double rho) {
    if (hist_.empty()) return false;
    const bool stalled_now = std::isfinite(rho) && error > tol_ && rho <= rel_tol_;
    if (!stalled_now) {
      run_ = 0;
      return false;
    }
    hist_[head_] = {tp, error, rho};
    head_ = (head_ + 1) % hist_.size();
    if (++run_ < hist_.size() || tp < after_ + window_) return false;
    const Entry& old = hist_[head_];  // the oldest of the window
    if (rho > old.rho) return false;
    const double progress = (old.error - error) * (limit_ - tp) / (tp - old.t);
    return progress < 0.1 * (error - tol_);
  }

 private:
  struct Entry {
    double t = 0, error = 0, rho = 0;
  };
  double window_, after_, limit_, tol_, rel_tol_;
  std::vector<Entry> hist_;  // ring of the last window's samples (all stalled)
  size_t head_ = 0, run_ = 0;  // next slot; consecutive stalled samples
};

}  // namespace rnsim
