// Accessible-area sweeps: parallel, deterministic PTP case runs and their summary.
#include "rnsim/sim/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

namespace rnsim {

const char* regionName(Region r) {
  switch (r) {
    case Region::Inside: return "inside";
    case Region::Between: return "between";
    default: return "outside";
  }
}

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::Reached: return "reached";
    case Outcome::Stalled: return "stalled";
    case Outcome::TimedOut: return "timeout";
    default: return "failed";
  }
}

template <int D, typename AnyModel>
std::shared_ptr<const RateLawTpl<D>> makePtpLaw(const SweepLaw& sl, const EndEffectorTargetTpl<D>& target,
                                                const AnyModel& model, const Eigen::VectorXd& theta0) {
  const ControllerSpec& spec = controller(sl.kind);
  if (spec.goal != GoalKind::EndEffector)
    throw ControlError("sweep law '" + sl.kind + "': a sweep needs a controller with an end-effector goal");
  ControllerParams p = sl.params;
  p.spec = &spec;
  p.target = target;
  p.theta_start = theta0;
  if constexpr (D == 2)
    return spec.make(p, model).law;
  else
    return spec.make_spatial(p, model).law;
}

template std::shared_ptr<const RateLawTpl<2>> makePtpLaw<2, Model>(const SweepLaw&, const EndEffectorTargetTpl<2>&,
                                                                    const Model&, const Eigen::VectorXd&);
template std::shared_ptr<const RateLawTpl<3>> makePtpLaw<3, spatial::Model>(const SweepLaw&,
                                                                             const EndEffectorTargetTpl<3>&,
                                                                             const spatial::Model&,
                                                                             const Eigen::VectorXd&);

Region classifyTarget(const SweepSpec& spec, const Eigen::Vector2d& t) {
  const double r = t.norm();
  if (r < spec.r_ex) return Region::Inside;
  if (r < spec.reach) return Region::Between;
  return Region::OutsideReach;
}

CaseResult runCase(const SweepSpec& spec, const SweepCase& c) {
  CaseResult out;
  const SweepLaw& sl = spec.laws.at(static_cast<size_t>(c.law));
  std::vector<Phase> ph(1);
  ph[0].name = sl.kind;
  ph[0].duration = spec.time_limit;
  ph[0].goal.kind = PhaseGoal::Kind::EndEffector;
  ph[0].goal.tolerance = spec.tolerance;
  const EndEffectorTarget target{EndEffectorTarget::Frame::A, Eigen::Vector2d(c.target_A.head<2>())};
  ph[0].goal.target = target;
  const SimOptions opt = sweepCaseOptions(spec, sl);
  try {
    ph[0].law = makePtpLaw(sl, target, spec.model, c.theta0);  // a law that cannot start here: the case fails
    Simulator sim(spec.model, opt);
    bool first = true;
    const SimResult res = sim.run(c.theta0, Eigen::VectorXd::Zero(c.theta0.size()), ph, [&](const Sample& s) {
      out.max_attitude_deg = std::max(out.max_attitude_deg, std::abs(s.phi_b) * 180 / M_PI);
      out.min_sigma = first ? s.sigma_min : std::min(out.min_sigma, s.sigma_min);
      first = false;
      if (out.time_to_tol < 0 && s.ee_error < spec.tolerance) out.time_to_tol = s.t;
      out.theta_final = s.theta;
    });
    const PhaseReport& p = res.phases[0];
    out.final_error = p.final_error;
    out.steps = p.steps;
    out.rhs_evals = p.rhs_evals;
    out.final_drive = p.final_drive;
    out.outcome = p.goal_met ? Outcome::Reached : p.stalled ? Outcome::Stalled : Outcome::TimedOut;
  } catch (const Error& e) {
    out.outcome = Outcome::Failed;
    out.message = e.what();
  }
  return out;
}

namespace {

// The state runSweep's workers and its calling thread share (all under `m`).
struct SweepQueue {
  std::mutex m;
  std::condition_variable cv;
  long taken = 0, written = 0, window = 0;  // cases handed out, results passed to the sink
  bool source_done = false, stop = false;
  std::exception_ptr error;
  std::map<long, std::pair<SweepCase, CaseResult>> ready;  // finished, waiting for earlier ones
};

void sweepWorker(const CaseRunner& run, const SweepSource& next, SweepQueue& q) {
  for (;;) {
    SweepCase c;
    long seq;
    {
      std::unique_lock<std::mutex> lock(q.m);
      q.cv.wait(lock, [&] { return q.stop || q.source_done || q.taken - q.written < q.window; });
      if (q.stop || q.source_done) return;
      try {
        if (!next(c)) {
          q.source_done = true;
          q.cv.notify_all();
          return;
        }
      } catch (...) {
        q.error = std::current_exception();
        q.stop = true;
        q.cv.notify_all();
        return;
      }
      seq = q.taken++;
    }
    CaseResult r = run(c);
    std::lock_guard<std::mutex> lock(q.m);
    q.ready.emplace(seq, std::make_pair(std::move(c), std::move(r)));
    q.cv.notify_all();
  }
}

}  // namespace

long runSweep(const SweepSpec& spec, const SweepSource& next, const SweepSink& sink, int threads, long total,
              const SweepProgress& progress) {
  return runSweep([&spec](const SweepCase& c) { return runCase(spec, c); }, next, sink, threads, total, progress);
}

long runSweep(const CaseRunner& run, const SweepSource& next, const SweepSink& sink, int threads, long total,
              const SweepProgress& progress) {
  SweepQueue q;
  const int nt = std::max(1, threads);
  q.window = kSweepWindowPerThread * nt;
  std::vector<std::thread> pool;
  for (int t = 0; t < nt; ++t) pool.emplace_back(sweepWorker, std::cref(run), std::cref(next), std::ref(q));
  std::unique_lock<std::mutex> lock(q.m);
  auto finished = [&] { return q.stop || (q.source_done && q.written == q.taken); };
  auto last = std::chrono::steady_clock::now();
  while (!finished()) {
    if (progress && std::chrono::steady_clock::now() - last >= std::chrono::milliseconds(200)) {
      last = std::chrono::steady_clock::now();
      const long done = q.written;
      lock.unlock();
      progress(done, total);
      lock.lock();
    }
    auto it = q.ready.find(q.written);
    if (it == q.ready.end()) {
      q.cv.wait_for(lock, std::chrono::milliseconds(200));
      continue;
    }
    auto item = std::move(it->second);
    q.ready.erase(it);
    lock.unlock();
    try {
      sink(item.first, item.second);
    } catch (...) {
      lock.lock();
      q.error = std::current_exception();
      q.stop = true;
      break;
    }
    lock.lock();
    ++q.written;
    q.cv.notify_all();
  }
  q.stop = true;
  q.cv.notify_all();
  lock.unlock();
  for (auto& t : pool) t.join();
  if (q.error) std::rethrow_exception(q.error);
  if (progress) progress(q.written, total);
  return q.written;
}

std::vector<CaseResult> runSweep(const SweepSpec& spec, const std::vector<SweepCase>& cases, int threads,
                                 const SweepProgress& progress) {
  return runSweep([&spec](const SweepCase& c) { return runCase(spec, c); }, cases, threads, progress);
}

std::vector<CaseResult> runSweep(const CaseRunner& run, const std::vector<SweepCase>& cases, int threads,
                                 const SweepProgress& progress) {
  std::vector<CaseResult> results;
  results.reserve(cases.size());
  size_t i = 0;
  runSweep(
      run, [&](SweepCase& c) { return i < cases.size() ? (c = cases[i++], true) : false; },
      [&](const SweepCase&, const CaseResult& r) { results.push_back(r); }, threads, static_cast<long>(cases.size()),
      progress);
  return results;
}

void SweepSummary::add(const SweepRecord& c) {
  size_t law = std::find(laws_.begin(), laws_.end(), c.law) - laws_.begin();
  if (law == laws_.size()) laws_.push_back(c.law);
  Group& g = groups_[{law, static_cast<int>(c.region)}];
  SweepSummaryRow& row = g.row;
  ++row.cases;
  switch (c.outcome) {
    case Outcome::Reached: ++row.reached; ++g.times[c.time_to_tol]; break;
    case Outcome::Stalled: ++row.stalled; break;
    case Outcome::TimedOut: ++row.timed_out; break;
    default: ++row.failed;
  }
  row.worst_attitude_deg = std::max(row.worst_attitude_deg, c.max_attitude_deg);
}

namespace {
// The k-th smallest (0-based) of the values a histogram counts.
double histogramValue(const std::map<double, long>& h, long k) {
  for (const auto& [v, n] : h) {
    if (k < n) return v;
    k -= n;
  }
  return h.rbegin()->first;
}
}  // namespace

std::vector<SweepSummaryRow> SweepSummary::rows() const {
  std::vector<SweepSummaryRow> rows;
  for (size_t law = 0; law < laws_.size(); ++law)
    for (Region r : {Region::Inside, Region::Between, Region::OutsideReach}) {
      auto it = groups_.find({law, static_cast<int>(r)});
      if (it == groups_.end()) continue;
      SweepSummaryRow row = it->second.row;
      row.law = laws_[law];
      row.region = r;
      const long n = row.reached, h = n / 2;
      if (n > 0)
        row.median_time = n % 2 ? histogramValue(it->second.times, h)
                                : 0.5 * (histogramValue(it->second.times, h - 1) + histogramValue(it->second.times, h));
      rows.push_back(row);
    }
  return rows;
}

std::vector<SweepSummaryRow> summarize(const std::vector<std::string>& law_names,
                                       const std::vector<SweepRecord>& records) {
  SweepSummary s(law_names);
  for (const SweepRecord& r : records) s.add(r);
  return s.rows();
}

std::string formatSummary(const std::vector<SweepSummaryRow>& rows) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "%-14s %-8s %7s %9s %8s %8s %7s %7s %12s %14s\n", "law", "region", "cases",
                "success", "reached", "stalled", "timeout", "failed", "median t [s]", "worst |phi| [deg]");
  s += line;
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "%-14s %-8s %7ld %8.2f%% %8ld %8ld %7ld %7ld %12.3g %14.3g\n", r.law.c_str(),
                  regionName(r.region), r.cases, 100.0 * r.reached / r.cases, r.reached, r.stalled, r.timed_out,
                  r.failed, r.median_time, r.worst_attitude_deg);
    s += line;
  }
  return s;
}

}  // namespace rnsim
