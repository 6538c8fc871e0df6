// The spatial backend per call [ns] on models/sat7.urdf (argument 7) and spatialChain(n)
// (n = 6 ... 48): forward kinematics, velocities, the articulated-body passes alone, full
// and reduced forward dynamics, mass matrix, nonlinear effects, reduced dynamics. The
// split shows where forwardDynamicsAba's time goes (benchmarks/pinocchio has Pinocchio
// next to it).
#include <benchmark/benchmark.h>

#include <random>

#include "rnsim/io/urdf.hpp"
#include "rnsim/spatial.hpp"

namespace {

namespace sp = rnsim::spatial;

struct Fixture {
  sp::Model m;
  sp::Data d;
  Eigen::VectorXd q, v, tau, s, rd, tau_r;
  Eigen::Vector3d g{0.1, 0.2, 0.3};
  explicit Fixture(int n) : m(n == 7 ? sp::loadUrdf(RNSIM_MODELS_DIR "/sat7.urdf") : sp::spatialChain(n)), d(m) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    q = Eigen::VectorXd::NullaryExpr(m.nq(), [&](Eigen::Index) { return u(rng); });
    q.segment<4>(3).normalize();
    v = Eigen::VectorXd::NullaryExpr(m.nv(), [&](Eigen::Index) { return 0.1 * u(rng); });
    tau = Eigen::VectorXd::NullaryExpr(m.nv(), [&](Eigen::Index) { return u(rng); });
    s = q.tail(4 + m.nj());
    rd = v.tail(m.nr());
    tau_r = tau.tail(m.nr());
  }
};

void SP_ForwardKinematics(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    sp::forwardKinematics(f.m, f.d, f.q);
    benchmark::DoNotOptimize(f.d.I.back().data());
  }
}
void SP_ForwardVelocities(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  sp::forwardKinematics(f.m, f.d, f.q);
  for (auto _ : st) {
    sp::forwardVelocities(f.m, f.d, f.v);
    benchmark::DoNotOptimize(f.d.c.back().data());
  }
}
void SP_AbaPassesOnly(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  sp::forwardKinematics(f.m, f.d, f.q);
  sp::forwardVelocities(f.m, f.d, f.v);
  for (auto _ : st) {
    sp::detail::abaPasses(f.m, f.d, f.tau);
    benchmark::DoNotOptimize(f.d.ddq.data());
  }
}
void SP_ForwardDynamicsAba(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::forwardDynamicsAba(f.m, f.d, f.q, f.v, f.tau).data());
}
void SP_ReducedForwardDynamicsAba(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::reducedForwardDynamicsAba(f.m, f.d, f.s, f.rd, f.g, f.tau_r).data());
}
void SP_MassMatrix(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::massMatrix(f.m, f.d, f.q).data());
}
void SP_NonlinearEffects(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::nonlinearEffects(f.m, f.d, f.q, f.v).data());
}
void SP_ReducedDynamics(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::reducedDynamics(f.m, f.d, f.s, f.rd, f.g).data());
}

}  // namespace

#define SP_SIZES Arg(7)->Arg(6)->Arg(12)->Arg(24)->Arg(48)
BENCHMARK(SP_ForwardKinematics)->SP_SIZES;
BENCHMARK(SP_ForwardVelocities)->SP_SIZES;
BENCHMARK(SP_AbaPassesOnly)->SP_SIZES;
BENCHMARK(SP_ForwardDynamicsAba)->SP_SIZES;
BENCHMARK(SP_ReducedForwardDynamicsAba)->SP_SIZES;
BENCHMARK(SP_MassMatrix)->SP_SIZES;
BENCHMARK(SP_NonlinearEffects)->SP_SIZES;
BENCHMARK(SP_ReducedDynamics)->SP_SIZES;
BENCHMARK_MAIN();
