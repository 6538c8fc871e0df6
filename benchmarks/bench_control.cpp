// Controller laws (one evaluation, double and Dual for the servo feed-forward), one CVODE
// right-hand side in each mode, and the capture plan end to end (45 s simulated, CSV
// written), for the paper's robot.
//   build/benchmarks/rnsim_bench_control --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "rnsim/planar/terms.hpp"
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdio>

#include "rnsim/io/output.hpp"
#include "rnsim/io/plan.hpp"
#include "rnsim/io/urdf.hpp"

using namespace rnsim;

namespace {

const Model& paper() {
  static const Model m = loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf");
  return m;
}

std::shared_ptr<const RateLaw> lawFor(int which) {
  const EndEffectorTarget tA{EndEffectorTarget::Frame::A, Eigen::Vector2d(-0.2, -0.2)};
  switch (which) {
    case 0: {
      SplitPtpLaw l;
      l.target = tA;
      return makeLaw(l);
    }
    case 1: {
      FarTransposeLaw l;
      l.target = tA;
      return makeLaw(l);
    }
    case 2: {
      RnsPinvLaw l;
      l.target = {EndEffectorTarget::Frame::Inertial, Eigen::Vector2d(-1.2, 1.6)};
      l.path_time = 8;
      return makeLaw(l);
    }
    default: {
      JointQuinticLaw l;
      l.joints = {1, 2};
      l.goal = Eigen::Vector2d(3.0, 0.0);
      l.duration = 5.0;
      l.attitude_joints = {0};
      return makeLaw(l);
    }
  }
}

const char* kLawNames[] = {"split_ptp", "far_transpose", "rns_pinv", "joint_pd_quintic"};

// One law evaluation as the simulator makes it: the planar backend fills the terms
// (computeFloatingBaseTerms), then the law's rates.
void BM_Law(benchmark::State& st) {
  const Model& m = paper();
  Data d(m);
  PlanarTerms terms(3);
  LawWorkspace ws(3);
  auto law = lawFor(static_cast<int>(st.range(0)));
  const Eigen::VectorXd theta = Eigen::Vector3d(0.2, 1.3, 0.8);
  const Eigen::Vector2d com = Eigen::Vector2d::Zero();
  computeFloatingBaseTerms(m, d, 0.0, theta, com, law->taskFrame(), terms);
  const PhaseState state = law->begin(terms);
  Eigen::VectorXd out;
  for (auto _ : st) {
    computeFloatingBaseTerms(m, d, 0.0, theta, com, law->taskFrame(), terms);
    law->rates(terms, state, 1.0, ws, out);
    benchmark::DoNotOptimize(out.data());
  }
  st.SetLabel(kLawNames[st.range(0)]);
}

void BM_LawDual(benchmark::State& st) {
  const ModelTpl<DualD> m = paper().cast<DualD>();
  DataTpl<DualD> d(m);
  PlanarTermsTpl<DualD> terms(3);
  LawWorkspaceTpl<DualD> ws(3);
  auto law = lawFor(static_cast<int>(st.range(0)));
  PhaseState state;
  {
    Data d0(paper());
    PlanarTerms t0(3);
    computeFloatingBaseTerms(paper(), d0, 0.0, Eigen::VectorXd(Eigen::Vector3d(0.2, 1.3, 0.8)),
                             Eigen::Vector2d::Zero().eval(), law->taskFrame(), t0);
    state = law->begin(t0);
  }
  VectorXdual theta(3);
  for (int i = 0; i < 3; ++i) theta(i) = DualD(0.2 + i, 0.1);
  const Eigen::Matrix<DualD, 2, 1> com(DualD(0.0), DualD(0.0));
  VectorXdual out;
  for (auto _ : st) {
    computeFloatingBaseTerms(m, d, DualD(0.0, 0.01), theta, com, law->taskFrame(), terms);
    law->rates(terms, state, DualD(1.0, 1.0), ws, out);
    benchmark::DoNotOptimize(out.data());
  }
  st.SetLabel(std::string(kLawNames[st.range(0)]) + " + d/dt");
}

// One CVODE right-hand side of the capture plan's Phase III (split PTP), kinematic
// (arg 0) and dynamic (arg 1, with the Dual feed-forward pass): Simulator::rhs.
void BM_Rhs(benchmark::State& st) {
  Plan plan = loadPlan(RNSIM_MODELS_DIR "/plans/capture.yaml");
  plan.options.mode = st.range(0) == 0 ? SimMode::Kinematic : SimMode::Dynamic;
  Simulator sim(plan.model, plan.options);
  Phase& ph = plan.phases[2];
  Eigen::VectorXd y = sim.startPhase(plan.theta0, ph), yd(y.size());
  if (st.range(0) == 1) y.segment(5, 3) << 0.1, -0.2, 0.05;
  for (auto _ : st) {
    sim.rhs(1.0, y, yd);
    benchmark::DoNotOptimize(yd.data());
  }
  st.SetLabel(st.range(0) == 0 ? "kinematic" : "dynamic");
}

// The capture plan end to end; real-time factor reported. Args: mode (0 kinematic,
// 1 dynamic); integrator variant (0: SUNDIALS' kernels (Kernels::Sundials) and fixed-point
// iteration, the setting before issue 15; 1: rnsim's kernels, fixed point; 2: rnsim's
// kernels and Newton, the plan's setting); CSV (1: written to a
// temporary file, 0: samples discarded, as `--no-csv`).
void BM_CapturePlan(benchmark::State& st) {
  const bool kinematic = st.range(0) == 0, csv = st.range(2) == 1;
  const int variant = static_cast<int>(st.range(1));
  Plan plan = loadPlan(RNSIM_MODELS_DIR "/plans/capture.yaml");
  plan.options.mode = kinematic ? SimMode::Kinematic : SimMode::Dynamic;
  IntegratorOptions& io = plan.options.integrator;
  io.kernels = variant == 0 ? Kernels::Sundials : Kernels::Rnsim;
  io.nonlinear_solver = variant == 2 ? NonlinearSolver::Newton : NonlinearSolver::FixedPoint;
  long steps = 0, rhs = 0;
  const std::string path = "/tmp/rnsim_bench_capture." + std::to_string(::getpid()) + ".csv";
  for (auto _ : st) {
    Simulator sim(plan.model, plan.options);
    if (csv) {
      AtomicFile f(path);
      CsvWriter w(f, plan.model, plan.phases);
      const SimResult r = sim.run(plan.theta0, plan.dtheta0, plan.phases, [&](const Sample& s) { w.write(s); });
      f.commit();
      steps = r.stats.steps;
      rhs = r.stats.rhs_evals;
    } else {
      const SimResult r = sim.run(plan.theta0, plan.dtheta0, plan.phases, [](const Sample&) {});
      steps = r.stats.steps;
      rhs = r.stats.rhs_evals;
    }
  }
  std::remove(path.c_str());
  st.counters["steps"] = static_cast<double>(steps);
  st.counters["rhs"] = static_cast<double>(rhs);
  st.counters["real_time_factor"] =
      benchmark::Counter(45.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  static const char* const kVariant[] = {"sundials-kernels fixed-point", "rnsim-kernels fixed-point", "rnsim-kernels newton"};
  st.SetLabel(std::string(kinematic ? "kinematic " : "dynamic ") + kVariant[variant] + (csv ? " csv" : " no-csv"));
}

}  // namespace

BENCHMARK(BM_Law)->DenseRange(0, 3);
BENCHMARK(BM_LawDual)->DenseRange(0, 3);
BENCHMARK(BM_Rhs)->Arg(0)->Arg(1);
BENCHMARK(BM_CapturePlan)
    ->ArgsProduct({{1}, {0, 1, 2}, {1, 0}})
    ->Args({0, 0, 1})
    ->Args({0, 1, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
