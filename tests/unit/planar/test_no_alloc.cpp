// No heap allocation inside the hot algorithms once DataTpl is built (STYLE.md).
// Eigen's own guard is used too (EIGEN_RUNTIME_NO_MALLOC, asserts kept on).
#undef NDEBUG
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "fixtures.hpp"
#include "rnsim/io/plan.hpp"

#include <array>

using namespace rnsim;

class NoAlloc : public ::testing::TestWithParam<int> {};

TEST_P(NoAlloc, DynamicsAndJacobians) {
  const int n = GetParam();
  const Model m = n == 3 ? rnsim_test::paperModel() : planarChain(n);
  Data d(m);
  std::mt19937 rng(7);
  const Eigen::VectorXd q = rnsim_test::randomVector(rng, m.nq(), -2, 2);
  const Eigen::VectorXd qd = rnsim_test::randomVector(rng, m.nq(), -1, 1);
  const Eigen::VectorXd r = q.tail(m.nj() + 1), rd = qd.tail(m.nj() + 1);
  const Eigen::VectorXd tau = rnsim_test::randomVector(rng, m.nj(), -1, 1);
  const Eigen::Vector2d com(0.1, 0.2);
  const long count = allocationsIn([&] {
    Eigen::internal::set_is_malloc_allowed(false);
    for (int rep = 0; rep < 3; ++rep) {
      forwardDynamics(m, d, q, qd, 0.1, tau);
      bodyJacobian(m, d, m.nb() - 1);
      reducedForwardDynamics(m, d, r, rd, com, 0.1, tau);
      forwardDynamicsAba(m, d, q, qd, 0.1, tau);
      reducedForwardDynamicsAba(m, d, r, rd, com, 0.1, tau);
      generalizedJacobian(m, d);
      (void)kineticEnergy(m, d);
      (void)angularMomentumAboutCom(m, d);
    }
    Eigen::internal::set_is_malloc_allowed(true);
  });
  EXPECT_EQ(count, 0);
}

INSTANTIATE_TEST_SUITE_P(Chains, NoAlloc, ::testing::Values(3, 6, 12, 24, 48));

// One controller evaluation, in double and in Dual<double> (the servo feed-forward), the
// terms the backend fills for it, and the task Jacobian: no heap allocation once the
// Data, terms and workspaces are built.
TEST(NoAlloc, EveryLawInDoubleAndDual) {
  rnsim_test::LawProbe probe(rnsim_test::paperModel());
  const Eigen::VectorXd theta = Eigen::Vector3d(0.2, 1.3, 0.8);
  const Eigen::VectorXd thd = Eigen::Vector3d(0.1, 0.2, 0.3);
  auto laws = rnsim_test::oneLawOfEachKind();
  laws.push_back(makeLaw(HoldLaw{}));
  Eigen::VectorXd out(3);
  VectorXdual dout(3);
  for (const auto& law : laws) {
    const PhaseState st = probe.begin(*law, theta);
    const long count = allocationsIn([&] {
      Eigen::internal::set_is_malloc_allowed(false);
      for (int rep = 0; rep < 3; ++rep) {
        probe.rates(*law, st, 1.0, theta, 0.0, out);
        (void)smallestSingularValue(law->taskJacobian(probe.terms, probe.ws));
        probe.dualRates(*law, st, 1.0, theta, 0.0, 0.01, thd, dout);
      }
      Eigen::internal::set_is_malloc_allowed(true);
    });
    EXPECT_EQ(count, 0) << law->kind();
  }
}

// A whole simulation: every right-hand side, CVODE step (incl. BDF's Jacobian updates)
// and sample inside a phase is allocation-free. Allocations happen only at phase starts
// (law start, payload capture, CVODE re-init), in the report, and in the very first
// CVode call after CVodeInit (CVODE sets up its solver memory there), so the count is
// taken from each phase's second sample to its last. Every shipped plan, both modes.
TEST(NoAlloc, SimulatorPhasesAllocateNothing) {
#ifndef RNSIM_TEST_COUNTS_MALLOC
#error "alloc_counter.hpp counts no malloc on this platform: this test would not see the simulator's allocations"
#endif
  for (const char* name : {"capture", "stall", "compare_far", "compare_split", "awkward_start", "rns_pinv"}) {
    for (int mode = 0; mode < 2; ++mode) {
      Plan plan = loadPlan(std::string(RNSIM_MODELS_DIR "/plans/") + name + ".yaml");
      plan.options.mode = mode == 0 ? SimMode::Kinematic : SimMode::Dynamic;
      bool torque_phase = false;
      for (const Phase& p : plan.phases) torque_phase = torque_phase || !p.law;
      if (torque_phase && plan.options.mode == SimMode::Kinematic) continue;
      std::array<long, 16> first{}, last{};
      std::array<int, 16> samples{};
      Simulator sim(plan.model, plan.options);
      sim.run(plan.theta0, plan.dtheta0, plan.phases, [&](const Sample& s) {
        const long c = rnsim_test::allocationCount().load();
        if (samples[s.phase]++ == 1) first[s.phase] = c;
        last[s.phase] = c;
      });
      for (size_t i = 0; i < plan.phases.size(); ++i) {
        EXPECT_GT(samples[i], 10) << name;
        EXPECT_EQ(last[i] - first[i], 0) << name << " " << simModeName(plan.options.mode) << " phase "
                                         << plan.phases[i].name << ": allocations over " << samples[i] << " samples";
      }
    }
  }
}

// The spatial backend: every algorithm and the spatial simulator's right-hand side, once
// Data (and the simulator) are built, on the 7-DOF satellite with wheels and random trees.
TEST(NoAlloc, SpatialAlgorithmsAndSimulatorRhs) {
  namespace sp = rnsim::spatial;
  for (int n : {7, 24}) {
    sp::Model m = n == 7 ? sp::loadUrdf(RNSIM_MODELS_DIR "/sat7.urdf") : sp::spatialChain(n);
    sp::Wheel w;
    w.name = "rw";
    w.inertia = 0.05;
    m = sp::withWheels(m, {w});
    sp::Data d(m);
    std::mt19937 rng(3);
    Eigen::VectorXd q = rnsim_test::randomVector(rng, m.nq(), -1, 1);
    q.segment<4>(3).normalize();
    const Eigen::VectorXd v = rnsim_test::randomVector(rng, m.nv(), -1, 1), tau = rnsim_test::randomVector(rng, m.nv(), -1, 1);
    const Eigen::VectorXd s = q.tail(4 + m.nj()), rd = v.tail(m.nr()), tau_r = tau.tail(m.nr());
    const Eigen::VectorXd h = Eigen::VectorXd::Ones(1), tw = Eigen::VectorXd::Zero(1);
    const Eigen::Vector3d g(0.1, 0.2, 0.3);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, m.nv()), Jr(6, m.nr());
    sp::SimOptions opt;
    sp::Simulator sim(m, opt);
    sp::TorquePhase ph;
    ph.name = "pd";
    ph.duration = 1;
    ph.law = sp::TorquePhase::Law::JointPd;
    ph.goal = Eigen::VectorXd::Zero(m.nj());
    ph.kp = ph.kd = Eigen::VectorXd::Ones(m.nj());
    ph.ramp_time = 0.5;
    ph.wheel_torque = Eigen::VectorXd::Ones(1);
    sp::InitialState in;
    in.theta = s.tail(m.nj());
    const Eigen::VectorXd y0 = sim.initialState(in);
    Eigen::VectorXd yd(y0.size());
    sim.rhs(ph, y0, 0.1, y0, yd);  // first call records the phase
    sp::Simulator rate_sim(m, opt);  // a rate-law phase: the servo of the transposed-FAR law
    sp::TorquePhase rph;
    rph.name = "far";
    rph.duration = 1;
    rph.law = sp::TorquePhase::Law::Rate;
    sp::FarTransposeLaw far;
    far.ramp_time = 0.5;
    rph.rate_law = makeLaw(far);
    rate_sim.rhs(rph, y0, 0.1, y0, yd);
    const long count = allocationsIn([&] {
      Eigen::internal::set_is_malloc_allowed(false);
      for (int rep = 0; rep < 3; ++rep) {
        sp::massMatrix(m, d, q);
        sp::inverseDynamics(m, d, q, v, tau);
        sp::nonlinearEffects(m, d, q, v);
        sp::forwardDynamicsAba(m, d, q, v, tau);
        sp::forwardDynamics(m, d, q, v, tau);
        sp::frameJacobian(m, d, m.ee_frame, J);
        sp::comJacobian(m, d);
        sp::centroidalMomentum(m, d, h);
        (void)sp::kineticEnergy(m, d);
        (void)sp::wheelBaseMoment(m, v.segment<3>(3), h, tw);
        sp::reducedDynamics(m, d, s, rd, g);
        sp::reducedAngularTerms(m, d, s, g);
        (void)sp::centroidalMomentum(m, d, q, v, h);
        sp::reducedFrameJacobian(m, d, m.ee_frame, Jr);
        sp::reducedForwardDynamics(m, d, s, rd, g, tau_r);
        sp::reducedForwardDynamicsAba(m, d, s, rd, g, tau_r);
        sp::massMatrix(m, d, q);
        sp::generalizedJacobian(m, d, m.ee_frame);
        sim.rhs(ph, y0, 0.2, y0, yd);
        rate_sim.rhs(rph, y0, 0.2, y0, yd);
      }
      Eigen::internal::set_is_malloc_allowed(true);
    });
    EXPECT_EQ(count, 0) << "n " << n;
  }
}

// The spatial reactionless laws (task dimension 3), in double and in Dual, with the
// spatial terms they read, once the terms and the workspaces are built.
TEST(NoAlloc, SpatialLawsInDoubleAndDual) {
  namespace sp = rnsim::spatial;
  const sp::Model m = sp::loadUrdf(RNSIM_MODELS_DIR "/sat7.urdf");
  const sp::ModelTpl<DualD> dm = m.cast<DualD>();
  sp::Data d(m);
  sp::DataTpl<DualD> dd(dm);
  const int n = m.nj();
  std::mt19937 rng(5);
  Eigen::VectorXd s = rnsim_test::randomVector(rng, 4 + n, -1, 1);
  s.head<4>().normalize();
  Eigen::Matrix<DualD, Eigen::Dynamic, 1> sd(4 + n);
  for (int i = 0; i < 4 + n; ++i) sd(i) = DualD(s(i), 0.1 * i);
  const Eigen::Vector3d g = Eigen::Vector3d::Zero();
  const Eigen::Matrix<DualD, 3, 1> dg = Eigen::Matrix<DualD, 3, 1>::Zero();
  sp::SpatialTerms ti(n), tA(n);
  sp::SpatialTermsTpl<DualD> dti(n), dtA(n);
  sp::computeFloatingBaseTerms(m, d, s, g, TaskFrame::Inertial, ti);
  sp::computeFloatingBaseTerms(m, d, s, g, TaskFrame::A, tA);
  const std::array<int, 3> att = bestAttitudeJoints<3>(ti.Hwm);
  std::vector<std::shared_ptr<const sp::RateLaw>> laws;
  sp::FarTransposeLaw far;
  far.target = {TaskFrame::A, tA.x + Eigen::Vector3d(0.1, 0.1, 0.1)};
  laws.push_back(makeLaw(far));
  sp::RnsPinvLaw pinv;
  pinv.target = {TaskFrame::Inertial, ti.x + Eigen::Vector3d(0.1, 0, 0)};
  pinv.damping = 0.01;
  laws.push_back(makeLaw(pinv));
  sp::SplitPtpLaw split;
  split.attitude_joints = att;
  split.target = far.target;
  laws.push_back(makeLaw(split));
  sp::JointQuinticLaw pd;
  pd.attitude_joints = att;
  for (int k = 0; k < n; ++k)
    if (std::find(att.begin(), att.end(), k) == att.end()) pd.joints.push_back(k);
  pd.goal = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pd.joints.size()));
  laws.push_back(makeLaw(pd));
  sp::RnsJointPtpLaw jp;
  jp.goal = Eigen::VectorXd::Zero(n);
  laws.push_back(makeLaw(jp));
  std::vector<PhaseState> states;
  for (const auto& l : laws) states.push_back(l->begin(l->taskFrame() == TaskFrame::A ? tA : ti));
  sp::LawWorkspace ws(n);
  sp::LawWorkspaceTpl<DualD> dws(n);
  Eigen::VectorXd dth(n);
  VectorXdual ddth(n);
  const long count = allocationsIn([&] {
    Eigen::internal::set_is_malloc_allowed(false);
    for (int rep = 0; rep < 3; ++rep) {
      sp::computeFloatingBaseTerms(m, d, s, g, TaskFrame::Inertial, ti);
      sp::computeFloatingBaseTerms(m, d, s, g, TaskFrame::A, tA);
      sp::computeFloatingBaseTerms(dm, dd, sd, dg, TaskFrame::Inertial, dti);
      sp::computeFloatingBaseTerms(dm, dd, sd, dg, TaskFrame::A, dtA);
      for (size_t i = 0; i < laws.size(); ++i) {
        const bool A = laws[i]->taskFrame() == TaskFrame::A;
        laws[i]->rates(A ? tA : ti, states[i], 0.3, ws, dth);
        laws[i]->rates(A ? dtA : dti, states[i], DualD(0.3, 1.0), dws, ddth);
        (void)laws[i]->taskJacobian(A ? tA : ti, ws);
      }
    }
    Eigen::internal::set_is_malloc_allowed(true);
  });
  EXPECT_EQ(count, 0);
}
