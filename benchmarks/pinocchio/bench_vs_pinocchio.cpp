// rnsim vs Pinocchio in one binary and one run, on the same robots: the paper's robot
// (models/paper_3r.urdf) and planar chains of 6, 12, 24, 48 links (generated URDF, the
// same as rnsim::planarChain). Pinocchio: buildModel with a planar root joint
// (JointModelPlanar); its algorithms are compiled here with these flags (explicit
// template instantiation disabled, so the wheel's precompiled instances are not used).
// rnsim's side uses only its header-only core (the model is built by planarChain, which
// matches the URDF; rnsim's own URDF loader links Debian's urdfdom, the wheel brings
// another). Flags: -O2, no -march (the wheel is plain x86-64).
#undef PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION
#include <benchmark/benchmark.h>

#include <fstream>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>
#include <random>
#include <sstream>

#include "rnsim/rnsim.hpp"

namespace {

// URDF of planarChain(n): base plate 1000 kg izz 60; joint 1 at (0, 0.3) yaw pi; rods
// 1 m, 20 kg, izz 20/12.
std::string chainUrdf(int n) {
  std::ostringstream o;
  o.precision(17);
  o << "<robot name=\"chain" << n << "\"><link name=\"base\"><inertial><origin xyz=\"0 0 0\"/><mass value=\"1000\"/>"
    << "<inertia ixx=\"30\" ixy=\"0\" ixz=\"0\" iyy=\"30\" iyz=\"0\" izz=\"60\"/></inertial></link>";
  for (int i = 1; i <= n; ++i) {
    o << "<joint name=\"joint" << i << "\" type=\"continuous\"><parent link=\"" << (i == 1 ? "base" : "link" + std::to_string(i - 1))
      << "\"/><child link=\"link" << i << "\"/><origin xyz=\"" << (i == 1 ? "0 0.3 0" : "1 0 0") << "\" rpy=\"0 0 "
      << (i == 1 ? M_PI : 0.0) << "\"/><axis xyz=\"0 0 1\"/></joint>"
      << "<link name=\"link" << i << "\"><inertial><origin xyz=\"0.5 0 0\"/><mass value=\"20\"/>"
      << "<inertia ixx=\"1e-6\" ixy=\"0\" ixz=\"0\" iyy=\"" << 20.0 / 12 << "\" iyz=\"0\" izz=\"" << 20.0 / 12
      << "\"/></inertial></link>";
  }
  o << "</robot>";
  return o.str();
}

struct Pin {
  pinocchio::Model model;
  std::unique_ptr<pinocchio::Data> data;
  Eigen::VectorXd q, v, tau;
  explicit Pin(int n) {
    if (n == 3) {
      pinocchio::urdf::buildModel(RNSIM_MODELS_DIR "/paper_3r.urdf", pinocchio::JointModelPlanar(), model);
    } else {
      pinocchio::urdf::buildModelFromXML(chainUrdf(n), pinocchio::JointModelPlanar(), model);
    }
    data = std::make_unique<pinocchio::Data>(model);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    q = pinocchio::neutral(model);
    q(0) = u(rng);
    q(1) = u(rng);
    const double a = u(rng);
    q(2) = std::cos(a);
    q(3) = std::sin(a);
    for (int i = 4; i < model.nq; ++i) q(i) = u(rng);
    v = Eigen::VectorXd::NullaryExpr(model.nv, [&](Eigen::Index) { return 0.1 * u(rng); });
    tau = Eigen::VectorXd::NullaryExpr(model.nv, [&](Eigen::Index) { return u(rng); });
    tau.head<2>().setZero();
  }
};

struct Rn {
  rnsim::Model model;
  std::unique_ptr<rnsim::Data> data;
  Eigen::VectorXd q, qd, tau, r, rd;
  explicit Rn(int n) : model(rnsim::planarChain(n)) {
    data = std::make_unique<rnsim::Data>(model);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    q = Eigen::VectorXd::NullaryExpr(model.nq(), [&](Eigen::Index) { return u(rng); });
    qd = Eigen::VectorXd::NullaryExpr(model.nq(), [&](Eigen::Index) { return 0.1 * u(rng); });
    tau = Eigen::VectorXd::NullaryExpr(model.nj(), [&](Eigen::Index) { return u(rng); });
    r = q.tail(model.nj() + 1);
    rd = qd.tail(model.nj() + 1);
  }
};

void Pin_crba(benchmark::State& st) {
  Pin p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(pinocchio::crba(p.model, *p.data, p.q).data());
}
void Pin_nle(benchmark::State& st) {
  Pin p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(pinocchio::nonLinearEffects(p.model, *p.data, p.q, p.v).data());
}
void Pin_aba(benchmark::State& st) {
  Pin p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(pinocchio::aba(p.model, *p.data, p.q, p.v, p.tau).data());
}
void Rnsim_massMatrix(benchmark::State& st) {
  Rn f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    rnsim::forwardKinematics(f.model, *f.data, f.q);
    benchmark::DoNotOptimize(rnsim::massMatrix(f.model, *f.data).data());
  }
}
void Rnsim_nonlinearEffects(benchmark::State& st) {
  Rn f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    rnsim::forwardKinematics(f.model, *f.data, f.q);
    rnsim::forwardVelocities(f.model, *f.data, f.qd);
    benchmark::DoNotOptimize(rnsim::nonlinearEffects(f.model, *f.data).data());
  }
}
void Rnsim_forwardDynamics(benchmark::State& st) {
  Rn f(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(rnsim::forwardDynamics(f.model, *f.data, f.q, f.qd, 0.1, f.tau).data());
}
void Rnsim_reducedForwardDynamics(benchmark::State& st) {
  Rn f(static_cast<int>(st.range(0)));
  const Eigen::Vector2d com(0.1, 0.2);
  for (auto _ : st)
    benchmark::DoNotOptimize(rnsim::reducedForwardDynamics(f.model, *f.data, f.r, f.rd, com, 0.1, f.tau).data());
}

void Rnsim_forwardDynamicsAba(benchmark::State& st) {
  Rn f(static_cast<int>(st.range(0)));
  for (auto _ : st)
    benchmark::DoNotOptimize(rnsim::forwardDynamicsAba(f.model, *f.data, f.q, f.qd, 0.1, f.tau).data());
}
void Rnsim_reducedForwardDynamicsAba(benchmark::State& st) {
  Rn f(static_cast<int>(st.range(0)));
  const Eigen::Vector2d com(0.1, 0.2);
  for (auto _ : st)
    benchmark::DoNotOptimize(rnsim::reducedForwardDynamicsAba(f.model, *f.data, f.r, f.rd, com, 0.1, f.tau).data());
}
void Rnsim_reducedDynamics(benchmark::State& st) {
  Rn f(static_cast<int>(st.range(0)));
  const Eigen::Vector2d com(0.1, 0.2);
  for (auto _ : st) benchmark::DoNotOptimize(rnsim::reducedDynamics(f.model, *f.data, f.r, f.rd, com).data());
}

}  // namespace

#define SIZES Arg(3)->Arg(6)->Arg(12)->Arg(24)->Arg(48)
BENCHMARK(Pin_crba)->SIZES;
BENCHMARK(Rnsim_massMatrix)->SIZES;
BENCHMARK(Pin_nle)->SIZES;
BENCHMARK(Rnsim_nonlinearEffects)->SIZES;
BENCHMARK(Pin_aba)->SIZES;
BENCHMARK(Rnsim_forwardDynamics)->SIZES;
BENCHMARK(Rnsim_reducedForwardDynamics)->SIZES;
BENCHMARK(Rnsim_forwardDynamicsAba)->SIZES;
BENCHMARK(Rnsim_reducedForwardDynamicsAba)->SIZES;
BENCHMARK(Rnsim_reducedDynamics)->SIZES;
BENCHMARK_MAIN();
