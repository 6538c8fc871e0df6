// The spatial simulator: conservation over 100 s (torque-free, internal joint torques,
// wheel torques), the full and the reduced formulations against each other, momentum
// across a capture, a closed-form two-body rotation, the planar robot against the
// planar backend.
#include <gtest/gtest.h>

#include "random_tree.hpp"
#include "rnsim/io/urdf.hpp"
#include "rnsim/control/servo.hpp"
#include "rnsim/io/plan.hpp"
#include "rnsim/sim/simulator.hpp"
#include "rnsim/sim/spatial_simulator.hpp"
#include "rnsim/spatial/terms.hpp"

namespace sp = rnsim::spatial;

namespace {

sp::Model sat7WithWheels() {
  std::vector<sp::Wheel> w(4);
  const double s = std::sqrt(2.0 / 3.0), c = std::sqrt(1.0 / 3.0);
  const Eigen::Vector3d axes[4] = {{s, 0, c}, {0, s, c}, {-s, 0, c}, {0, -s, c}};
  for (int k = 0; k < 4; ++k) {
    w[k].name = "rw" + std::to_string(k + 1);
    w[k].axis = axes[k];
    w[k].inertia = 0.05;
    w[k].max_torque = 0.2;
    w[k].max_momentum = 25;
  }
  return sp::withWheels(sp::loadUrdf(RNSIM_MODELS_DIR "/sat7.urdf"), w);
}

// 100 s: torque-free with everything spinning, then joint PD torques and wheel torques,
// then torque-free again. PD gains from the joints' inertias (diagonal of H~ at zero
// angles): a critically damped 2 rad/s loop on each joint, so the motion is not stiff.
std::vector<sp::TorquePhase> threePhases(const sp::Model& m) {
  const int n = m.nj();
  sp::Data d(m);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(4 + n);
  s(3) = 1;
  sp::reducedDynamics(m, d, s, Eigen::VectorXd::Zero(m.nr()), Eigen::Vector3d::Zero());
  const Eigen::VectorXd inertia = d.Ht.diagonal().tail(n);
  std::vector<sp::TorquePhase> ph(3);
  ph[0].name = "coast";
  ph[0].duration = 30;
  ph[0].torque = Eigen::VectorXd::Zero(n);
  ph[1].name = "move";
  ph[1].duration = 40;
  ph[1].law = sp::TorquePhase::Law::JointPd;
  ph[1].goal = Eigen::VectorXd::LinSpaced(n, -0.8, 0.9);
  ph[1].kp = 4 * inertia;
  ph[1].kd = 4 * inertia;
  ph[1].ramp_time = 25;
  ph[1].wheel_torque = Eigen::Vector4d(0.05, -0.1, 0.02, 0.15);
  ph[2] = ph[0];
  ph[2].name = "coast2";
  return ph;
}

sp::InitialState spinning(int n) {
  sp::InitialState in;
  in.theta = Eigen::VectorXd::LinSpaced(n, 0.3, -0.4);
  in.dtheta = Eigen::VectorXd::LinSpaced(n, 0.02, -0.03);
  in.w_b = Eigen::Vector3d(0.002, -0.001, 0.003);
  in.quaternion = Eigen::Vector4d(0.1, -0.2, 0.3, 0.9);
  in.h = Eigen::Vector4d(1.0, -2.0, 0.5, 3.0);
  return in;
}

TEST(SpatialSimulation, ConservesMomentumComEnergyAndQuaternionNormOver100s) {
  const sp::Model m = sat7WithWheels();
  for (sp::Formulation f : {sp::Formulation::Full, sp::Formulation::Reduced}) {
    sp::SimOptions opt;
    opt.formulation = f;
    opt.integrator.rtol = 1e-12;
    opt.integrator.atol = 1e-14;
    opt.output_dt = 0.5;
    sp::Simulator sim(m, opt);
    const sp::SimResult res = sim.run(spinning(m.nj()), threePhases(m));
    ASSERT_EQ(res.phases.size(), 3u);
    for (const sp::PhaseReport& r : res.phases) {
      const std::string what = std::string(sp::formulationName(f)) + " " + r.name;
      EXPECT_LT(r.max_L_drift, 1e-9 * r.momentum_scale) << what << " scale " << r.momentum_scale;
      EXPECT_LT(r.max_P_drift, 1e-9) << what;
      EXPECT_LT(r.max_com_drift, 1e-9) << what;
      EXPECT_LT(r.max_quaternion_norm_error, 1e-10) << what;
      RecordProperty(what + " L_drift_rel", rnsim_test::sci(r.max_L_drift / r.momentum_scale));
      RecordProperty(what + " P_drift", rnsim_test::sci(r.max_P_drift));
      RecordProperty(what + " com_drift", rnsim_test::sci(r.max_com_drift));
      RecordProperty(what + " quat_norm_err", rnsim_test::sci(r.max_quaternion_norm_error));
      RecordProperty(what + " E_drift", rnsim_test::sci(r.max_energy_drift));
      RecordProperty(what + " steps", std::to_string(r.steps));
    }
    for (int i : {0, 2}) EXPECT_LT(res.phases[i].max_energy_drift, 1e-9 * 20) << sp::formulationName(f);
    EXPECT_GT(res.phases[1].max_attitude_change_deg, 0.1);  // the joints and wheels did turn the base
    EXPECT_LT(res.phases[1].final_joint_error, 0.05);
  }
}

// Two formulations, one motion: the base placed from the CoM and P = 0 (reduced) against
// the 6-DOF base integrated (full).
TEST(SpatialSimulation, FullAndReducedFormulationsAgree) {
  const sp::Model m = sat7WithWheels();
  std::vector<std::vector<sp::Sample>> out(2);
  int i = 0;
  for (sp::Formulation f : {sp::Formulation::Full, sp::Formulation::Reduced}) {
    sp::SimOptions opt;
    opt.formulation = f;
    opt.integrator.rtol = 1e-12;
    opt.integrator.atol = 1e-14;
    opt.output_dt = 1;
    sp::Simulator(m, opt).run(spinning(m.nj()), threePhases(m), [&](const sp::Sample& s) { out[i].push_back(s); });
    ++i;
  }
  ASSERT_EQ(out[0].size(), out[1].size());
  for (size_t k = 0; k < out[0].size(); ++k) {
    EXPECT_LT((out[0][k].theta - out[1][k].theta).norm(), 1e-8) << "t " << out[0][k].t;
    EXPECT_LT((out[0][k].quaternion - out[1][k].quaternion).norm(), 1e-8) << "t " << out[0][k].t;
    EXPECT_LT((out[0][k].base_position - out[1][k].base_position).norm(), 1e-8) << "t " << out[0][k].t;
  }
}

// A 50 kg payload captured at the tool: linear and angular momentum are the same just
// after as just before.
TEST(SpatialSimulation, CaptureConservesMomentum) {
  const sp::Model m = sat7WithWheels();
  for (sp::Formulation f : {sp::Formulation::Full, sp::Formulation::Reduced}) {
    sp::SimOptions opt;
    opt.formulation = f;
    opt.integrator.rtol = 1e-11;
    opt.integrator.atol = 1e-13;
    opt.output_dt = 1;
    std::vector<sp::TorquePhase> ph(2);
    ph[0].name = "approach";
    ph[0].duration = 2;
    ph[0].torque = Eigen::VectorXd::Zero(m.nj());
    ph[1] = ph[0];
    ph[1].name = "captured";
    ph[1].payload.frame = m.frameIndex("tool");
    ph[1].payload.mass = 50;
    ph[1].payload.com = Eigen::Vector3d(0, 0, 0.3);
    ph[1].payload.inertia = Eigen::Vector3d(2, 2, 3).asDiagonal();
    std::vector<sp::Sample> s;
    sp::Simulator(m, opt).run(spinning(m.nj()), ph, [&](const sp::Sample& x) { s.push_back(x); });
    const sp::Sample& before = s[2];  // t = 2 recorded as the end of phase 1 ...
    const sp::Sample& after = s[3];   // ... and as the start of phase 2, after the capture
    ASSERT_EQ(before.t, 2.0);
    ASSERT_EQ(after.t, 2.0);
    EXPECT_LT((after.P - before.P).norm(), 1e-10) << sp::formulationName(f);
    EXPECT_LT((after.L - before.L).norm(), 1e-10 * before.momentum_scale) << sp::formulationName(f);
    EXPECT_LT((after.theta - before.theta).norm(), 1e-15);
    EXPECT_GT((after.dtheta - before.dtheta).norm(), 1e-4);  // the joints were slowed by the payload
  }
}

// Two coaxial bodies, zero momentum: the base turns -I_l / (I_b + I_l) of the joint angle.
TEST(SpatialSimulation, TwoBodiesTurnInTheInverseInertiaRatio) {
  const double Ib = 40, Il = 8;
  sp::ModelBuilder b("two", "base", 200, Eigen::Vector3d::Zero(), Eigen::Vector3d(30, 35, Ib).asDiagonal());
  sp::BodySpec s;
  s.name = "rotor";
  s.parent = "base";
  s.joint_name = "j";
  s.joint_origin = Eigen::Vector3d(0, 0, 0.5);
  s.mass = 10;
  s.inertia = Eigen::Vector3d(5, 5, Il).asDiagonal();
  b.addBody(s);
  const sp::Model m = b.build();
  sp::SimOptions opt;
  opt.integrator.rtol = 1e-12;
  opt.integrator.atol = 1e-14;
  std::vector<sp::TorquePhase> ph(1);
  ph[0].name = "spin";
  ph[0].duration = 10;
  ph[0].torque = Eigen::VectorXd::Constant(1, 0.3);
  sp::InitialState in;
  in.theta = Eigen::VectorXd::Zero(1);
  sp::Sample last;
  sp::Simulator(m, opt).run(in, ph, [&](const sp::Sample& x) { last = x; });
  const double psi = 2 * std::atan2(last.quaternion(2), last.quaternion(3));
  EXPECT_NEAR(psi, -Il / (Ib + Il) * last.theta(0), 1e-9);
  EXPECT_NEAR(last.theta(0), 0.5 * 0.3 * (1 / Ib + 1 / Il) * 100, 1e-8);  // constant relative acceleration
  EXPECT_NEAR(last.quaternion.head<2>().norm(), 0, 1e-12);
}

// The paper's robot in both backends under the same open-loop torques (5 s): the same
// joint and base-attitude trajectories.
TEST(SpatialSimulation, PlanarRobotMatchesThePlanarBackendUnderTorques) {
  const rnsim::Model pm = rnsim::loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf");
  const sp::Model sm = sp::loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf");
  const Eigen::Vector3d theta0(0, 30 * M_PI / 180, 30 * M_PI / 180), torque(2.0, -1.0, 0.5);
  rnsim::SimOptions popt;
  popt.integrator.rtol = 1e-12;
  popt.integrator.atol = 1e-14;
  popt.output_dt = 0.5;
  rnsim::Phase pph;
  pph.name = "I";
  pph.duration = 5;
  pph.torque = torque;
  std::vector<rnsim::Sample> ps;
  rnsim::Simulator(pm, popt).run(theta0, Eigen::Vector3d::Zero(), {pph}, [&](const rnsim::Sample& s) { ps.push_back(s); });
  sp::SimOptions sopt;
  sopt.integrator = popt.integrator;
  sopt.output_dt = 0.5;
  sp::TorquePhase sph;
  sph.name = "I";
  sph.duration = 5;
  sph.torque = torque;
  sp::InitialState in;
  in.theta = theta0;
  std::vector<sp::Sample> ss;
  sp::Simulator(sm, sopt).run(in, {sph}, [&](const sp::Sample& s) { ss.push_back(s); });
  ASSERT_EQ(ps.size(), ss.size());
  double worst = 0;
  for (size_t k = 0; k < ps.size(); ++k) {
    const double phi = 2 * std::atan2(ss[k].quaternion(2), ss[k].quaternion(3));
    worst = std::max({worst, std::abs(phi - ps[k].phi_b), (ss[k].theta - ps[k].theta).cwiseAbs().maxCoeff()});
    EXPECT_LT((ss[k].base_position.head<2>() - ps[k].base).norm(), 1e-10) << "t " << ps[k].t;
  }
  EXPECT_LT(worst, 1e-10);
  RecordProperty("worst_rad", rnsim_test::sci(worst));
}

}  // namespace

namespace {

// The capture plan's Phase I (joint PD + quintic on joints 2, 3, joint 1 from the
// reactionless split, eq. 7) in kinematic mode, driven by the same law object in both
// backends: the planar Simulator, and here the spatial backend's terms (H~_w, H~_wm from
// spatial::reducedDynamics, the end-effector and its reduced Jacobian) with the base rate
// from zero angular momentum in 3D, w_b = -H~_w^-1 H~_wm theta_dot, integrated by CVODE.
// (Dynamic mode needs the spatial servo: with the spatial laws.)
TEST(SpatialSimulation, CapturePhaseOneKinematicModeMatchesThePlanarBackend) {
  rnsim::Plan plan = rnsim::loadPlan(RNSIM_MODELS_DIR "/plans/capture.yaml");
  plan.options.mode = rnsim::SimMode::Kinematic;
  const rnsim::Phase& ph = plan.phases[0];
  std::vector<rnsim::Sample> ps;
  rnsim::Simulator(plan.model, plan.options).run(plan.theta0, plan.dtheta0, {ph}, [&](const rnsim::Sample& s) { ps.push_back(s); });

  const sp::Model m = sp::loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf");
  sp::Data d(m);
  const int n = m.nj();
  rnsim::PlanarTerms terms(n);
  rnsim::LawWorkspace ws(n);
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jr(6, m.nr());
  const Eigen::Vector3d g = Eigen::Vector3d::Zero();
  auto fill = [&](const Eigen::Ref<const Eigen::VectorXd>& y) {  // the planar terms from the spatial backend
    sp::reducedDynamics(m, d, y, Eigen::VectorXd::Zero(m.nr()), g);
    terms.theta = y.tail(n);
    terms.Hw(0, 0) = d.Ht(2, 2);
    terms.Hwm = d.Ht.block(2, 3, 1, n);
    terms.frame = ph.law->taskFrame();
    ASSERT_EQ(terms.frame, rnsim::TaskFrame::Inertial);
    terms.x = sp::framePosition(m, d, m.ee_frame).head<2>();
    sp::reducedFrameJacobian(m, d, m.ee_frame, Jr);
    terms.J = Jr.block(0, 3, 2, n);
  };
  Eigen::VectorXd y(4 + n);
  y << 0, 0, 0, 1, plan.theta0;
  fill(y);
  const rnsim::PhaseState state = ph.law->begin(terms);
  Eigen::VectorXd thd(n);
  rnsim::Integrator integ(
      4 + n,
      [&](double t, const Eigen::Ref<const Eigen::VectorXd>& yy, Eigen::Ref<Eigen::VectorXd> yd) {
        fill(yy);
        ph.law->rates(terms, state, t, ws, thd);
        const Eigen::Vector3d wb = -d.Ht.topLeftCorner<3, 3>().llt().solve(d.Ht.topRightCorner(3, n) * thd);
        yd.head<4>() = sp::quaternionRate<double>(yy.head<4>(), wb, 1.0);
        yd.tail(n) = thd;
      },
      plan.options.integrator);
  integ.reset(0, y);
  double worst = 0;
  for (const rnsim::Sample& s : ps) {
    if (s.t > 0) integ.advance(s.t, y);
    const double phi = 2 * std::atan2(y(2), y(3));
    worst = std::max({worst, std::abs(phi - s.phi_b), (y.tail(n) - s.theta).cwiseAbs().maxCoeff()});
    EXPECT_LT(y.head<2>().norm(), 1e-12) << "t " << s.t;  // no roll or pitch
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(ps.back().theta(0) * 180 / M_PI, -50.7, 0.1);  // CONVENTIONS.md: theta_1 at the end of Phase I
  RecordProperty("worst_rad", rnsim_test::sci(worst));
}

}  // namespace

namespace {

// Phase I in dynamic mode (CONVENTIONS.md's servo: joint accelerations d/dt(dtheta_ref) +
// (dtheta_ref - dtheta) / T_s with the exact feed-forward from a Dual pass of the law), the
// base from the angular rows of the spatial reduced equations:
// H~_w dw_b = -(H~_wm a + c~_w), with H~ and c~ from spatial::reducedDynamics (RNEA and
// CRBA, independent of the planar backend's Lagrangian row).
TEST(SpatialSimulation, CapturePhaseOneDynamicModeMatchesThePlanarBackend) {
  using rnsim::DualD;
  rnsim::Plan plan = rnsim::loadPlan(RNSIM_MODELS_DIR "/plans/capture.yaml");
  ASSERT_EQ(plan.options.mode, rnsim::SimMode::Dynamic);
  const rnsim::Phase& ph = plan.phases[0];
  std::vector<rnsim::Sample> ps;
  rnsim::Simulator(plan.model, plan.options).run(plan.theta0, plan.dtheta0, {ph}, [&](const rnsim::Sample& s) { ps.push_back(s); });

  const sp::Model m = sp::loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf");
  const sp::ModelTpl<DualD> dm = m.cast<DualD>();
  sp::Data d(m);
  sp::DataTpl<DualD> dd(dm);
  const int n = m.nj();
  rnsim::PlanarTermsTpl<DualD> dterms(n);
  rnsim::LawWorkspaceTpl<DualD> dws(n);
  rnsim::VectorXdual dcmd(n);
  Eigen::Matrix<DualD, 6, Eigen::Dynamic> Jr(6, m.nr());
  const Eigen::Matrix<DualD, 3, 1> g = Eigen::Matrix<DualD, 3, 1>::Zero();
  Eigen::Matrix<DualD, Eigen::Dynamic, 1> sd(4 + n), rd0 = Eigen::Matrix<DualD, Eigen::Dynamic, 1>::Zero(m.nr());
  // the planar terms in Dual from the spatial backend, positions seeded with their rates
  auto fill = [&](const Eigen::Ref<const Eigen::VectorXd>& y, bool seeded) {
    const Eigen::Vector4d qdot = sp::quaternionRate<double>(y.head<4>(), y.segment<3>(4 + n), 0.0);
    for (int i = 0; i < 4; ++i) sd(i) = DualD(y(i), seeded ? qdot(i) : 0.0);
    for (int k = 0; k < n; ++k) sd(4 + k) = DualD(y(4 + k), seeded ? y(7 + n + k) : 0.0);
    sp::reducedDynamics(dm, dd, sd, rd0, g);
    dterms.theta = sd.tail(n);
    dterms.Hw(0, 0) = dd.Ht(2, 2);
    dterms.Hwm = dd.Ht.block(2, 3, 1, n);
    dterms.x = sp::framePosition(dm, dd, dm.ee_frame).head<2>();
    sp::reducedFrameJacobian(dm, dd, dm.ee_frame, Jr);
    dterms.J = Jr.block(0, 3, 2, n);
  };
  Eigen::VectorXd y = Eigen::VectorXd::Zero(7 + 2 * n);
  y.head<4>() << 0, 0, 0, 1;
  y.segment(4, n) = plan.theta0;
  fill(y, false);
  rnsim::PlanarTerms terms(n);
  terms.theta = plan.theta0;
  terms.Hw(0, 0) = dterms.Hw(0, 0).v;
  for (int k = 0; k < n; ++k) {
    terms.Hwm(0, k) = dterms.Hwm(0, k).v;
    for (int r = 0; r < 2; ++r) terms.J(r, k) = dterms.J(r, k).v;
  }
  terms.x << dterms.x(0).v, dterms.x(1).v;
  const rnsim::PhaseState state = ph.law->begin(terms);
  Eigen::VectorXd cmd(n), ff(n), a(n), rd(m.nr());
  rnsim::Integrator integ(
      7 + 2 * n,
      [&](double t, const Eigen::Ref<const Eigen::VectorXd>& yy, Eigen::Ref<Eigen::VectorXd> yd) {
        fill(yy, true);
        ph.law->rates(dterms, state, DualD(t, 1.0), dws, dcmd);
        for (int k = 0; k < n; ++k) {
          cmd(k) = dcmd(k).v;
          ff(k) = dcmd(k).d;
        }
        const auto thd = yy.segment(7 + n, n);
        rnsim::servoAcceleration(cmd, ff, thd, plan.options.servo_time_constant, a);
        rd << yy.segment<3>(4 + n), thd;
        sp::reducedDynamics(m, d, yy.head(4 + n), rd, Eigen::Vector3d::Zero());
        const Eigen::Vector3d dwb =
            -d.Ht.topLeftCorner<3, 3>().llt().solve(d.Ht.topRightCorner(3, n) * a + d.ct.head<3>());
        yd.head<4>() = sp::quaternionRate<double>(yy.head<4>(), yy.segment<3>(4 + n), 1.0);
        yd.segment(4, n) = thd;
        yd.segment<3>(4 + n) = dwb;
        yd.tail(n) = a;
      },
      plan.options.integrator);
  integ.reset(0, y);
  double worst = 0;
  for (const rnsim::Sample& s : ps) {
    if (s.t > 0) integ.advance(s.t, y);
    const double phi = 2 * std::atan2(y(2), y(3));
    worst = std::max({worst, std::abs(phi - s.phi_b), (y.segment(4, n) - s.theta).cwiseAbs().maxCoeff()});
  }
  EXPECT_LT(worst, 1e-10);
  RecordProperty("worst_rad", rnsim_test::sci(worst));
}

}  // namespace

namespace {

// A random tree whose tool a joint moves, with at least 6 moving joints.
sp::Model movingTree(unsigned seed) {
  for (unsigned s = seed;; s += 1000) {
    sp::Model m = rnsim_test::randomTree(8, s);
    if (m.nj() < 6) continue;
    try {
      sp::frameABody(m, m.ee_frame);
      return m;
    } catch (const rnsim::ModelError&) {
    }
  }
}

// A rate-law phase's right-hand side: the computed torques it reports, fed to the
// articulated-body algorithm (an independent formulation), give back its accelerations.
TEST(SpatialSimulation, RatePhaseComputedTorquesRealiseTheServoAccelerations) {
  double worst = 0;
  for (unsigned r = 0; r < 5; ++r) {
    const sp::Model m = movingTree(r);
    const int n = m.nj();
    std::mt19937 g(r);
    std::uniform_real_distribution<double> u(-1, 1);
    sp::InitialState in;
    in.theta = Eigen::VectorXd::NullaryExpr(n, [&] { return u(g); });
    in.dtheta = Eigen::VectorXd::NullaryExpr(n, [&] { return 0.2 * u(g); });
    in.w_b = rnsim_test::draw3(u, g) * 0.01;
    sp::Simulator sim(m, sp::SimOptions{});
    const Eigen::VectorXd y0 = sim.initialState(in);
    sp::Data d(m);
    sp::SpatialTerms t(n);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
    q.segment(3, 4 + n) = y0.head(4 + n);
    sp::forwardKinematics(m, d, q);
    const Eigen::Vector3d com = sp::centerOfMass(m, d);
    sp::computeFloatingBaseTerms(m, d, y0.head(4 + n), com, rnsim::TaskFrame::Inertial, t);
    sp::FarTransposeLaw law;
    law.target = {rnsim::TaskFrame::Inertial, t.x + Eigen::Vector3d(0.1, -0.2, 0.1)};
    law.ramp_time = 1;
    sp::TorquePhase ph;
    ph.name = "ptp";
    ph.duration = 1;
    ph.law = sp::TorquePhase::Law::Rate;
    ph.rate_law = rnsim::makeLaw(law);
    Eigen::VectorXd yd(y0.size());
    sim.rhs(ph, y0, 0.4, y0, yd);
    const sp::Sample s = sim.sample(ph, 0.4, y0);
    Eigen::VectorXd tau_r(m.nr()), rd(m.nr());
    tau_r << Eigen::Vector3d::Zero(), s.tau;
    rd << y0.segment<3>(4 + n), y0.segment(7 + n, n);
    const Eigen::VectorXd rdd = sp::reducedForwardDynamicsAba(m, d, y0.head(4 + n), rd, com, tau_r);
    worst = std::max(worst, (rdd - yd.segment(4 + n, m.nr())).norm() / (1 + rdd.norm()));
  }
  EXPECT_LT(worst, 1e-10);
  RecordProperty("worst", rnsim_test::sci(worst));
}

// Rate phases on random trees: a phase whose ramped command starts at rest keeps the base
// still (the servo follows the exact feed-forward), so the attitude change is integration
// error (<= 1.4e-10 deg at rtol 1e-10, shrinking with the tolerance), and the angular
// momentum stays zero. Each law runs from rest in a run of its own: a phase that follows a
// moving one starts with the servo's transient (its joint-rate error leaves the reaction
// null space as the posture moves), which turns the base by up to 1.5e-6 deg on these
// robots whatever the tolerance.
TEST(SpatialSimulation, RatePhasesOnRandomTreesKeepTheBaseStill) {
  double worst_turn = 0, worst_L = 0;
  for (unsigned r = 0; r < 4; ++r) {
    const sp::Model m = movingTree(10 + r);
    const int n = m.nj();
    std::mt19937 g(r);
    std::uniform_real_distribution<double> u(-1, 1);
    sp::InitialState in;
    in.theta = Eigen::VectorXd::NullaryExpr(n, [&] { return u(g); });
    sp::Data d(m);
    sp::SpatialTerms tA(n);
    Eigen::VectorXd s0(4 + n);
    s0 << 0, 0, 0, 1, in.theta;
    sp::computeFloatingBaseTerms(m, d, s0, Eigen::Vector3d::Zero(), rnsim::TaskFrame::A, tA);
    sp::FarTransposeLaw far;
    far.target = {rnsim::TaskFrame::A, tA.x + Eigen::Vector3d(0.05, 0.05, -0.05)};
    far.ramp_time = 1;
    sp::SplitPtpLaw split;
    split.attitude_joints = rnsim::bestAttitudeJoints<3>(tA.Hwm);
    split.target = {rnsim::TaskFrame::A, tA.x + Eigen::Vector3d(-0.05, 0.02, 0.03)};
    split.ramp_time = 1;
    std::vector<sp::TorquePhase> phases(2);
    phases[0].name = "far";
    phases[0].rate_law = rnsim::makeLaw(far);
    phases[1].name = "split";
    phases[1].rate_law = rnsim::makeLaw(split);
    sp::SimOptions opt;
    opt.integrator.rtol = 1e-10;
    opt.integrator.atol = 1e-12;
    opt.output_dt = 0.1;
    for (sp::TorquePhase& ph : phases) {
      ph.duration = 2;
      ph.law = sp::TorquePhase::Law::Rate;
      const sp::SimResult res = sp::Simulator(m, opt).run(in, {ph});
      const sp::PhaseReport& p = res.phases.at(0);
      worst_turn = std::max(worst_turn, p.max_attitude_change_deg);
      worst_L = std::max(worst_L, p.max_L_drift / p.momentum_scale);
      EXPECT_LT(p.final_ee_error, 0.1) << p.name;
    }
  }
  EXPECT_LT(worst_turn, 1e-8);
  EXPECT_LT(worst_L, 1e-7);
  RecordProperty("worst_turn_deg", rnsim_test::sci(worst_turn));
}

// A rate law is refused in the full formulation (its servo uses the reduced equations).
TEST(SpatialSimulation, RatePhaseNeedsTheReducedFormulation) {
  const sp::Model m = movingTree(3);
  sp::SimOptions opt;
  opt.formulation = sp::Formulation::Full;
  sp::TorquePhase ph;
  ph.name = "ptp";
  ph.duration = 1;
  ph.law = sp::TorquePhase::Law::Rate;
  ph.rate_law = rnsim::makeLaw(sp::HoldLaw{});
  sp::InitialState in;
  in.theta = Eigen::VectorXd::Zero(m.nj());
  try {
    sp::Simulator(m, opt).run(in, {ph});
    ADD_FAILURE() << "no error";
  } catch (const rnsim::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("needs the reduced formulation"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

// The three-axis wheel law against its torque computed by hand at the phase start (the
// arm at rest, the base turning at w0): u = H~_w (-kd w0) + c~_w, A tau = -u - w0 x A h,
// tau = A^T (A A^T)^-1 (...); then, integrated, the base's rate follows the closed-form
// decay of e'' + kd e' + kp e = 0, no wheel saturates and the arm does not move.
TEST(SpatialSimulation, WheelAttitudePhaseMatchesTheHandComputedTorque) {
  const sp::Model m = sat7WithWheels();
  const int n = m.nj();
  sp::InitialState in;
  in.theta = (Eigen::VectorXd(n) << 0, 30, 0, -60, 0, 40, 0).finished() * M_PI / 180;
  in.w_b = Eigen::Vector3d(0.0002, -0.0001, 0.00015);  // within the 0.2 N m wheels: no saturation
  in.h = Eigen::Vector4d(0.5, -0.2, 0.1, 0.3);
  sp::TorquePhase ph;
  ph.name = "hold";
  ph.duration = 20;
  ph.law = sp::TorquePhase::Law::Rate;
  sp::RwAttitudeLaw law;
  for (int k = 0; k < n; ++k) law.joints.push_back(k);
  law.goal = in.theta;
  law.duration = 20;
  ph.rate_law = rnsim::makeLaw(law);
  ph.wheel_attitude = true;
  ph.wheel_gains.kp = 0.04;
  ph.wheel_gains.kd = 0.4;
  sp::SimOptions opt;
  opt.integrator.rtol = 1e-10;
  opt.integrator.atol = 1e-12;
  sp::Simulator sim(m, opt);
  const Eigen::VectorXd y0 = sim.initialState(in);
  const sp::Sample s0 = sim.sample(ph, 0.0, y0);
  // by hand
  sp::Data d(m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  q.segment(3, 4 + n) = y0.head(4 + n);
  sp::forwardKinematics(m, d, q);
  const Eigen::Vector3d g = sp::centerOfMass(m, d);
  Eigen::VectorXd rd = Eigen::VectorXd::Zero(m.nr());
  rd.head<3>() = in.w_b;
  sp::reducedDynamics(m, d, y0.head(4 + n), rd, g);
  const Eigen::Vector3d u = d.Ht.topLeftCorner<3, 3>() * (-0.4 * in.w_b) + d.ct.head<3>();
  Eigen::Matrix<double, 3, 4> A;
  for (int k = 0; k < 4; ++k) A.col(k) = m.wheels[k].axis;
  const Eigen::Vector4d tau = A.transpose() * (A * A.transpose()).inverse() * (-u - in.w_b.cross(A * in.h));
  EXPECT_LT((s0.tau_w - tau).norm(), 1e-12 * tau.norm()) << s0.tau_w.transpose() << " vs " << tau.transpose();
  // integrated: the base comes to rest near its start attitude, the arm stays
  std::vector<sp::Sample> samples;
  const sp::SimResult res = sim.run(in, {ph}, [&](const sp::Sample& s) { samples.push_back(s); });
  // closed loop e'' + 0.4 e' + 0.04 e = 0 (critically damped, a = 0.2 /s), e(0) = 0,
  // e'(0) = w0: w(t) = w0 (1 - a t) e^(-a t) (small angles: e' = w_b to first order)
  const double T = 20, a = 0.2;
  const Eigen::Vector3d w_expected = in.w_b * (1 - a * T) * std::exp(-a * T);
  EXPECT_LT((samples.back().w_b - w_expected).norm(), 1e-3 * w_expected.norm())
      << samples.back().w_b.transpose() << " vs " << w_expected.transpose();
  EXPECT_EQ(res.phases[0].wheel_saturation_time, 0.0);
  EXPECT_LT((samples.back().theta - in.theta).norm(), 1e-9);
  EXPECT_LT(res.phases[0].max_L_drift, 1e-9 * res.phases[0].momentum_scale);
  RecordProperty("start_torque_Nm", rnsim_test::sci(tau.norm()));
}

}  // namespace
