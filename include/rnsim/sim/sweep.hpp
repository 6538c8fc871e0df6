/// @file
/// Accessible-area sweeps: many (start, target, law) PTP cases simulated independently,
/// in parallel, with a deterministic result whatever the thread count. Tests the
/// paper's claim for eq. (10) at scale (docs/sweeps.md).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "rnsim/control/registry.hpp"
#include "rnsim/sim/simulator.hpp"

namespace rnsim {

/// One PTP law of a sweep: a registered controller with an end-effector goal in frame
/// {A} and its parameters (the target is set per case).
struct SweepLaw {
  std::string kind = "split_ptp";  ///< registry name, e.g. "split_ptp" (eq. 8), "far_transpose" (eq. 6)
  ControllerParams params;         ///< its keys; unset keys take the registry's defaults
};

/// The SimOptions of one case of law @p sl (both backends' runCase; @p Spec is either
/// backend's SweepSpec): the spec's, ended at the first sample within the tolerance or, with
/// stall_stop_window, once StallWatch calls it stalled after the law's ramp_time; lean
/// samples (a sweep row needs no torques, momenta, energy or frames).
template <typename Spec>
auto sweepCaseOptions(const Spec& spec, const SweepLaw& sl) {
  auto opt = spec.options;
  opt.stop_error = spec.tolerance;
  opt.stall_stop_window = spec.stall_stop_window;
  opt.stall_stop_after = sl.params.spec && sl.params.spec->param("ramp_time") ? sl.params.number("ramp_time") : 0;
  opt.lean_samples = true;
  return opt;
}

/// The phase law for @p law driving to @p target on @p model (planar: D = 2, or
/// spatial::Model: D = 3) from the start posture @p theta0 (where `attitude_joints: auto`
/// chooses; empty: unknown), through the registry's factory of that backend. ParamError
/// or ControlError if it cannot start there.
template <int D, typename AnyModel>
std::shared_ptr<const RateLawTpl<D>> makePtpLaw(const SweepLaw& law, const EndEffectorTargetTpl<D>& target,
                                                const AnyModel& model, const Eigen::VectorXd& theta0 = Eigen::VectorXd());

/// Where a target lies: planar sweeps relative to the accessible disc of eq. (10)
/// (inside it, between it and the full reach, outside the reach); spatial sweeps, which
/// have no such disc, relative to the full reach only (Inside: within it).
enum class Region { Inside, Between, OutsideReach };
const char* regionName(Region r);

/// Outcome of one case.
enum class Outcome { Reached, Stalled, TimedOut, Failed };
const char* outcomeName(Outcome o);

/// One case: start posture, target in frame {A}, law index.
struct SweepCase {
  long id = 0;
  Eigen::VectorXd theta0;           ///< [rad]
  Eigen::VectorXd target_A = Eigen::VectorXd::Zero(2);  ///< [m], frame {A}: 2 (planar) or 3 (spatial) coordinates
  int law = 0;                      ///< index into SweepSpec::laws
  Region region = Region::Inside;
};

/// Result of one case.
struct CaseResult {
  Outcome outcome = Outcome::Failed;
  double final_error = 0;           ///< [m]
  double time_to_tol = -1;          ///< first time the error fell below the tolerance [s], -1 never
  double max_attitude_deg = 0;      ///< max |phi_b| [deg]
  double min_sigma = 0;             ///< min smallest singular value of the law's Jacobian [m]
  double final_drive = 0;           ///< |J^T dx| at the end (stall measure; 0 when reached) [m^2]
  long steps = 0, rhs_evals = 0;
  Eigen::VectorXd theta_final;      ///< joint angles where the case ended [rad]
  std::string message;              ///< for Failed: the error
};

/// Random targets of region "outside" lie in the shell between the full reach F and
/// kOutsideShell F around joint 1; region "any" in the disc of that radius.
constexpr double kOutsideShell = 1.2;
/// kOutsideShell^2 as written in the sweep files' results (the double nearest 1.44, which
/// 1.2 * 1.2 is not: keeping this literal keeps the shipped sweeps' targets bit-identical).
constexpr double kOutsideShellSquared = 1.44;

/// A sweep's default settings: kinematic mode, BDF (converged PTP cases are mildly
/// stiff) at rtol 1e-10, atol 1e-12, samples every 0.1 s.
inline SimOptions defaultSweepOptions() {
  SimOptions o;
  o.mode = SimMode::Kinematic;
  o.integrator.method = Method::Bdf;
  o.integrator.rtol = 1e-10;
  o.integrator.atol = 1e-12;
  o.output_dt = 0.1;
  return o;
}

/// Everything a sweep needs besides its cases.
struct SweepSpec {
  std::string name;
  Model model;
  std::vector<SweepLaw> laws;
  SimOptions options = defaultSweepOptions();  ///< mode, integrator; output_dt samples time_to_tol
  double time_limit = 60;           ///< [s]
  double tolerance = 1e-3;          ///< success: final error below this [m]
  double r_ex = 0, reach = 0;       ///< accessible radius and full reach [m] (filled by the parser)
  /// SimOptions::stall_stop_window of every case [s] (0: each case runs to its time
  /// limit unless it reaches); the wait before it is the law's ramp_time.
  double stall_stop_window = 0;
};

/// Region of a target in frame {A} for the spec's R_ex and reach.
Region classifyTarget(const SweepSpec& spec, const Eigen::Vector2d& target_A);

/// Simulates one case (thread-safe: builds its own simulator).
CaseResult runCase(const SweepSpec& spec, const SweepCase& c);

/// Simulates one case (must be thread-safe): runCase of a planar spec, spatial::runCase
/// of a spatial one (rnsim/sim/spatial_sweep.hpp).
using CaseRunner = std::function<CaseResult(const SweepCase& c)>;

/// Progress callback: cases done, total.
using SweepProgress = std::function<void(long done, long total)>;
/// Source of cases for runSweep: fills the next case, false after the last.
using SweepSource = std::function<bool(SweepCase& c)>;
/// Sink of results for runSweep: called in case order, from the calling thread.
using SweepSink = std::function<void(const SweepCase& c, const CaseResult& r)>;

/// Results a sweep holds at most per thread while an earlier case is still running (the
/// reorder window): memory stays O(threads) however many cases the sweep has.
constexpr long kSweepWindowPerThread = 64;

/// Runs the cases @p next yields on @p threads threads (>= 1) and hands each result to
/// @p sink in the order the cases came, whatever the scheduling (so the output does not
/// depend on the thread count). @p progress is called from the calling thread at least
/// every 200 ms with @p total as the expected number of cases. Cases are taken from
/// @p next one at a time as threads free up; an exception from @p next or @p sink stops
/// the sweep and is rethrown here. Returns the number of cases run.
long runSweep(const CaseRunner& run, const SweepSource& next, const SweepSink& sink, int threads, long total,
              const SweepProgress& progress = {});
/// As above with runCase(@p spec, case).
long runSweep(const SweepSpec& spec, const SweepSource& next, const SweepSink& sink, int threads, long total,
              const SweepProgress& progress = {});

/// As above for a list of cases held in memory: results[i] belongs to cases[i].
std::vector<CaseResult> runSweep(const CaseRunner& run, const std::vector<SweepCase>& cases, int threads,
                                 const SweepProgress& progress = {});
std::vector<CaseResult> runSweep(const SweepSpec& spec, const std::vector<SweepCase>& cases, int threads,
                                 const SweepProgress& progress = {});

/// The summary row of one (law, region) group.
struct SweepSummaryRow {
  std::string law;
  Region region;
  long cases = 0, reached = 0, stalled = 0, timed_out = 0, failed = 0;
  double median_time = -1;          ///< median time_to_tol over reached cases [s]
  double worst_attitude_deg = 0;
};

/// What the summary needs of one case (also recoverable from a sweep CSV row, so that
/// merged shards summarize exactly like one run).
struct SweepRecord {
  long id = 0;
  std::string law;
  Region region = Region::Inside;
  Outcome outcome = Outcome::Failed;
  double time_to_tol = -1;
  double max_attitude_deg = 0;
};

/// The summary of a sweep, accumulated record by record in memory independent of the
/// number of cases: counts per (law, region) and a histogram of the reached cases'
/// time_to_tol (whose values are sample times, so the exact median needs at most
/// time_limit / sample_dt bins).
class SweepSummary {
 public:
  /// @p law_order: laws listed first in the rows (others follow in order of appearance).
  explicit SweepSummary(std::vector<std::string> law_order = {}) : laws_(std::move(law_order)) {}
  void add(const SweepRecord& r);
  /// Rows per law (in order of first appearance) and region (inside, between, outside).
  std::vector<SweepSummaryRow> rows() const;

 private:
  struct Group {
    SweepSummaryRow row;
    std::map<double, long> times;  // time_to_tol -> reached cases
  };
  std::vector<std::string> laws_;
  std::map<std::pair<size_t, int>, Group> groups_;
};

/// Groups records per law (in order of first appearance of @p law_names) and region.
std::vector<SweepSummaryRow> summarize(const std::vector<std::string>& law_names,
                                       const std::vector<SweepRecord>& records);

/// Fixed-width text table of the summary.
std::string formatSummary(const std::vector<SweepSummaryRow>& rows);

}  // namespace rnsim
