// `rnsim sweep SWEEP.yaml` and `rnsim sweep-merge`: accessible-area sweeps.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "rnsim/io/output.hpp"
#include "rnsim/io/sweep.hpp"

namespace rnsim_cli {

namespace {

struct SweepOptions {
  std::string sweep, csv, summary, shard;
  int jobs = 0;
  bool quiet = false;
};

struct MergeOptions {
  std::vector<std::string> shards;
  std::string csv, summary, sweep;
};

// Progress on stderr (from the first 200 ms): a redrawn bar on a terminal, else a line per 10 %.
class Progress {
 public:
  explicit Progress(bool quiet) : tty_(!quiet && ::isatty(2)), quiet_(quiet), t0_(std::chrono::steady_clock::now()) {}
  void operator()(long done, long total) {
    if (quiet_ || total == 0) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double rate = el > 0 ? done / el : 0;
    const double eta = rate > 0 ? (total - done) / rate : 0;
    if (tty_) {
      const int w = 30, fill = static_cast<int>(w * done / total);
      std::fprintf(stderr, "\r[%s%s] %ld/%ld cases, %.0f cases/s, ETA %.0f s ", std::string(fill, '#').c_str(),
                   std::string(w - fill, ' ').c_str(), done, total, rate, eta);
      if (done == total) std::fputc('\n', stderr);
    } else {  // a line at the start, at each 10 % and at least every 30 s
      const int decile = static_cast<int>(10 * done / total);
      if (last_line_ < 0 || decile > last_ || el - last_line_ >= 30) {
        last_ = decile;
        last_line_ = el;
        std::fprintf(stderr, "rnsim sweep: %.0f%% (%ld/%ld cases, %.0f cases/s, ETA %.0f s)\n", 100.0 * done / total,
                     done, total, rate, eta);
      }
    }
  }

 private:
  bool tty_, quiet_;
  int last_ = 0;
  double last_line_ = -1;  // [s] since the start
  std::chrono::steady_clock::time_point t0_;
};

void parseShard(const std::string& s, int& k, int& n) {
  const auto slash = s.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    size_t p1 = 0, p2 = 0;
    k = std::stoi(s.substr(0, slash), &p1);
    n = std::stoi(s.substr(slash + 1), &p2);
    if (p1 != slash || p2 != s.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw UsageError("--shard '" + s + "': expected K/N, e.g. 2/8");
  }
  if (n < 1 || k < 1 || k > n) throw UsageError("--shard '" + s + "': need 1 <= K <= N");
}


// rnsim sweep: cases streamed through the thread pool into the CSV, summary at the end.
int runSweepCommand(const SweepOptions& o) {
  const rnsim::SweepPlan plan = rnsim::loadSweep(o.sweep);
  for (const std::string& w : plan.warnings) std::cerr << "rnsim: warning: " << w << "\n";
  rnsim::Shard shard;
  if (!o.shard.empty()) parseShard(o.shard, shard.k, shard.n);
  std::string csv_path = o.csv;
  if (csv_path.empty()) {
    std::filesystem::path p(o.sweep);
    p.replace_extension(shard.n > 1 ? ".shard-" + std::to_string(shard.k) + "-of-" + std::to_string(shard.n) + ".csv"
                                    : ".csv");
    csv_path = p.string();
  }
  rnsim::protectInput(o.sweep);
  rnsim::protectInput(plan.urdf_path);
  rnsim::AtomicFile out(csv_path);  // both outputs checked and opened before any case runs
  std::unique_ptr<rnsim::AtomicFile> summary;
  if (!o.summary.empty()) summary = std::make_unique<rnsim::AtomicFile>(o.summary);
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const long total = shard.caseCount(plan.caseCount());
  Progress progress(o.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  rnsim::SweepCaseStream cases(plan, shard);
  rnsim::SweepSummary sums(plan.lawNames());
  out.write(rnsim::sweepCsvHeader(plan) + "\n");
  const long ran = rnsim::runSweep(
      plan.runner(), [&](rnsim::SweepCase& c) { return cases.next(c); },
      [&](const rnsim::SweepCase& c, const rnsim::CaseResult& r) {  // in case order, on this thread
        out.write(rnsim::sweepCsvRow(plan, c, r, shard) + "\n");
        sums.add(rnsim::sweepRecord(plan, c, r));
      },
      jobs, total, [&](long d, long t) { progress(d, t); });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string table = rnsim::formatSummary(sums.rows()) + rnsim::sweepSettingsLine(plan);
  if (summary) summary->write(table);
  out.commit();
  if (summary) summary->commit();
  if (!o.quiet) {
    std::printf("sweep '%s': %ld of %ld cases%s, %d threads, %.2f s (%.0f cases/s)\n", plan.spec.name.c_str(), ran,
                plan.caseCount(), shard.n > 1 ? (" (shard " + o.shard + ")").c_str() : "", jobs, wall,
                ran / std::max(wall, 1e-9));
    std::fputs(table.c_str(), stdout);
    std::printf("csv: %s\n", csv_path.c_str());
  }
  return kOk;
}

// rnsim sweep-merge: shards read row by row into one CSV and summary.
int runMergeCommand(const MergeOptions& o) {
  long total = 0;
  std::string fingerprint;
  std::string settings = "settings: not recorded (sweep-merge without --sweep)\n";
  if (!o.sweep.empty()) {
    rnsim::protectInput(o.sweep);
    const rnsim::SweepPlan sp = rnsim::loadSweep(o.sweep);
    total = sp.caseCount();
    fingerprint = sp.fingerprint;
    settings = rnsim::sweepSettingsLine(sp);
  }
  for (const std::string& s : o.shards) rnsim::protectInput(s);
  rnsim::AtomicFile out(o.csv);
  std::unique_ptr<rnsim::AtomicFile> summary;
  if (!o.summary.empty()) summary = std::make_unique<rnsim::AtomicFile>(o.summary);
  rnsim::SweepCsvMerge merge(o.shards, total, fingerprint);
  rnsim::SweepSummary sums;
  out.write(merge.header() + "\n");
  long rows = 0;
  std::string line;
  for (rnsim::SweepRecord rec; merge.next(line, rec); ++rows) {
    out.write(line + "\n");
    sums.add(rec);
  }
  const std::string table = rnsim::formatSummary(sums.rows()) + settings;
  if (summary) summary->write(table);
  out.commit();
  if (summary) summary->commit();
  std::printf("merged %zu shards, %ld cases\n", o.shards.size(), rows);
  std::fputs(table.c_str(), stdout);
  std::printf("csv: %s\n", o.csv.c_str());
  return kOk;
}

}  // namespace

void setupSweep(CLI::App& app, std::function<int()>& action) {
  auto opt = std::make_shared<SweepOptions>();
  CLI::App* c = app.add_subcommand("sweep", "Run an accessible-area sweep: many PTP cases, in parallel (docs/sweeps.md)");
  c->add_option("sweep", opt->sweep, "Sweep file (YAML)")->required();
  c->add_option("-j,--jobs", opt->jobs, "Threads (default: all cores)")->check(CLI::PositiveNumber);
  c->add_option("-o,--output", opt->csv, "Case CSV (default: next to the sweep file, SWEEP.csv or SWEEP.shard-K-of-N.csv)");
  c->add_option("--shard", opt->shard, "Run only shard K of N (K/N): cases with id % N == K-1");
  c->add_option("--summary", opt->summary, "Also write the summary table to this file");
  c->add_flag("-q,--quiet", opt->quiet, "No progress, no table");
  c->callback([&action, opt] {
    action = [opt] { return runSweepCommand(*opt); };
  });

  auto mo = std::make_shared<MergeOptions>();
  CLI::App* m = app.add_subcommand("sweep-merge", "Join sweep shard CSVs into the CSV and summary of one run");
  m->add_option("shards", mo->shards, "Shard CSVs (from rnsim sweep --shard K/N)")->required();
  m->add_option("-o,--output", mo->csv, "Merged CSV")->required();
  m->add_option("--sweep", mo->sweep, "The sweep file: also check that no case is missing");
  m->add_option("--summary", mo->summary, "Also write the summary table to this file");
  m->callback([&action, mo] {
    action = [mo] { return runMergeCommand(*mo); };
  });
}

}  // namespace rnsim_cli
