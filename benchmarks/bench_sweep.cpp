// Sweep throughput: PTP cases per second of models/sweeps/paper-area.yaml (kinematic
// mode, paper's robot) with 1 and 2 threads. The first 400 cases (both laws, targets of
// every region) are run per iteration; items_per_second is cases/s (wall clock).
// BM_SpatialSweepCases: the same for models/sweeps/sat7-reach.yaml (7-DOF satellite, 3-D
// laws), every 40th of its 10,000 cases (250: every start, both laws, every target set).
//   build/benchmarks/rnsim_bench_sweep --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "rnsim/io/sweep.hpp"

namespace {

void BM_SweepCases(benchmark::State& st) {
  static const rnsim::SweepPlan plan = rnsim::loadSweep(RNSIM_MODELS_DIR "/sweeps/paper-area.yaml");
  static const std::vector<rnsim::SweepCase> all = rnsim::allCases(plan);
  const std::vector<rnsim::SweepCase> cases(all.begin(), all.begin() + 400);
  const int threads = static_cast<int>(st.range(0));
  for (auto _ : st) benchmark::DoNotOptimize(rnsim::runSweep(plan.runner(), cases, threads).data());
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(cases.size()));
}

void BM_SpatialSweepCases(benchmark::State& st) {
  static const rnsim::SweepPlan plan = rnsim::loadSweep(RNSIM_MODELS_DIR "/sweeps/sat7-reach.yaml");
  static const std::vector<rnsim::SweepCase> all = rnsim::allCases(plan);
  std::vector<rnsim::SweepCase> cases;
  for (size_t i = 0; i < all.size(); i += 40) cases.push_back(all[i]);
  const int threads = static_cast<int>(st.range(0));
  for (auto _ : st) benchmark::DoNotOptimize(rnsim::runSweep(plan.runner(), cases, threads).data());
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(cases.size()));
}

}  // namespace

BENCHMARK(BM_SweepCases)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpatialSweepCases)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
