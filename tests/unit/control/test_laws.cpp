// Quintic interpolation, wheel law, servo and the exact feed-forward derivative.
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "rnsim/control/servo.hpp"
#include "rnsim/control/wheel.hpp"
#include "rnsim/sim/simulator.hpp"

using namespace rnsim;

TEST(Quintic, BoundaryConditionsExact) {
  const Eigen::Vector3d x0(0.1, -2.0, 3.0), x1(1.7, 0.5, -1.0);
  const Quintic q(x0, x1, 4.0);
  Eigen::Vector3d p, v, a;
  q.evaluate(0.0, p, v, a);
  EXPECT_EQ(p, x0);
  EXPECT_EQ(v, Eigen::Vector3d::Zero());
  EXPECT_EQ(a, Eigen::Vector3d::Zero());
  q.evaluate(4.0, p, v, a);
  EXPECT_EQ(p, x1);
  EXPECT_EQ(v, Eigen::Vector3d::Zero());
  EXPECT_EQ(a, Eigen::Vector3d::Zero());
  // the interior polynomial itself also meets the conditions at the ends
  double s, ds, dds;
  quinticBlend(1.0 - 1e-300, s, ds, dds);
  EXPECT_DOUBLE_EQ(s, 1.0);
  quinticBlend(0.5, s, ds, dds);
  EXPECT_DOUBLE_EQ(s, 0.5);
  EXPECT_DOUBLE_EQ(ds, 1.875);  // peak velocity 15/8
  // velocity and acceleration are the derivatives of position (central differences)
  const double h = 1e-5;
  for (double t : {0.3, 1.1, 2.0, 3.7}) {
    Eigen::Vector3d pp, pm, vp, vm, tmp;
    q.evaluate(t, p, v, a);
    q.evaluate(t + h, pp, vp, tmp);
    q.evaluate(t - h, pm, vm, tmp);
    EXPECT_LT((v - (pp - pm) / (2 * h)).norm(), 1e-8);
    EXPECT_LT((a - (vp - vm) / (2 * h)).norm(), 1e-7);
  }
  EXPECT_EQ(quinticRamp(5.0, 2.0), 1.0);
  EXPECT_EQ(quinticRamp(0.0, 2.0), 0.0);
  EXPECT_EQ(quinticRamp(0.0, 0.0), 1.0);  // no ramp
}

TEST(Wheel, SaturatesAtLimitAndReportsIt) {
  WheelParams p;
  p.tau_max = 0.3;
  for (double ff : {-5.0, -0.31, -0.1, 0.0, 0.2, 0.29, 0.5, 7.0}) {
    const WheelCommand<double> c = wheelTorque(100.0, ff, 0.0, 0.0, p);
    EXPECT_LE(std::abs(c.tau), 0.3);
    EXPECT_EQ(c.saturated, std::abs(ff) > 0.3);
    EXPECT_EQ(c.unsaturated, ff);
  }
  // PD part: tau = -m~w (Kp phi + Kd w)
  const WheelCommand<double> c = wheelTorque(50.0, 0.0, 1e-3, -2e-3, WheelParams{});
  EXPECT_NEAR(c.tau, -50.0 * (1.0 * 1e-3 + 2.0 * -2e-3), 1e-15);
}

TEST(Servo, ComputedTorqueRealisesTheAcceleration) {
  const Model m = rnsim_test::paperModel();
  Data d(m);
  std::mt19937 rng(31);
  const Eigen::VectorXd r = rnsim_test::randomVector(rng, 4, -2, 2), rd = rnsim_test::randomVector(rng, 4, -0.5, 0.5);
  const Eigen::Vector3d a(0.3, -0.2, 0.7);
  reducedDynamics(m, d, r, rd, Eigen::Vector2d::Zero());
  Eigen::Vector3d tau;
  const double dwb = computedTorque(d.Ht, d.ct, 0.4, a, tau);
  reducedForwardDynamics(m, d, r, rd, Eigen::Vector2d::Zero(), 0.4, tau);
  EXPECT_LT((d.rdd.tail(3) - a).norm(), 1e-10);
  EXPECT_NEAR(d.rdd(0), dwb, 1e-12);
  Eigen::Vector3d acc;
  servoAcceleration(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(1, 1, 1), 0.02, acc);
  EXPECT_LT((acc - Eigen::Vector3d(0.1, 50, 100)).norm(), 1e-12);
}

namespace {
// d/dt of a law's command along (w_b, dtheta) by Dual numbers and by central differences.
void checkFeedForward(const std::shared_ptr<const RateLaw>& law, const Eigen::Vector3d& theta, double t) {
  rnsim_test::LawProbe probe(rnsim_test::paperModel());
  const double wb = 0.013, phi = 0.01;
  const Eigen::VectorXd thd = Eigen::Vector3d(0.2, -0.1, 0.3);
  const PhaseState st = probe.begin(*law, theta);
  VectorXdual out;
  probe.dualRates(*law, st, t, theta, phi, wb, thd, out);
  const double h = 1e-6;
  Eigen::VectorXd cp, cm;
  probe.rates(*law, st, t + h, theta + h * thd, phi + h * wb, cp);
  probe.rates(*law, st, t - h, theta - h * thd, phi - h * wb, cm);
  const Eigen::VectorXd fd = (cp - cm) / (2 * h);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(out(i).d, fd(i), 1e-7 * (1 + fd.norm())) << law->kind() << " joint " << i;
    EXPECT_NEAR(out(i).v, 0.5 * (cp(i) + cm(i)), 1e-6 * (1 + cp.norm()));
  }
}
}  // namespace

TEST(FeedForward, DualDerivativeMatchesFiniteDifferences) {
  const Eigen::Vector3d th(0.2, 1.3, 0.8);
  EndEffectorTarget tA{EndEffectorTarget::Frame::A, Eigen::Vector2d(-0.2, -0.2)};
  EndEffectorTarget tI{EndEffectorTarget::Frame::Inertial, Eigen::Vector2d(-0.174, 2.69)};
  SplitPtpLaw split;
  split.target = tA;
  checkFeedForward(makeLaw(split), th, 1.0);  // inside the alpha ramp
  FarTransposeLaw far;
  far.target = tI;
  far.ramp_time = 2.0;
  checkFeedForward(makeLaw(far), th, 0.7);
  RnsPinvLaw pinv;
  pinv.target = tI;
  pinv.path_time = 5;
  pinv.damping = 0.05;
  checkFeedForward(makeLaw(pinv), th, 2.0);
  JointQuinticLaw pd;
  pd.joints = {1, 2};
  pd.goal = Eigen::Vector2d(3.0, 0.0);
  pd.duration = 5.0;
  pd.attitude_joints = {0};
  checkFeedForward(makeLaw(pd), th, 1.5);
}

// The simulator's servo takes m~w, m~wm and c~w from the Dual pass of the command
// (c~w = d/dt(H~_w.) rdot, AD of H~) instead of reducedDynamics (c~ by the planar RNEA):
// two independent formulations of the same term, on the paper's robot and on a branched
// robot with prismatic and fixed joints.
TEST(Servo, AngularRowFromDualMatchesRneaTerms) {
  std::mt19937 rng(77);
  for (const Model& m : {rnsim_test::paperModel(), rnsim_test::branchedModel()}) {
    const ModelTpl<DualD> md = m.cast<DualD>();
    Data d(m);
    DataTpl<DualD> dd(md);
    const int nr = m.nj() + 1;
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd r = rnsim_test::randomVector(rng, nr, -3, 3);
      const Eigen::VectorXd rd = rnsim_test::randomVector(rng, nr, -1, 1);
      const Eigen::Vector2d com = rnsim_test::randomVector(rng, 2, -1, 1);
      reducedDynamics(m, d, r, rd, com);
      VectorXdual th(nr - 1);
      for (int j = 0; j + 1 < nr; ++j) th(j) = DualD(r(1 + j), rd(1 + j));
      PlanarTermsTpl<DualD> terms(nr - 1);
      computeFloatingBaseTerms(md, dd, DualD(r(0), rd(0)), th, Eigen::Matrix<DualD, 2, 1>(DualD(com.x()), DualD(com.y())),
                               TaskFrame::Inertial, terms);
      double mw = 0;
      Eigen::VectorXd mwm(nr - 1);
      const double cw = angularRowFromDual(dd.Ht, rd, mw, mwm);
      const double scale = d.Ht.norm() * (1 + rd.squaredNorm());
      EXPECT_NEAR(cw, d.ct(0), 1e-12 * scale) << m.name << " trial " << trial;
      EXPECT_NEAR(mw, d.Ht(0, 0), 1e-12 * scale);
      EXPECT_LT((mwm.transpose() - d.Ht.row(0).tail(nr - 1)).norm(), 1e-12 * scale);
    }
  }
}

// Simulator::rhs is what CVODE integrates. Kinematic mode: dtheta is the law's command and
// w_b follows from zero angular momentum (eq. 2). Dynamic mode: the state derivative
// satisfies the angular row of eq. (1) with c~ from the RNEA (no wheel torque here).
TEST(Simulator, RightHandSideInBothModes) {
  const Model m = rnsim_test::paperModel();
  std::mt19937 rng(81);
  for (SimMode mode : {SimMode::Kinematic, SimMode::Dynamic}) {
    SimOptions o;
    o.mode = mode;
    SplitPtpLaw split;
    split.target = {EndEffectorTarget::Frame::A, Eigen::Vector2d(-0.2, -0.2)};
    Phase ph;
    ph.name = "ptp";
    ph.duration = 10;
    ph.law = makeLaw(split);
    Simulator sim(m, o);
    const Eigen::Vector3d theta0(0.3, 1.2, 0.7);
    Eigen::VectorXd y = sim.startPhase(theta0, ph);
    ASSERT_EQ(y.size(), mode == SimMode::Kinematic ? 5 : 9);
    y.segment(1, 3) += rnsim_test::randomVector(rng, 3, -0.2, 0.2);  // off the start posture
    y(0) = 0.01;
    if (mode == SimMode::Dynamic) y.segment(5, 3) = rnsim_test::randomVector(rng, 3, -0.3, 0.3);
    Eigen::VectorXd yd(y.size());
    const double t = 1.3;  // inside the alpha ramp
    sim.rhs(t, y, yd);
    Data d(m);
    Eigen::Vector2d com;
    {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
      q.tail(3) = theta0;
      forwardKinematics(m, d, q);
      com = centerOfMass(m, d);
    }
    PlanarTerms terms(3);
    LawWorkspace ws(3);
    computeFloatingBaseTerms(m, d, y(0), Eigen::VectorXd(y.segment(1, 3)), com, ph.law->taskFrame(), terms);
    if (mode == SimMode::Kinematic) {
      Eigen::VectorXd cmd;
      ph.law->rates(terms, PhaseState(), t, ws, cmd);
      EXPECT_LT((yd.segment(1, 3) - cmd).norm(), 1e-14 * (1 + cmd.norm()));
      EXPECT_NEAR(yd(0), -d.Ht.row(0).tail(3).dot(cmd) / d.Ht(0, 0), 1e-14);
      EXPECT_EQ(yd(4), 0.0);  // no wheel torque
    } else {
      Eigen::Vector4d r, rd, rdd;
      r << y(0), y.segment(1, 3);
      rd << y(4), y.segment(5, 3);
      rdd << yd(4), yd.segment(5, 3);
      reducedDynamics(m, d, r, rd, com);
      EXPECT_LT((yd.head(4) - Eigen::Vector4d(y(4), y(5), y(6), y(7))).norm(), 1e-15);
      EXPECT_NEAR(d.Ht.row(0).dot(rdd) + d.ct(0), 0.0, 1e-10 * d.Ht.norm());
    }
  }
}
