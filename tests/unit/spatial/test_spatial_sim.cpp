// The spatial simulator: conservation over 100 s (torque-free, internal joint torques,
// wheel torques), the full and the reduced formulations against each other, momentum
// across a capture, a closed-form two-body rotation, the planar robot against the
// planar backend.
#include <gtest/gtest.h>

#include "random_tree.hpp"
#include "rnsim/io/urdf.hpp"
#include "rnsim/sim/simulator.hpp"
#include "rnsim/sim/spatial_simulator.hpp"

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
