// The spatial backend next to Pinocchio's free-flyer algorithms, in the same binary and
// run as bench_vs_pinocchio.cpp: crba, nonLinearEffects, aba, computeCentroidalMomentum
// on models/sat7.urdf (argument 1007), models/ets_vii.urdf (1006) and spatial chains of
// 6-48 links (axes cycling z, y, x; the same URDF text for both; revolute joints: Pinocchio
// reads continuous ones as (cos, sin) pairs). Pinocchio reads each
// URDF with a JointModelFreeFlyer root; rnsim's model is built from Pinocchio's (joint
// placements, axes, inertias), because rnsim's URDF loader links Debian's urdfdom and the
// wheel brings its own. Before timing, each pair is checked to agree (aba to 1e-9).
#undef PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION
#include <benchmark/benchmark.h>

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

#include "rnsim/spatial.hpp"

namespace {

namespace sp = rnsim::spatial;

// URDF of a chain of n 1 m, 10 kg rods on a 1000 kg 2 m cube (rnsim::spatial::spatialChain).
std::string spatialChainUrdf(int n) {
  std::ostringstream o;
  o.precision(17);
  const double bi = 1000.0 * 8 / 12;
  o << "<robot name=\"chain" << n << "\"><link name=\"base\"><inertial><mass value=\"1000\"/><inertia ixx=\"" << bi
    << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << bi << "\" iyz=\"0\" izz=\"" << bi << "\"/></inertial></link>";
  const char* axes[3] = {"0 0 1", "0 1 0", "1 0 0"};
  for (int i = 1; i <= n; ++i) {
    o << "<joint name=\"joint" << i << "\" type=\"revolute\"><parent link=\"" << (i == 1 ? "base" : "link" + std::to_string(i - 1))
      << "\"/><child link=\"link" << i << "\"/><origin xyz=\"" << (i == 1 ? "0 0 1" : "1 0 0") << "\"/><axis xyz=\""
      << axes[(i - 1) % 3] << "\"/><limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"1\"/></joint><link name=\"link" << i << "\"><inertial><origin xyz=\"0.5 0 0\"/><mass value=\"10\"/>"
      << "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"" << 10.0 / 12 << "\" iyz=\"0\" izz=\"" << 10.0 / 12
      << "\"/></inertial></link>";
  }
  return o.str() + "</robot>";
}

// The joint axis of a Pinocchio revolute joint (RX, RY, RZ or unaligned).
Eigen::Vector3d revoluteAxis(const pinocchio::JointModel& j) {
  const std::string s = j.shortname();
  if (s == "JointModelRX") return Eigen::Vector3d::UnitX();
  if (s == "JointModelRY") return Eigen::Vector3d::UnitY();
  if (s == "JointModelRZ") return Eigen::Vector3d::UnitZ();
  if (s == "JointModelRevoluteUnaligned") return boost::get<pinocchio::JointModelRevoluteUnaligned>(j.toVariant()).axis;
  throw std::runtime_error("bench: unsupported joint " + s);
}

// rnsim's model of Pinocchio's (free-flyer root = joint 1; revolute joints after it).
sp::Model fromPinocchio(const pinocchio::Model& pm) {
  const pinocchio::Inertia& b = pm.inertias[1];
  sp::ModelBuilder mb(pm.name, "body1", b.mass(), b.lever(), b.inertia().matrix());
  for (pinocchio::JointIndex i = 2; i < pm.joints.size(); ++i) {
    sp::BodySpec s;
    s.name = "body" + std::to_string(i);
    s.parent = "body" + std::to_string(pm.parents[i]);
    s.joint_name = pm.names[i];
    s.joint_rotation = pm.jointPlacements[i].rotation();
    s.joint_origin = pm.jointPlacements[i].translation();
    s.axis = revoluteAxis(pm.joints[i]);
    s.mass = pm.inertias[i].mass();
    s.com = pm.inertias[i].lever();
    s.inertia = pm.inertias[i].inertia().matrix();
    mb.addBody(s);
  }
  return mb.build();
}

struct Pair {
  pinocchio::Model pm;
  std::unique_ptr<pinocchio::Data> pd;
  sp::Model m;
  std::unique_ptr<sp::Data> d;
  Eigen::VectorXd q, v, tau, s, rd, tau_r;
  Eigen::Vector3d g{0.1, 0.2, 0.3};

  explicit Pair(int arg) {
    if (arg > 1000)
      pinocchio::urdf::buildModel(std::string(RNSIM_MODELS_DIR) + (arg == 1007 ? "/sat7.urdf" : "/ets_vii.urdf"),
                                  pinocchio::JointModelFreeFlyer(), pm);
    else
      pinocchio::urdf::buildModelFromXML(spatialChainUrdf(arg), pinocchio::JointModelFreeFlyer(), pm);
    pm.gravity.setZero();  // in orbit
    pd = std::make_unique<pinocchio::Data>(pm);
    m = fromPinocchio(pm);
    d = std::make_unique<sp::Data>(m);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    q = Eigen::VectorXd::NullaryExpr(pm.nq, [&](Eigen::Index) { return u(rng); });
    q.segment<4>(3).normalize();
    v = Eigen::VectorXd::NullaryExpr(pm.nv, [&](Eigen::Index) { return 0.1 * u(rng); });
    tau = Eigen::VectorXd::NullaryExpr(pm.nv, [&](Eigen::Index) { return u(rng); });
    tau.head<3>().setZero();
    s = q.tail(4 + m.nj());
    rd = v.tail(m.nr());
    tau_r = tau.tail(m.nr());
    const Eigen::VectorXd a = pinocchio::aba(pm, *pd, q, v, tau);
    const Eigen::VectorXd b = sp::forwardDynamicsAba(m, *d, q, v, tau);
    if ((a - b).cwiseAbs().maxCoeff() > 1e-9 * (1 + a.cwiseAbs().maxCoeff()))
      throw std::runtime_error("bench: rnsim and Pinocchio disagree on " + pm.name);
  }
};

void PinFF_crba(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(pinocchio::crba(p.pm, *p.pd, p.q).data());
}
void PinFF_nle(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(pinocchio::nonLinearEffects(p.pm, *p.pd, p.q, p.v).data());
}
void PinFF_aba(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(pinocchio::aba(p.pm, *p.pd, p.q, p.v, p.tau).data());
}
void PinFF_centroidalMomentum(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(pinocchio::computeCentroidalMomentum(p.pm, *p.pd, p.q, p.v).toVector().data());
}
void Spatial_massMatrix(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::massMatrix(p.m, *p.d, p.q).data());
}
void Spatial_nonlinearEffects(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::nonlinearEffects(p.m, *p.d, p.q, p.v).data());
}
void Spatial_forwardDynamicsAba(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::forwardDynamicsAba(p.m, *p.d, p.q, p.v, p.tau).data());
}
void Spatial_reducedForwardDynamicsAba(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::reducedForwardDynamicsAba(p.m, *p.d, p.s, p.rd, p.g, p.tau_r).data());
}
void Spatial_reducedDynamics(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::reducedDynamics(p.m, *p.d, p.s, p.rd, p.g).data());
}
void Spatial_reducedAngularTerms(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(sp::reducedAngularTerms(p.m, *p.d, p.s, p.g).data());
}
void Spatial_centroidalMomentum(benchmark::State& st) {
  Pair p(static_cast<int>(st.range(0)));
  const Eigen::VectorXd h = Eigen::VectorXd::Zero(0);
  for (auto _ : st) benchmark::DoNotOptimize(sp::centroidalMomentum(p.m, *p.d, p.q, p.v, h).data());
}

}  // namespace

#define SPATIAL_SIZES Arg(1007)->Arg(1006)->Arg(6)->Arg(12)->Arg(24)->Arg(48)
BENCHMARK(PinFF_crba)->SPATIAL_SIZES;
BENCHMARK(Spatial_massMatrix)->SPATIAL_SIZES;
BENCHMARK(PinFF_nle)->SPATIAL_SIZES;
BENCHMARK(Spatial_nonlinearEffects)->SPATIAL_SIZES;
BENCHMARK(PinFF_aba)->SPATIAL_SIZES;
BENCHMARK(Spatial_forwardDynamicsAba)->SPATIAL_SIZES;
BENCHMARK(Spatial_reducedForwardDynamicsAba)->SPATIAL_SIZES;
BENCHMARK(Spatial_reducedDynamics)->SPATIAL_SIZES;
BENCHMARK(Spatial_reducedAngularTerms)->SPATIAL_SIZES;
BENCHMARK(PinFF_centroidalMomentum)->SPATIAL_SIZES;
BENCHMARK(Spatial_centroidalMomentum)->SPATIAL_SIZES;
