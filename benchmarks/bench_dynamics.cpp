// Per-call cost of the dynamics algorithms: the paper's robot (n = 3, loaded from URDF)
// and planar chains of 6, 12, 24 and 48 links. Run:
//   build/benchmarks/rnsim_bench_dynamics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "rnsim/io/urdf.hpp"
#include "rnsim/rnsim.hpp"

using namespace rnsim;

namespace {

Model modelFor(int n) { return n == 3 ? loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf") : planarChain(n); }

struct Fixture {
  Model model;
  Data data;
  Eigen::VectorXd q, qd, r, rd, tau;
  Eigen::Vector2d com{0.1, 0.2};
  explicit Fixture(int n) : model(modelFor(n)), data(model) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    q = Eigen::VectorXd::NullaryExpr(model.nq(), [&](Eigen::Index) { return u(rng); });
    qd = Eigen::VectorXd::NullaryExpr(model.nq(), [&](Eigen::Index) { return 0.1 * u(rng); });
    tau = Eigen::VectorXd::NullaryExpr(model.nj(), [&](Eigen::Index) { return u(rng); });
    r = q.tail(model.nj() + 1);
    rd = qd.tail(model.nj() + 1);
  }
};

void BM_ForwardKinematics(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    forwardKinematics(f.model, f.data, f.q);
    benchmark::DoNotOptimize(f.data.ee.data());
  }
}
void BM_MassMatrix(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    forwardKinematics(f.model, f.data, f.q);
    benchmark::DoNotOptimize(massMatrix(f.model, f.data).data());
  }
}
void BM_NonlinearEffects(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    forwardKinematics(f.model, f.data, f.q);
    forwardVelocities(f.model, f.data, f.qd);
    benchmark::DoNotOptimize(nonlinearEffects(f.model, f.data).data());
  }
}
void BM_ForwardDynamics(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(forwardDynamics(f.model, f.data, f.q, f.qd, 0.1, f.tau).data());
}
void BM_ForwardDynamicsAba(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(forwardDynamicsAba(f.model, f.data, f.q, f.qd, 0.1, f.tau).data());
}
void BM_ReducedForwardDynamicsAba(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st)
    benchmark::DoNotOptimize(reducedForwardDynamicsAba(f.model, f.data, f.r, f.rd, f.com, 0.1, f.tau).data());
}
// The same calls on the general loops (serial_revolute_n cleared: no fixed-size kernel),
// the baseline of the fixed-size kernels (serial_chain.hpp) in the same run.
void BM_ForwardDynamicsAbaGeneral(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  f.model.serial_revolute_n = 0;
  for (auto _ : st) benchmark::DoNotOptimize(forwardDynamicsAba(f.model, f.data, f.q, f.qd, 0.1, f.tau).data());
}
void BM_ReducedForwardDynamicsAbaGeneral(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  f.model.serial_revolute_n = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(reducedForwardDynamicsAba(f.model, f.data, f.r, f.rd, f.com, 0.1, f.tau).data());
}
void BM_ReducedDynamics(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(reducedDynamics(f.model, f.data, f.r, f.rd, f.com).data());
}
void BM_ReducedForwardDynamics(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st)
    benchmark::DoNotOptimize(reducedForwardDynamics(f.model, f.data, f.r, f.rd, f.com, 0.1, f.tau).data());
}
// The floating-base terms every law reads (computeFloatingBaseTerms, inertial frame), with
// the fixed-size kernel where the model has one, and on the general passes.
void floatingBaseTerms(benchmark::State& st, bool general) {
  Fixture f(static_cast<int>(st.range(0)));
  if (general) f.model.serial_revolute_n = 0;
  PlanarTerms terms(f.model.nj());
  const Eigen::VectorXd theta = f.r.tail(f.model.nj());
  for (auto _ : st) {
    computeFloatingBaseTerms(f.model, f.data, f.r(0), theta, f.com, TaskFrame::Inertial, terms);
    benchmark::DoNotOptimize(terms.J.data());
  }
}
void BM_FloatingBaseTerms(benchmark::State& st) { floatingBaseTerms(st, false); }
void BM_FloatingBaseTermsGeneral(benchmark::State& st) { floatingBaseTerms(st, true); }
void BM_GeneralizedJacobian(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    reducedKinematics(f.model, f.data, f.r, f.com);
    benchmark::DoNotOptimize(generalizedJacobian(f.model, f.data).data());
  }
}

}  // namespace

#define RNSIM_SIZES Arg(3)->Arg(6)->Arg(12)->Arg(24)->Arg(48)
BENCHMARK(BM_ForwardKinematics)->RNSIM_SIZES;
BENCHMARK(BM_MassMatrix)->RNSIM_SIZES;
BENCHMARK(BM_NonlinearEffects)->RNSIM_SIZES;
BENCHMARK(BM_ForwardDynamics)->RNSIM_SIZES;
BENCHMARK(BM_ForwardDynamicsAba)->RNSIM_SIZES;
BENCHMARK(BM_ReducedDynamics)->RNSIM_SIZES;
BENCHMARK(BM_ReducedForwardDynamics)->RNSIM_SIZES;
BENCHMARK(BM_ReducedForwardDynamicsAba)->RNSIM_SIZES;
BENCHMARK(BM_ForwardDynamicsAbaGeneral)->Arg(3)->Arg(6);
BENCHMARK(BM_ReducedForwardDynamicsAbaGeneral)->Arg(3)->Arg(6);
BENCHMARK(BM_FloatingBaseTerms)->RNSIM_SIZES;
BENCHMARK(BM_FloatingBaseTermsGeneral)->Arg(3)->Arg(6);
BENCHMARK(BM_GeneralizedJacobian)->RNSIM_SIZES;
BENCHMARK_MAIN();
