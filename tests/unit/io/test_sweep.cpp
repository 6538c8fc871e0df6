// Streaming sweeps (reliability issue): lazily generated cases, results in case order
// through a bounded reorder window, strict row-by-row CSV reading.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <sstream>
#include <thread>

#include "rnsim/io/atomic_file.hpp"
#include "rnsim/io/plan.hpp"
#include "rnsim/io/sweep.hpp"

using namespace rnsim;

namespace {

// 3 starts (grid, one joint excluded in part) x (4 grid + 5 random targets) x 2 laws, and
// cases that end within a few samples.
const char* kSweep =
    "model: {urdf: ../paper_3r.urdf}\ntime_limit: 0.2\nsample_dt: 0.1\n"
    "laws: [{controller: split_ptp}, {controller: far_transpose}]\n"
    "starts: {grid: {steps: [5, 1, 1]}, ranges_deg: [[-90, 90], [10, 10], [45, 45]],\n"
    "         exclude: {joint: 1, min_abs_deg: 10, max_abs_deg: 80}}\n"
    "targets: [{grid: {x: [0.2, 0.5, 2], y: [0, 0.3, 2]}}, {random: {count: 5, seed: 9, region: between}}]\n";

SweepPlan smallPlan() { return loadSweepString(kSweep, RNSIM_MODELS_DIR "/sweeps/inline.yaml"); }

}  // namespace

TEST(SweepCases, CountIsKnownBeforeGenerationAndShardsPartitionTheCases) {
  const SweepPlan plan = smallPlan();
  // joint 1 at -90, -45, 0, 45, 90: |45| twice is kept by [10, 80]
  EXPECT_EQ(plan.starts.count, 2);
  EXPECT_EQ(plan.targets.count, 9);
  const std::vector<SweepCase> all = allCases(plan);
  ASSERT_EQ(static_cast<long>(all.size()), plan.caseCount());
  ASSERT_EQ(all.size(), 2u * 9u * 2u);
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].id, static_cast<long>(i));
    EXPECT_EQ(all[i].law, static_cast<int>(i % 2));
    EXPECT_EQ(all[i].target_A, all[(i + 18) % all.size()].target_A);  // the same targets for each start
  }
  EXPECT_NEAR(all[0].theta0(0), -M_PI / 4, 1e-15);
  EXPECT_NEAR(all[18].theta0(0), M_PI / 4, 1e-15);
  for (const Shard sh : {Shard{1, 3}, Shard{2, 3}, Shard{3, 3}, Shard{5, 7}}) {
    SweepCaseStream s(plan, sh);
    long n = 0;
    for (SweepCase c; s.next(c); ++n) {
      ASSERT_EQ(c.id % sh.n, sh.k - 1);
      EXPECT_EQ(c.theta0, all[static_cast<size_t>(c.id)].theta0);
      EXPECT_EQ(c.target_A, all[static_cast<size_t>(c.id)].target_A);
      EXPECT_EQ(c.law, all[static_cast<size_t>(c.id)].law);
    }
    EXPECT_EQ(n, sh.caseCount(plan.caseCount())) << sh.text();
  }
}

TEST(SweepCases, AHugeSweepParsesWithoutGeneratingItsCases) {
  // 10^4 starts x 10^5 targets x 2 laws = 2 x 10^9 cases: counted, not built
  std::string text = kSweep;
  text.replace(text.find("starts:"), std::string::npos,
               "starts: {random: {count: 10000}}\ntargets: {random: {count: 100000}}\n");
  const auto t0 = std::chrono::steady_clock::now();
  const SweepPlan plan = loadSweepString(text, RNSIM_MODELS_DIR "/sweeps/inline.yaml");
  EXPECT_EQ(plan.caseCount(), 2000000000L);
  SweepCaseStream s(plan, Shard{3, 1000});
  SweepCase c;
  ASSERT_TRUE(s.next(c));
  EXPECT_EQ(c.id, 2);
  ASSERT_TRUE(s.next(c));
  EXPECT_EQ(c.id, 1002);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

TEST(SweepCases, AnExclusionThatRejectsEveryStartFailsAtParseTime) {
  std::string text = kSweep;
  text.replace(text.find("starts:"), text.find("targets:") - text.find("starts:"),
               "starts: {random: {count: 3}, ranges_deg: [[0, 1], [0, 0], [0, 0]],\n"
               "         exclude: {joint: 1, min_abs_deg: 90, max_abs_deg: 100}}\n");
  try {
    loadSweepString(text, RNSIM_MODELS_DIR "/sweeps/s.yaml");
    FAIL() << "accepted";
  } catch (const PlanError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:6:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rejects (almost) every random start"), std::string::npos) << e.what();
  }
}

TEST(SweepRun, ResultsComeInCaseOrderWithABoundedWindowWhateverTheSpeedOfTheSink) {
  const SweepPlan plan = smallPlan();
  const std::vector<SweepCase> all = allCases(plan);
  const std::vector<CaseResult> ref = runSweep(plan.spec, all, 1);
  for (int threads : {1, 2, 3}) {
    std::atomic<long> taken{0}, sunk{0};
    long ahead = 0;
    size_t i = 0;
    // a source of 400 cases (the plan's, repeated) and a sink slower than the cases
    runSweep(
        plan.spec,
        [&](SweepCase& c) {
          if (i == 400) return false;
          c = all[i % all.size()];
          c.id = static_cast<long>(i++);
          ahead = std::max(ahead, ++taken - sunk);
          return true;
        },
        [&](const SweepCase& c, const CaseResult& r) {
          ASSERT_EQ(c.id, sunk.load());
          const CaseResult& e = ref[static_cast<size_t>(c.id) % ref.size()];
          EXPECT_EQ(r.outcome, e.outcome);
          EXPECT_EQ(r.final_error, e.final_error);
          EXPECT_EQ(r.steps, e.steps);
          ++sunk;
          std::this_thread::sleep_for(std::chrono::microseconds(300));
        },
        threads, 400);
    EXPECT_EQ(sunk, 400);
    EXPECT_LE(ahead, kSweepWindowPerThread * threads + 1) << threads << " threads";
    EXPECT_GT(ahead, threads) << "the workers never ran ahead of the sink";
  }
}

TEST(SweepRun, AnErrorFromTheSourceOrTheSinkStopsTheSweepAndIsRethrown) {
  const SweepPlan plan = smallPlan();
  SweepCaseStream s(plan);
  long n = 0;
  EXPECT_THROW(runSweep(
                   plan.spec,
                   [&](SweepCase& c) {
                     if (n++ == 5) throw PlanError("source failed");
                     return s.next(c);
                   },
                   [](const SweepCase&, const CaseResult&) {}, 2, plan.caseCount()),
               PlanError);
  SweepCaseStream s2(plan);
  EXPECT_THROW(runSweep(
                   plan.spec, [&](SweepCase& c) { return s2.next(c); },
                   [](const SweepCase& c, const CaseResult&) {
                     if (c.id == 3) throw OutputError("disk full");
                   },
                   2, plan.caseCount()),
               OutputError);
}

TEST(SweepSummary, MedianOfAnEvenNumberOfReachedCasesAveragesTheMiddleTwo) {
  SweepSummary s;
  for (double t : {4.0, 1.0, 3.0, 1.0, 9.0, 2.0}) {
    SweepRecord r;
    r.law = "split_ptp";
    r.outcome = Outcome::Reached;
    r.time_to_tol = t;
    s.add(r);
  }
  const auto rows = s.rows();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].median_time, 2.5);  // 1 1 2 | 3 4 9
  EXPECT_EQ(rows[0].reached, 6);
}

namespace {

// A sweep CSV of the small plan, shard sh, with every case "timeout".
std::string csvText(const SweepPlan& plan, Shard sh) {
  std::string text = sweepCsvHeader(plan) + "\n";
  SweepCaseStream s(plan, sh);
  CaseResult r;
  r.outcome = Outcome::TimedOut;
  for (SweepCase c; s.next(c);) text += sweepCsvRow(plan, c, r, sh) + "\n";
  return text;
}

std::string readError(const std::string& text) {
  std::istringstream in(text);
  try {
    SweepCsvReader r(in, "s.csv");
    std::string line;
    for (SweepRecord rec; r.next(line, rec);) {
    }
  } catch (const PlanError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SweepCsv, RowsAreReadStrictlyWithFileAndLine) {
  const SweepPlan plan = smallPlan();
  const std::string good = csvText(plan, Shard{2, 3});
  EXPECT_EQ(readError(good), "");
  std::istringstream in(good);
  SweepCsvReader r(in, "s.csv");
  std::string line;
  SweepRecord rec;
  ASSERT_TRUE(r.next(line, rec));
  EXPECT_EQ(rec.id, 1);
  EXPECT_EQ(r.shard().text(), "2/3");
  EXPECT_EQ(r.fingerprint(), plan.fingerprint);

  auto lines = [&] {
    std::vector<std::string> v;
    std::istringstream is(good);
    for (std::string l; std::getline(is, l);) v.push_back(l);
    return v;
  }();
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& l : v) s += l + "\n";
    return s;
  };
  std::vector<std::string> swapped = lines;
  std::swap(swapped[1], swapped[2]);
  EXPECT_EQ(readError(join(swapped)), "s.csv:3: case 1 after case 4 (ids must increase)");
  std::vector<std::string> other = lines;
  other[2].replace(other[2].size() - 3, 3, "1/3");
  EXPECT_EQ(readError(join(other)), "s.csv:3: row of another shard (1/3, not 2/3)");
  std::vector<std::string> bad = lines;
  bad[1].replace(bad[1].size() - 3, 3, "4/3");
  EXPECT_EQ(readError(join(bad)), "s.csv:2: column 'shard': expected K/N with 1 <= K <= N, got '4/3'");
  std::vector<std::string> wrong = lines;
  wrong[1] = "0" + wrong[1].substr(1);  // case 0 is in shard 1/3
  EXPECT_EQ(readError(join(wrong)), "s.csv:2: case 0 does not belong to shard 2/3");
  EXPECT_NE(readError(good.substr(0, good.size() - 5)).find(":13: the file ends in the middle of a row"), std::string::npos);
  EXPECT_EQ(readError(lines[0] + "\n" + std::string(2 << 20, '7') + "\n"), "s.csv:2: line longer than 1048576 bytes");
  EXPECT_EQ(readError(std::string(3 << 20, '\0')), "s.csv:1: line longer than 1048576 bytes");
}

// The summary's settings line (issue 15): what ran, and whether it is the reference
// setting (the default integrator, no early stop), for every setting that changes outcomes.
TEST(SweepSummary, TheSettingsLineRecordsTheIntegratorAndTheReferenceSetting) {
  const SweepPlan ref = smallPlan();
  EXPECT_TRUE(isReferenceSetting(ref));
  EXPECT_EQ(sweepSettingsLine(ref),
            "settings: kinematic, bdf rtol 1e-10 atol 1e-12 max_num_steps 500000, tolerance 0.001 m, time_limit 0.2 s, "
            "no early stop: the reference setting\n");
  const auto with = [](const std::string& extra) {
    return loadSweepString(std::string(kSweep) + extra, RNSIM_MODELS_DIR "/sweeps/inline.yaml");
  };
  const std::string loose = sweepSettingsLine(with("integrator: {method: bdf, rtol: 1.0e-6, atol: 1.0e-9}\n"));
  EXPECT_EQ(loose, "settings: kinematic, bdf rtol 1e-06 atol 1e-09 max_num_steps 500000, tolerance 0.001 m, "
                   "time_limit 0.2 s, no early stop: not the reference setting, outcomes may differ from it "
                   "(docs/sweeps.md)\n");
  EXPECT_FALSE(isReferenceSetting(with("stall_stop_window: 1\n")));
  EXPECT_NE(sweepSettingsLine(with("stall_stop_window: 1\n")).find("stall_stop_window 1 s: not the reference"),
            std::string::npos);
  EXPECT_FALSE(isReferenceSetting(with("integrator: {method: adams}\n")));
  EXPECT_FALSE(isReferenceSetting(with("integrator: {nonlinear_solver: fixed_point}\n")));
  EXPECT_FALSE(isReferenceSetting(with("integrator: {max_step: 0.01}\n")));
  EXPECT_FALSE(isReferenceSetting(with("integrator: {max_num_steps: 100}\n")));
  EXPECT_NE(sweepSettingsLine(with("mode: dynamic\n")).find("settings: dynamic, bdf"), std::string::npos);
  EXPECT_TRUE(isReferenceSetting(with("tolerance: 0.01\n")));  // the task, not the integrator
}
