// Accessible-area sweeps: parallel, deterministic PTP case runs and their summary.
#include "rnsim/sim/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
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

std::shared_ptr<const RateLaw> makePtpLaw(const SweepLaw& sl, const EndEffectorTarget& target, const Model& model) {
  const ControllerSpec& spec = controller(sl.kind);
  if (spec.goal != GoalKind::EndEffector)
    throw ControlError("sweep law '" + sl.kind + "': a sweep needs a controller with an end-effector goal");
  ControllerParams p = sl.params;
  p.spec = &spec;
  p.target = target;
  return spec.make(p, model).law;
}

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
  const EndEffectorTarget target{EndEffectorTarget::Frame::A, c.target_A};
  ph[0].goal.target = target;
  ph[0].law = makePtpLaw(sl, target, spec.model);
  SimOptions opt = spec.options;
  opt.stop_error = spec.tolerance;  // a reached case ends at the first sample within tolerance
  try {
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
    out.outcome = p.goal_met ? Outcome::Reached : p.stalled ? Outcome::Stalled : Outcome::TimedOut;
  } catch (const Error& e) {
    out.outcome = Outcome::Failed;
    out.message = e.what();
  }
  return out;
}

std::vector<CaseResult> runSweep(const SweepSpec& spec, const std::vector<SweepCase>& cases, int threads,
                                 const SweepProgress& progress) {
  std::vector<CaseResult> results(cases.size());
  const long total = static_cast<long>(cases.size());
  std::atomic<long> next{0}, done{0};
  std::mutex m;
  std::condition_variable cv;
  auto worker = [&] {
    for (long i; (i = next.fetch_add(1)) < total;) {
      results[static_cast<size_t>(i)] = runCase(spec, cases[static_cast<size_t>(i)]);
      if (done.fetch_add(1) + 1 == total) {
        std::lock_guard<std::mutex> lock(m);
        cv.notify_all();
      }
    }
  };
  const int nt = std::max(1, std::min<int>(threads, static_cast<int>(std::max<long>(1, total))));
  std::vector<std::thread> pool;
  for (int t = 0; t < nt; ++t) pool.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lock(m);
    while (done.load() < total) {
      cv.wait_for(lock, std::chrono::milliseconds(200));
      if (progress) progress(done.load(), total);
    }
  }
  for (auto& t : pool) t.join();
  if (progress) progress(total, total);
  return results;
}

std::vector<SweepSummaryRow> summarize(const std::vector<std::string>& law_names,
                                       const std::vector<SweepRecord>& records) {
  std::vector<SweepSummaryRow> rows;
  for (const std::string& law : law_names)
    for (Region r : {Region::Inside, Region::Between, Region::OutsideReach}) {
      SweepSummaryRow row;
      row.law = law;
      row.region = r;
      std::vector<double> times;
      for (const SweepRecord& c : records) {
        if (c.law != law || c.region != r) continue;
        ++row.cases;
        switch (c.outcome) {
          case Outcome::Reached: ++row.reached; times.push_back(c.time_to_tol); break;
          case Outcome::Stalled: ++row.stalled; break;
          case Outcome::TimedOut: ++row.timed_out; break;
          default: ++row.failed;
        }
        row.worst_attitude_deg = std::max(row.worst_attitude_deg, c.max_attitude_deg);
      }
      if (!times.empty()) {
        std::sort(times.begin(), times.end());
        const size_t h = times.size() / 2;
        row.median_time = times.size() % 2 ? times[h] : 0.5 * (times[h - 1] + times[h]);
      }
      if (row.cases) rows.push_back(row);
    }
  return rows;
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
