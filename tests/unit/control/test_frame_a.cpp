// Defect 1 of the foundation issue: a target in frame {A} is driven with the Jacobian of
// ^A x_e itself. And the registry's reactionless joint-space PTP (rns_joint_ptp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fixtures.hpp"
#include "rnsim/control/registry.hpp"

using namespace rnsim;
using rnsim_test::randomVector;

namespace {
// ^A x_e at (phi_b, theta) with the system CoM at com: the end-effector relative to
// joint 1, in base axes.
Eigen::Vector2d endEffectorInA(const Model& m, double phi, const Eigen::VectorXd& theta, const Eigen::Vector2d& com) {
  Data d(m);
  Eigen::VectorXd r(m.nj() + 1);
  r << phi, theta;
  reducedKinematics(m, d, r, com);
  return inertialToA(d.ee, d.origin.col(m.frameABody()), phi);
}
}  // namespace

// The terms' {A} Jacobian equals central differences of ^A x_e(theta), at any base
// attitude and CoM (frame {A} moves with the base, so neither enters).
TEST(FrameA, JacobianIsThatOfTheEndEffectorInA) {
  std::mt19937 rng(101);
  for (const Model& m : {rnsim_test::paperModel(), rnsim_test::branchedModel()}) {
    const int n = m.nj();
    Data d(m);
    PlanarTerms terms(n);
    for (int trial = 0; trial < 30; ++trial) {
      const double phi = randomVector(rng, 1, -2, 2)(0);
      const Eigen::VectorXd theta = randomVector(rng, n, -2, 2);
      const Eigen::Vector2d com = randomVector(rng, 2, -1, 1);
      computeFloatingBaseTerms(m, d, phi, theta, com, TaskFrame::A, terms);
      EXPECT_LT((terms.x - endEffectorInA(m, phi, theta, com)).norm(), 1e-12);
      const double h = 1e-6;
      for (int k = 0; k < n; ++k) {
        Eigen::VectorXd tp = theta, tm = theta;
        tp(k) += h;
        tm(k) -= h;
        const Eigen::Vector2d fd = (endEffectorInA(m, phi, tp, com) - endEffectorInA(m, phi, tm, com)) / (2 * h);
        EXPECT_LT((terms.J.col(k) - fd).norm(), 1e-8) << m.name << " joint " << k;
      }
      // the inertial terms' Jacobian is another one (it carries the base translation)
      PlanarTerms ti(n);
      computeFloatingBaseTerms(m, d, phi, theta, com, TaskFrame::Inertial, ti);
      Eigen::Matrix2Xd rotated(2, n);
      for (int k = 0; k < n; ++k) rotated.col(k) = planar::rotate(phi, Eigen::Vector2d(terms.J.col(k)));
      EXPECT_GT((ti.J - rotated).norm(), 1e-3);
    }
  }
}

// Both PTP laws with an {A} target: the rate is the formula of eq. (6) / (8) with the
// finite-difference J_A and the {A} error.
TEST(FrameA, LawRatesUseTheFrameAJacobian) {
  std::mt19937 rng(102);
  const Model m = rnsim_test::paperModel();
  rnsim_test::LawProbe probe(m);
  const EndEffectorTarget tA{TaskFrame::A, Eigen::Vector2d(-0.3, 0.6)};
  for (int trial = 0; trial < 20; ++trial) {
    const double phi = randomVector(rng, 1, -1, 1)(0);
    const Eigen::VectorXd theta = randomVector(rng, 3, -2.5, 2.5);
    const double h = 1e-6;
    Eigen::Matrix<double, 2, 3> JA;
    for (int k = 0; k < 3; ++k) {
      Eigen::VectorXd tp = theta, tm = theta;
      tp(k) += h;
      tm(k) -= h;
      JA.col(k) = (endEffectorInA(m, phi, tp, probe.com) - endEffectorInA(m, phi, tm, probe.com)) / (2 * h);
    }
    const Eigen::Vector2d dx = tA.position - endEffectorInA(m, phi, theta, probe.com);
    const PlanarTerms& t = probe.termsAt(TaskFrame::A, theta, phi);
    Eigen::Matrix3d P;
    rnsProjector(t.Hwm, P);
    FarTransposeLaw far;
    far.target = tA;
    far.K_v = Eigen::Matrix2d::Identity() * 10;
    Eigen::VectorXd out;
    probe.rates(*makeLaw(far), {}, 5.0, theta, phi, out);
    const Eigen::Vector3d expect_far = P * JA.transpose() * (10 * dx);
    EXPECT_LT((out - expect_far).norm(), 1e-6 * (1 + expect_far.norm()));
    SplitPtpLaw split;
    split.target = tA;
    probe.rates(*makeLaw(split), {}, 5.0, theta, phi, out);  // after the alpha ramp
    Eigen::MatrixXd G(3, 2);
    Eigen::VectorXd gw(3);
    splitJointMap(t.Hw(0, 0), t.Hwm, 0, G, gw);
    const Eigen::Vector3d expect_split = G * (10.0 * (JA * G).transpose() * dx);
    EXPECT_LT((out - expect_split).norm(), 1e-6 * (1 + expect_split.norm()));
  }
}

// Along {A}-frame PTP runs in kinematic mode the {A} error never grows: V = |dx_A|^2 / 2
// has dV/dt = -dx^T J_A dtheta = -|P J_A^T K dx|^2 / K (6) or -K |J^^T dx|^2 (8) <= 0,
// because w_b = 0 (reactionless) and frame {A} moves with the base. Bound on an increase
// between samples: the integration error of the rates, rtol 1e-10 relative to |x_e| ~ 2 m,
// and round-off near convergence: 1e-9 m. Capture Phase IV (payload attached) and 60
// random cases.
TEST(FrameA, ErrorNeverIncreasesAlongPtpRuns) {
  const Model m = rnsim_test::paperModel();
  std::mt19937 rng(103);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), th3(0.3, 2.8), rad(0.05, 1.8);
  SimOptions o;
  o.mode = SimMode::Kinematic;
  o.integrator.method = Method::Bdf;
  o.integrator.rtol = 1e-10;
  o.integrator.atol = 1e-12;
  o.output_dt = 0.05;
  const double bound = 1e-9;
  int cases = 0;
  for (int trial = 0; trial < 61; ++trial) {
    const double th1 = ang(rng), th2 = ang(rng), th3_ = th3(rng);  // in order (arguments: unspecified)
    Eigen::Vector3d theta0(th1, th2, th3_);
    double a = ang(rng), r = rad(rng);
    Eigen::Vector2d goal(r * std::cos(a), r * std::sin(a));
    double payload = 0;
    if (trial == 0) {  // capture Phase IV: start posture of the paper's Phase IV, 10 kg captured
      theta0 = Eigen::Vector3d(29, 170, 10) * M_PI / 180;
      goal = Eigen::Vector2d(-0.2, -0.2);
      payload = 10;
    }
    for (bool split : {true, false}) {
      std::vector<Phase> ph(1);
      ph[0].name = "ptp";
      ph[0].duration = 15;
      ph[0].payload_mass = payload;
      if (split) {
        SplitPtpLaw l;
        l.target = {TaskFrame::A, goal};
        ph[0].law = makeLaw(l);
      } else {
        FarTransposeLaw l;
        l.target = {TaskFrame::A, goal};
        l.ramp_time = 2;
        ph[0].law = makeLaw(l);
      }
      Simulator sim(m, o);
      double prev = INFINITY, worst_increase = 0;
      try {
        sim.run(theta0, Eigen::Vector3d::Zero(), ph, [&](const Sample& s) {
          const double e = (s.ee_A - goal).norm();
          worst_increase = std::max(worst_increase, e - prev);
          prev = e;
        });
      } catch (const ControlError&) {
        continue;  // a start where the split joint cannot absorb the reaction
      }
      EXPECT_LE(worst_increase, bound) << (split ? "split" : "far") << " trial " << trial;
      ++cases;
    }
  }
  EXPECT_GE(cases, 100);
}

// The registry's rns_joint_ptp: dtheta = P_RNS K (theta_des - theta) on joints 2, 3 with
// joint 1 free. Reactionless (the base does not move), the posture error never increases,
// and (one joint free) it goes to zero.
TEST(RnsJointPtp, ReactionlessAndPostureErrorDecreasing) {
  const Model m = rnsim_test::paperModel();
  const ControllerSpec& spec = controller("rns_joint_ptp");
  ControllerParams p;
  p.spec = &spec;
  p.goal_joints = Eigen::Vector2d(100, 40);  // plan units: degrees; joint 1 free
  p.joint_lists["joints"] = {1, 2};
  p.numbers["gain"] = 2.0;
  std::vector<Phase> ph(1);
  ph[0].name = "joint";
  ph[0].duration = 20;
  ph[0].law = spec.make(p, m).law;
  ASSERT_EQ(ph[0].law->kind(), "rns_joint_ptp");
  const Eigen::Vector2d goal = Eigen::Vector2d(100, 40) * M_PI / 180;
  for (SimMode mode : {SimMode::Kinematic, SimMode::Dynamic}) {
    SimOptions o;
    o.mode = mode;
    o.integrator.rtol = 1e-11;
    o.integrator.atol = 1e-13;
    Simulator sim(m, o);
    double prev = INFINITY, worst_increase = 0, max_att = 0, first = -1, last = 0;
    sim.run(Eigen::Vector3d(0.3, 1.0, 1.2), Eigen::Vector3d::Zero(), ph, [&](const Sample& s) {
      const double e = (s.theta.tail(2) - goal).norm();
      if (first < 0) first = e;
      last = e;
      worst_increase = std::max(worst_increase, e - prev);
      prev = e;
      max_att = std::max(max_att, std::abs(s.phi_b));
    });
    // dynamic mode: the command steps from 0 to K P e at t = 0 (no ramp in this law) and
    // the servo's lag T_s lets the base turn by ~1e-5 rad; kinematic mode is exact
    EXPECT_LT(max_att, mode == SimMode::Kinematic ? 1e-12 : 1e-4) << simModeName(mode);
    EXPECT_LE(worst_increase, mode == SimMode::Kinematic ? 1e-10 : 1e-6) << simModeName(mode);
    EXPECT_LT(last, 1e-4 * first) << "with joint 1 free the goal of joints 2, 3 is reached";
  }
}
