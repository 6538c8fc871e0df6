// The reactionless laws on spatial robots (issue 14's law tests): the spatial terms
// against the reduced equations and finite differences; at >= 200 random states of
// random trees with 6-10 moving joints every law's rates satisfy H~_wm theta_dot = 0;
// P_RNS is symmetric and idempotent with the RNS of dimension n - 3; the stall sets of
// eqs. (6) and (8) coincide (J_FAR^T dx = G (G^T G)^-1 J^^T dx); the Dual evaluation is
// the derivative along the motion; integrating the laws keeps the base still; eq. (4)'s
// secondary joint task stays in the part of the RNS the path leaves free; pose tasks (6 x n
// J_FAR: the angular rows against finite differences, every pose law reactionless and
// Dual-evaluable at >= 200 states, eq. (4) reaching a pose on 10-joint chains); the
// planar robot through the spatial laws gives the planar laws' rates.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "random_tree.hpp"
#include "rnsim/control/diagnostics.hpp"
#include "rnsim/control/laws.hpp"
#include "rnsim/control/rate_law.hpp"
#include "rnsim/io/urdf.hpp"
#include "rnsim/planar/terms.hpp"
#include "rnsim/spatial.hpp"

namespace sp = rnsim::spatial;
using rnsim::DualD;
using rnsim::TaskFrame;

namespace {

// A random tree with 6-10 moving joints (randomTree also makes fixed joints).
sp::Model randomRobot(unsigned seed) {
  for (unsigned s = seed;; s += 1000) {
    sp::Model m = rnsim_test::randomTree(7 + static_cast<int>(seed % 5), s);
    try {
      sp::frameABody(m, m.ee_frame);
    } catch (const rnsim::ModelError&) {
      continue;  // the tool sits on a body no joint moves
    }
    if (m.nj() >= 6 && m.nj() <= 10) return m;
  }
}

Eigen::VectorXd reducedPositions(const sp::Model& m, unsigned seed) {
  Eigen::VectorXd q, v;
  rnsim_test::randomState(m, seed, q, v);
  return q.tail(4 + m.nj());
}

// |H~_wm dtheta| relative to |H~_wm| |dtheta|
double reaction(const sp::SpatialTerms& t, const Eigen::VectorXd& dth) {
  return (t.Hwm * dth).norm() / (t.Hwm.norm() * dth.norm() + 1e-300);
}

// Every law at a state, built for that state's terms.
std::vector<std::shared_ptr<const sp::RateLaw>> lawsFor(const sp::SpatialTerms& ti, const sp::SpatialTerms& tA,
                                                        std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = ti.nj();
  const auto att = rnsim::bestAttitudeJoints<3>(ti.Hwm);
  std::vector<std::shared_ptr<const sp::RateLaw>> laws;
  sp::FarTransposeLaw far;
  far.target = {TaskFrame::Inertial, ti.x + 0.3 * rnsim_test::draw3(u, g)};
  const double kx = u(g), kz = u(g);
  far.K_v = Eigen::Vector3d(1 + kx * 0.5, 2, 3 + kz).asDiagonal();
  laws.push_back(rnsim::makeLaw(far));
  far.target = {TaskFrame::A, tA.x + 0.3 * rnsim_test::draw3(u, g)};
  laws.push_back(rnsim::makeLaw(far));
  sp::RnsPinvLaw pinv;
  pinv.target = {TaskFrame::Inertial, ti.x + 0.2 * rnsim_test::draw3(u, g)};
  pinv.damping = 0.05;
  laws.push_back(rnsim::makeLaw(pinv));
  pinv.posture = Eigen::VectorXd::Random(n);  // eq. (4) with the secondary joint task
  pinv.posture_gain = 0.8;
  laws.push_back(rnsim::makeLaw(pinv));
  sp::SplitPtpLaw split;
  split.attitude_joints = att;
  split.target = {TaskFrame::A, tA.x + 0.3 * rnsim_test::draw3(u, g)};
  split.ramp_time = 0;
  laws.push_back(rnsim::makeLaw(split));
  sp::JointQuinticLaw pd;
  pd.attitude_joints = att;
  for (int k = 0; k < n; ++k)
    if (std::find(att.begin(), att.end(), k) == att.end()) pd.joints.push_back(k);
  pd.goal = Eigen::VectorXd::Random(static_cast<Eigen::Index>(pd.joints.size()));
  pd.duration = 2;
  laws.push_back(rnsim::makeLaw(pd));
  sp::RnsJointPtpLaw jp;
  jp.goal = Eigen::VectorXd::Random(n);
  laws.push_back(rnsim::makeLaw(jp));
  return laws;
}

TEST(SpatialTerms, MatchTheReducedEquationsAndFiniteDifferences) {
  double worst_H = 0, worst_J = 0, worst_fd = 0;
  for (unsigned r = 0; r < 10; ++r) {
    const sp::Model m = randomRobot(r);
    sp::Data d(m), dref(m);
    const int n = m.nj();
    const Eigen::VectorXd s = reducedPositions(m, 100 + r);
    const Eigen::Vector3d g(0.3, -0.2, 0.1);
    sp::SpatialTerms ti(n), tA(n);
    sp::computeFloatingBaseTerms(m, d, s, g, TaskFrame::Inertial, ti);
    sp::computeFloatingBaseTerms(m, d, s, g, TaskFrame::A, tA);
    // H~ and J_v from the full reduced dynamics (CRBA, the Schur complement)
    sp::reducedDynamics(m, dref, s, Eigen::VectorXd::Zero(m.nr()), g);
    Eigen::Matrix<double, 6, Eigen::Dynamic> Jr(6, m.nr());
    sp::reducedFrameJacobian(m, dref, m.ee_frame, Jr);
    worst_H = std::max({worst_H, (ti.Hw - dref.Ht.topLeftCorner<3, 3>()).norm() / dref.Ht.norm(),
                        (ti.Hwm - dref.Ht.block(0, 3, 3, n)).norm() / dref.Ht.norm()});
    worst_J = std::max(worst_J, (ti.J - Jr.block(0, 3, 3, n)).norm() / Jr.norm());
    // finite differences of x in both frames (CoM fixed, attitude held: what J means)
    for (int k = 0; k < n; ++k) {
      const double h = 1e-6;
      Eigen::VectorXd sp_ = s, sm = s;
      sp_(4 + k) += h;
      sm(4 + k) -= h;
      for (TaskFrame f : {TaskFrame::Inertial, TaskFrame::A}) {
        sp::SpatialTerms a(n), b(n);
        sp::computeFloatingBaseTerms(m, d, sp_, g, f, a);
        sp::computeFloatingBaseTerms(m, d, sm, g, f, b);
        const Eigen::Vector3d fd = (a.x - b.x) / (2 * h);
        const Eigen::Vector3d an = (f == TaskFrame::Inertial ? ti : tA).J.col(k);
        worst_fd = std::max(worst_fd, (fd - an).norm() / (1 + an.norm()));
      }
    }
  }
  EXPECT_LT(worst_H, 1e-13);
  EXPECT_LT(worst_J, 1e-13);
  EXPECT_LT(worst_fd, 1e-8);
  RecordProperty("worst_fd", rnsim_test::sci(worst_fd));
}

TEST(SpatialLaws, EveryLawIsReactionlessAtRandomStatesOfRandomRobots) {
  int states = 0;
  double worst = 0, worst_P = 0, worst_stall = 0;
  std::mt19937 g(7);
  for (unsigned r = 0; r < 10; ++r) {
    const sp::Model m = randomRobot(r + 20);
    sp::Data d(m);
    const int n = m.nj();
    for (unsigned k = 0; k < 21; ++k, ++states) {
      const Eigen::VectorXd s = reducedPositions(m, 1000 * r + k);
      sp::SpatialTerms ti(n), tA(n);
      sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::Inertial, ti);
      sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::A, tA);
      sp::LawWorkspaceTpl<double> ws(n);
      // P_RNS: symmetric, idempotent, H~_wm P = 0, trace = dim RNS = n - 3
      Eigen::MatrixXd P(n, n);
      ASSERT_EQ(rnsim::rnsProjector(ti.Hwm, P), 3);
      worst_P = std::max({worst_P, (P - P.transpose()).norm(), (P * P - P).norm(),
                          (ti.Hwm * P).norm() / ti.Hwm.norm(), std::abs(P.trace() - (n - 3))});
      for (const auto& law : lawsFor(ti, tA, g)) {
        const sp::SpatialTerms& t = law->taskFrame() == TaskFrame::A ? tA : ti;
        const rnsim::PhaseState st = law->begin(t);
        Eigen::VectorXd dth(n);
        law->rates(t, st, 0.7, ws, dth);
        ASSERT_GT(dth.norm(), 0) << law->kind();
        const double e = reaction(ti, dth);
        EXPECT_LT(e, 1e-10) << law->kind() << " robot " << r << " state " << k;
        worst = std::max(worst, e);
      }
      // the stall sets of (6) and (8) coincide: J_FAR^T dx = G (G^T G)^-1 J^^T dx
      sp::SplitPtpLaw split;
      split.attitude_joints = rnsim::bestAttitudeJoints<3>(tA.Hwm);
      const Eigen::Matrix3Xd Jhat = split.taskJacobian(tA, ws);
      const Eigen::MatrixXd G = ws.G;
      sp::FarTransposeLaw far;
      const Eigen::Matrix3Xd Jfar = far.taskJacobian(tA, ws);
      const Eigen::Vector3d dx = Eigen::Vector3d::Random();
      const Eigen::VectorXd lhs = Jfar.transpose() * dx;
      const Eigen::VectorXd rhs = G * (G.transpose() * G).ldlt().solve(Jhat.transpose() * dx);
      worst_stall = std::max(worst_stall, (lhs - rhs).norm() / (lhs.norm() + 1e-300));
    }
  }
  EXPECT_GE(states, 200);
  EXPECT_LT(worst_P, 1e-12);
  EXPECT_LT(worst_stall, 1e-9);
  RecordProperty("states", std::to_string(states));
  RecordProperty("worst_relative_reaction", rnsim_test::sci(worst));
  RecordProperty("worst_stall_identity", rnsim_test::sci(worst_stall));
}

// The Dual evaluation (the servo's exact feed-forward) is the derivative of the command
// along the motion: against central differences of the double evaluation.
TEST(SpatialLaws, DualRatesAreTheDerivativeAlongTheMotion) {
  std::mt19937 g(3);
  double worst = 0;
  for (unsigned r = 0; r < 5; ++r) {
    const sp::Model m = randomRobot(r + 40);
    const sp::ModelTpl<DualD> dm = m.cast<DualD>();
    sp::Data d(m);
    sp::DataTpl<DualD> dd(dm);
    const int n = m.nj();
    const Eigen::VectorXd s = reducedPositions(m, 77 + r);
    const Eigen::VectorXd thd = Eigen::VectorXd::Random(n) * 0.3;
    const Eigen::Vector3d wb = Eigen::Vector3d::Random() * 0.1;
    auto at = [&](double e) {  // positions after time e along (w_b, theta_dot)
      Eigen::VectorXd se = s;
      se.head<4>() = sp::integrateQuaternion<double>(s.head<4>(), wb, e);
      se.tail(n) += e * thd;
      return se;
    };
    sp::SpatialTerms ti(n), tA(n);
    sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::Inertial, ti);
    sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::A, tA);
    Eigen::Matrix<DualD, Eigen::Dynamic, 1> sd(4 + n);
    const Eigen::Vector4d qd = sp::quaternionRate<double>(s.head<4>(), wb, 0.0);
    for (int i = 0; i < 4; ++i) sd(i) = DualD(s(i), qd(i));
    for (int k = 0; k < n; ++k) sd(4 + k) = DualD(s(4 + k), thd(k));
    for (const auto& law : lawsFor(ti, tA, g)) {
      const TaskFrame f = law->taskFrame();
      const rnsim::PhaseState st = law->begin(f == TaskFrame::A ? tA : ti);
      sp::SpatialTermsTpl<DualD> dt(n);
      sp::computeFloatingBaseTerms(dm, dd, sd, Eigen::Matrix<DualD, 3, 1>::Zero(), f, dt);
      sp::LawWorkspaceTpl<DualD> dws(n);
      rnsim::VectorXdual dcmd(n);
      const double t0 = 0.4;
      law->rates(dt, st, DualD(t0, 1.0), dws, dcmd);
      const double h = 1e-6;
      Eigen::VectorXd cp(n), cm(n);
      sp::LawWorkspaceTpl<double> ws(n);
      sp::SpatialTerms tp(n), tm(n);
      sp::computeFloatingBaseTerms(m, d, at(h), Eigen::Vector3d::Zero(), f, tp);
      sp::computeFloatingBaseTerms(m, d, at(-h), Eigen::Vector3d::Zero(), f, tm);
      law->rates(tp, st, t0 + h, ws, cp);
      law->rates(tm, st, t0 - h, ws, cm);
      const Eigen::VectorXd fd = (cp - cm) / (2 * h);
      Eigen::VectorXd an(n);
      for (int k = 0; k < n; ++k) an(k) = dcmd(k).d;
      const double e = (fd - an).norm() / (1 + an.norm());
      EXPECT_LT(e, 1e-6) << law->kind();
      worst = std::max(worst, e);
    }
  }
  RecordProperty("worst", rnsim_test::sci(worst));
}

// Integrated with zero angular momentum (w_b = -H~_w^-1 H~_wm theta_dot, RK4), the laws
// move the arm and the base does not turn.
TEST(SpatialLaws, IntegratedMotionLeavesTheBaseStill) {
  std::mt19937 g(11);
  double worst_w = 0, worst_angle = 0;
  for (unsigned r = 0; r < 4; ++r) {
    const sp::Model m = randomRobot(r + 60);
    sp::Data d(m);
    const int n = m.nj();
    const Eigen::VectorXd s0 = reducedPositions(m, 500 + r);
    sp::SpatialTerms ti(n), tA(n);
    sp::computeFloatingBaseTerms(m, d, s0, Eigen::Vector3d::Zero(), TaskFrame::Inertial, ti);
    sp::computeFloatingBaseTerms(m, d, s0, Eigen::Vector3d::Zero(), TaskFrame::A, tA);
    for (const auto& law : lawsFor(ti, tA, g)) {
      const TaskFrame f = law->taskFrame();
      const rnsim::PhaseState st = law->begin(f == TaskFrame::A ? tA : ti);
      sp::LawWorkspaceTpl<double> ws(n);
      sp::SpatialTerms t(n), tin(n);
      Eigen::VectorXd dth(n);
      // ds/dt = [quaternion rate of w_b, theta_dot]; returns |w_b|
      auto deriv = [&](double time, const Eigen::VectorXd& s, Eigen::Vector3d& wb) {
        sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), f, t);
        law->rates(t, st, time, ws, dth);
        wb = -t.Hw.ldlt().solve(t.Hwm * dth);
        worst_w = std::max(worst_w, wb.norm());
        return dth;
      };
      Eigen::VectorXd s = s0;
      const double dt = 2e-3;
      for (int step = 0; step < 500; ++step) {  // 1 s
        const double t0 = step * dt;
        Eigen::Vector3d w1, w2, w3, w4;
        const Eigen::VectorXd k1 = deriv(t0, s, w1);
        Eigen::VectorXd s2 = s;
        s2.tail(n) += 0.5 * dt * k1;
        s2.head<4>() = sp::integrateQuaternion<double>(s.head<4>(), w1, 0.5 * dt);
        const Eigen::VectorXd k2 = deriv(t0 + 0.5 * dt, s2, w2);
        Eigen::VectorXd s3 = s;
        s3.tail(n) += 0.5 * dt * k2;
        s3.head<4>() = sp::integrateQuaternion<double>(s.head<4>(), w2, 0.5 * dt);
        const Eigen::VectorXd k3 = deriv(t0 + 0.5 * dt, s3, w3);
        Eigen::VectorXd s4 = s;
        s4.tail(n) += dt * k3;
        s4.head<4>() = sp::integrateQuaternion<double>(s.head<4>(), w3, dt);
        const Eigen::VectorXd k4 = deriv(t0 + dt, s4, w4);
        s.tail(n) += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        s.head<4>() = sp::integrateQuaternion<double>(s.head<4>(), ((w1 + 2 * w2 + 2 * w3 + w4) / 6).eval(), dt);
      }
      const Eigen::Vector4d q0c(-s0(0), -s0(1), -s0(2), s0(3));  // conjugate of the start attitude
      const Eigen::Vector4d dq = sp::quaternionMultiply<double>(q0c, s.head<4>().eval());
      worst_angle = std::max(worst_angle, 2 * std::atan2(dq.head<3>().norm(), std::abs(dq(3))));
      EXPECT_GT((s - s0).tail(n).norm(), 1e-3) << law->kind() << ": the arm should move";
    }
  }
  EXPECT_LT(worst_w, 1e-10);
  EXPECT_LT(worst_angle, 1e-10);
  RecordProperty("worst_w_b_rad_s", rnsim_test::sci(worst_w));
  RecordProperty("worst_base_turn_rad", rnsim_test::sci(worst_angle));
}

// Eq. (4)'s secondary joint task N z, z = K_s (theta_s - theta) (the rates at the phase start,
// where the path's are 0), is reactionless, leaves the path alone (J_FAR N z = 0 without damping, = lambda^2 (J_FAR
// J_FAR^T + lambda^2)^-1 J_FAR z with it) and never drives the posture away (z^T N z >= 0),
// and is P_RNS z where the path takes nothing (a robot whose RNS is larger than the task).
TEST(SpatialLaws, SecondaryTaskStaysInTheFreePartOfTheRns) {
  int states = 0;
  double worst_react = 0, worst_path = 0, worst_damped = 0, min_descent = 1;
  for (unsigned r = 0; r < 10; ++r) {
    const sp::Model m = randomRobot(r + 80);
    sp::Data d(m);
    const int n = m.nj();
    for (unsigned k = 0; k < 20; ++k, ++states) {
      const Eigen::VectorXd s = reducedPositions(m, 3000 * r + k);
      sp::SpatialTerms t(n);
      sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::Inertial, t);
      sp::LawWorkspaceTpl<double> ws(n);
      for (double lambda : {0.0, 0.05}) {
        sp::RnsPinvLaw law;
        law.target = {TaskFrame::Inertial, t.x + Eigen::Vector3d(0.1, -0.2, 0.05)};
        law.damping = lambda;
        const rnsim::PhaseState st = law.begin(t);
        Eigen::VectorXd base(n), Nz(n);
        law.rates(t, st, 0.0, ws, base);  // at the phase start the path's rates are 0 ...
        EXPECT_EQ(base.norm(), 0.0);
        law.posture = Eigen::VectorXd::Random(n);
        law.posture_gain = 1.5;
        law.rates(t, st, 0.0, ws, Nz);  // ... so these are the secondary task's N z
        const Eigen::VectorXd z = 1.5 * (law.posture - t.theta);
        const Eigen::Matrix3Xd J = law.taskJacobian(t, ws);
        worst_react = std::max(worst_react, (t.Hwm * Nz).norm() / (t.Hwm.norm() * z.norm()));
        min_descent = std::min(min_descent, z.dot(Nz) / (z.squaredNorm() + 1e-300));
        Eigen::Matrix3d A = J * J.transpose();
        A.diagonal().array() += lambda * lambda;
        const Eigen::Vector3d expect = lambda * lambda * A.ldlt().solve(J * z);
        const double e = (J * Nz - expect).norm() / (J.norm() * z.norm());
        (lambda == 0 ? worst_path : worst_damped) = std::max(lambda == 0 ? worst_path : worst_damped, e);
      }
    }
  }
  EXPECT_GE(states, 200);
  EXPECT_LT(worst_react, 1e-10);
  EXPECT_LT(worst_path, 1e-10);
  EXPECT_LT(worst_damped, 1e-10);
  EXPECT_GE(min_descent, -1e-12);
  RecordProperty("worst_relative_reaction", rnsim_test::sci(worst_react));
  RecordProperty("worst_path_disturbance", rnsim_test::sci(worst_path));
}

TEST(SpatialLaws, AttitudeJointsAreChosenByTheConditionOfTheirBlock) {
  Eigen::Matrix<double, 3, 5> mwm;
  mwm << 1, 2, 0, 0.1, 1,  //
      0, 4, 1, 0.1, 0,      //
      0, 0, 3, 0.1, 0;
  double c = 0;
  const auto a = rnsim::bestAttitudeJoints<3>(mwm, &c);
  double best = 0;  // every triple by brute force
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j)
      for (int k = j + 1; k < 5; ++k) best = std::max(best, rnsim::attitudeBlockCondition<3>(mwm, {i, j, k}));
  EXPECT_DOUBLE_EQ(c, best);
  EXPECT_DOUBLE_EQ(rnsim::attitudeBlockCondition<3>(mwm, a), best);
  // joints 0 and 4 have the same column: their block is singular, eq. (7) refuses it
  EXPECT_EQ(rnsim::attitudeBlockCondition<3>(mwm, {0, 3, 4}), 0.0);
  Eigen::MatrixXd G(5, 2), gw(5, 3);
  try {
    rnsim::splitJointMap<3>(Eigen::Matrix3d::Identity(), mwm, {0, 3, 4}, G, gw);
    ADD_FAILURE() << "no error";
  } catch (const rnsim::ControlError& e) {
    EXPECT_NE(std::string(e.what()).find("block of H~_wm is singular"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rnsim::splitJointMap<3>(Eigen::Matrix3d::Identity(), mwm, {0, 0, 4}, G, gw), rnsim::ControlError);
  EXPECT_THROW(rnsim::splitJointMap<3>(Eigen::Matrix3d::Identity(), mwm, {0, 1, 5}, G, gw), rnsim::ControlError);
  // eq. (7) with a base rate: H~_w w_b + H~_wm dtheta = 0
  rnsim::splitJointMap<3>(Eigen::Matrix3d::Identity() * 2, mwm, a, G, gw);
  const Eigen::Vector3d wb(0.1, -0.2, 0.3);
  const Eigen::Vector2d free(0.5, -1.0);
  const Eigen::VectorXd dth = gw * wb + G * free;
  EXPECT_LT((2 * wb + mwm * dth).norm(), 1e-14);
  Eigen::VectorXd dth2(5);
  rnsim::splitJointRates<3>(Eigen::Matrix3d::Identity() * 2, mwm, a, free, wb, dth2);
  EXPECT_LT((dth - dth2).norm(), 1e-14);
}

// The paper's planar robot loaded as a spatial robot (all axes along z): H~_wm has rank 1
// (its x and y rows vanish), the projector and the transposed-FAR rates are the planar
// backend's.
TEST(SpatialLaws, PlanarRobotThroughTheSpatialLawsGivesThePlanarRates) {
  const sp::Model m = sp::loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf");
  const rnsim::Model pm = rnsim::loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf");
  rnsim::Data pd(pm);
  sp::Data d(m);
  const int n = m.nj();
  double worst = 0;
  for (unsigned k = 0; k < 20; ++k) {
    std::mt19937 g(k);
    std::uniform_real_distribution<double> u(-2, 2);
    const double phi = u(g);
    Eigen::VectorXd th(n);
    for (int i = 0; i < n; ++i) th(i) = u(g);
    Eigen::VectorXd s(4 + n);
    s << 0, 0, std::sin(phi / 2), std::cos(phi / 2), th;
    for (TaskFrame f : {TaskFrame::Inertial, TaskFrame::A}) {
      sp::SpatialTerms t3(n);
      sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), f, t3);
      rnsim::PlanarTerms t2(n);
      rnsim::computeFloatingBaseTerms(pm, pd, phi, th, Eigen::Vector2d::Zero(), f, t2);
      Eigen::MatrixXd P3(n, n), P2(n, n);
      EXPECT_EQ(rnsim::rnsProjector(t3.Hwm, P3), 1);
      rnsim::rnsProjector(t2.Hwm, P2);
      worst = std::max({worst, (P3 - P2).norm(), (t3.Hwm.row(2) - t2.Hwm).norm() / t2.Hwm.norm(),
                        (t3.J.topRows<2>() - t2.J).norm() / t2.J.norm()});
      sp::FarTransposeLaw l3;
      l3.target = {f, Eigen::Vector3d(t3.x(0) - 0.3, t3.x(1) + 0.2, t3.x(2))};
      rnsim::FarTransposeLaw l2;
      l2.target = {f, Eigen::Vector2d(t2.x(0) - 0.3, t2.x(1) + 0.2)};
      sp::LawWorkspaceTpl<double> w3(n);
      rnsim::LawWorkspace w2(n);
      Eigen::VectorXd r3(n), r2(n);
      l3.K_v.topLeftCorner<2, 2>() = l2.K_v;
      l3.rates(t3, {}, 0.0, w3, r3);
      l2.rates(t2, {}, 0.0, w2, r2);
      worst = std::max(worst, (r3 - r2).norm() / r2.norm());
    }
  }
  EXPECT_LT(worst, 1e-12);
  RecordProperty("worst", rnsim_test::sci(worst));
}

}  // namespace

// ---- pose tasks (task dimension 6: position and orientation) ----

namespace {

// R(theta) of the end-effector in frame f at s with one joint moved by h
Eigen::Matrix3d poseAt(const sp::Model& m, sp::Data& d, Eigen::VectorXd s, int k, double h, TaskFrame f) {
  s(4 + k) += h;
  sp::PoseTerms t(m.nj());
  sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), f, t);
  return t.R;
}

// A serial chain of n revolute joints with random axes on a 500 kg base (a random tree's
// tool rarely hangs below 6 joints, and a 6-D task needs them).
sp::Model randomChain(int n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(2.0, 20.0);
  sp::ModelBuilder b("chain", "base", 500.0, Eigen::Vector3d(0.1, -0.05, 0.02), rnsim_test::randomInertia(g, 150.0));
  for (int i = 1; i <= n; ++i) {
    sp::BodySpec s;
    s.name = "b" + std::to_string(i);
    s.parent = i == 1 ? "base" : "b" + std::to_string(i - 1);
    s.joint_name = "j" + std::to_string(i);
    s.joint = rnsim::JointType::Revolute;
    const double ox = u(g), oy = u(g);
    s.joint_origin = Eigen::Vector3d(ox, oy, 1.0) * 0.3;
    s.axis = rnsim_test::draw3(u, g).normalized();
    s.mass = mass(g);
    s.com = rnsim_test::draw3(u, g) * 0.15;
    s.inertia = rnsim_test::randomInertia(g, 0.05 * s.mass);
    b.addBody(s);
  }
  b.addFrame("tool", "b" + std::to_string(n), Eigen::Vector3d(0.1, 0, 0.2), sp::rpyToMatrix<double>(0.3, -0.2, 1.0));
  b.selectEndEffector("tool");
  return b.build();
}

// Every pose law at a state, for that state's terms.
std::vector<std::shared_ptr<const sp::PoseRateLaw>> poseLawsFor(const sp::PoseTerms& ti, const sp::PoseTerms& tA,
                                                                std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1, 1);
  auto offset = [&](const Eigen::Matrix<double, 6, 1>& x) {  // 0.2 m and about 0.3 rad away
    Eigen::Matrix<double, 6, 1> t;
    t.head<3>() = x.head<3>() + 0.2 * rnsim_test::draw3(u, g);
    const Eigen::Matrix3d R = sp::rotationVectorToMatrix<double>((0.3 * rnsim_test::draw3(u, g)).eval()) *
                              sp::rotationVectorToMatrix<double>(x.tail<3>().eval());
    t.tail<3>() = sp::matrixToRotationVector<double>(R);
    return t;
  };
  std::vector<std::shared_ptr<const sp::PoseRateLaw>> laws;
  sp::PoseFarTransposeLaw far;
  far.target = {TaskFrame::Inertial, offset(ti.x)};
  laws.push_back(rnsim::makeLaw(far));
  far.target = {TaskFrame::A, offset(tA.x)};
  laws.push_back(rnsim::makeLaw(far));
  sp::PoseRnsPinvLaw pinv;
  pinv.target = {TaskFrame::Inertial, offset(ti.x)};
  pinv.damping = 0.05;
  laws.push_back(rnsim::makeLaw(pinv));
  sp::PoseSplitPtpLaw split;
  split.attitude_joints = rnsim::bestAttitudeJoints<3>(ti.Hwm);
  split.target = {TaskFrame::A, offset(tA.x)};
  split.ramp_time = 0;
  laws.push_back(rnsim::makeLaw(split));
  return laws;
}

}  // namespace

// The pose terms: the position rows are the position terms', R is the frame's orientation,
// the angular rows match finite differences of R (base attitude held), in both frames.
TEST(SpatialPose, TermsMatchThePositionTermsAndFiniteDifferences) {
  double worst_rows = 0, worst_fd = 0;
  for (unsigned r = 0; r < 8; ++r) {
    const sp::Model m = randomRobot(r + 100);
    sp::Data d(m);
    const int n = m.nj();
    const Eigen::VectorXd s = reducedPositions(m, 40 + r);
    for (TaskFrame f : {TaskFrame::Inertial, TaskFrame::A}) {
      sp::SpatialTerms t3(n);
      sp::PoseTerms t6(n);
      sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), f, t3);
      sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), f, t6);
      worst_rows = std::max({worst_rows, (t6.x.head<3>() - t3.x).norm(), (t6.J.topRows<3>() - t3.J).norm(),
                             (sp::rotationVectorToMatrix<double>(t6.x.tail<3>().eval()) - t6.R).norm()});
      for (int k = 0; k < n; ++k) {
        const double h = 1e-6;
        const Eigen::Matrix3d dR = poseAt(m, d, s, k, h, f) * poseAt(m, d, s, k, -h, f).transpose();
        const Eigen::Vector3d fd = sp::matrixToRotationVector<double>(dR) / (2 * h);
        worst_fd = std::max(worst_fd, (fd - t6.J.bottomRows<3>().col(k)).norm() / (1 + fd.norm()));
      }
    }
  }
  EXPECT_LT(worst_rows, 1e-13);
  EXPECT_LT(worst_fd, 1e-8);
  // the orientation error of a turn about z by 0.4 rad is 0.4 z
  const Eigen::Matrix3d R = sp::rotationVectorToMatrix<double>(Eigen::Vector3d(0.1, -0.3, 0.2));
  const Eigen::Matrix3d Rd = sp::rotationVectorToMatrix<double>(Eigen::Vector3d(0, 0, 0.4)) * R;
  EXPECT_LT((rnsim::orientationError<double>(Rd, R) - Eigen::Vector3d(0, 0, 0.4)).norm(), 1e-15);
}

// Every pose law at >= 200 random states: reactionless (H~_wm theta_dot = 0), its Dual
// evaluation the derivative along the motion, and the stall sets of (6) and (8) coincide.
TEST(SpatialPose, PoseLawsAreReactionlessAndDualEvaluable) {
  int states = 0;
  double worst = 0, worst_dual = 0, worst_stall = 0;
  std::mt19937 g(17);
  for (unsigned r = 0; r < 10; ++r) {
    const sp::Model m = randomRobot(r + 120);
    const sp::ModelTpl<DualD> dm = m.cast<DualD>();
    sp::Data d(m);
    sp::DataTpl<DualD> dd(dm);
    const int n = m.nj();
    for (unsigned k = 0; k < 21; ++k, ++states) {
      const Eigen::VectorXd s = reducedPositions(m, 5000 * r + k);
      sp::PoseTerms ti(n), tA(n);
      sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::Inertial, ti);
      sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::A, tA);
      sp::PoseWorkspaceTpl<double> ws(n);
      const Eigen::VectorXd thd = Eigen::VectorXd::Random(n) * 0.3;
      Eigen::Matrix<DualD, Eigen::Dynamic, 1> sd(4 + n);
      for (int i = 0; i < 4; ++i) sd(i) = DualD(s(i), 0.0);  // base attitude held
      for (int j = 0; j < n; ++j) sd(4 + j) = DualD(s(4 + j), thd(j));
      for (const auto& law : poseLawsFor(ti, tA, g)) {
        const TaskFrame f = law->taskFrame();
        const sp::PoseTerms& t = f == TaskFrame::A ? tA : ti;
        const rnsim::PhaseState st = law->begin(t);
        Eigen::VectorXd dth(n);
        law->rates(t, st, 0.7, ws, dth);
        ASSERT_GT(dth.norm(), 0) << law->kind();
        const double e = (ti.Hwm * dth).norm() / (ti.Hwm.norm() * dth.norm());
        EXPECT_LT(e, 1e-10) << law->kind() << " robot " << r << " state " << k;
        worst = std::max(worst, e);
        if (k % 5) continue;  // the Dual check at every fifth state
        sp::PoseTermsTpl<DualD> dt(n);
        sp::computeFloatingBaseTerms(dm, dd, sd, Eigen::Matrix<DualD, 3, 1>::Zero(), f, dt);
        sp::PoseWorkspaceTpl<DualD> dws(n);
        rnsim::VectorXdual dcmd(n);
        law->rates(dt, st, DualD(0.7, 1.0), dws, dcmd);
        const double h = 1e-6;
        Eigen::VectorXd sp_ = s, sm = s, cp(n), cm(n);
        sp_.tail(n) += h * thd;
        sm.tail(n) -= h * thd;
        sp::PoseTerms tp(n), tm(n);
        sp::computeFloatingBaseTerms(m, d, sp_, Eigen::Vector3d::Zero(), f, tp);
        sp::computeFloatingBaseTerms(m, d, sm, Eigen::Vector3d::Zero(), f, tm);
        law->rates(tp, st, 0.7 + h, ws, cp);
        law->rates(tm, st, 0.7 - h, ws, cm);
        Eigen::VectorXd an(n);
        for (int j = 0; j < n; ++j) an(j) = dcmd(j).d;
        worst_dual = std::max(worst_dual, ((cp - cm) / (2 * h) - an).norm() / (1 + an.norm()));
      }
      sp::PoseSplitPtpLaw split;
      split.attitude_joints = rnsim::bestAttitudeJoints<3>(tA.Hwm);
      const Eigen::Matrix<double, 6, Eigen::Dynamic> Jhat = split.taskJacobian(tA, ws);
      const Eigen::MatrixXd G = ws.G;
      sp::PoseFarTransposeLaw far;
      const Eigen::Matrix<double, 6, Eigen::Dynamic> Jfar = far.taskJacobian(tA, ws);
      const Eigen::Matrix<double, 6, 1> dx = Eigen::Matrix<double, 6, 1>::Random();
      const Eigen::VectorXd lhs = Jfar.transpose() * dx;
      const Eigen::VectorXd rhs = G * (G.transpose() * G).ldlt().solve(Jhat.transpose() * dx);
      worst_stall = std::max(worst_stall, (lhs - rhs).norm() / (lhs.norm() + 1e-300));
    }
  }
  EXPECT_GE(states, 200);
  EXPECT_LT(worst_dual, 1e-6);
  EXPECT_LT(worst_stall, 1e-9);
  RecordProperty("worst_relative_reaction", rnsim_test::sci(worst));
  RecordProperty("worst_dual", rnsim_test::sci(worst_dual));
}

// Eq. (4) with a pose task on a 10-joint robot (RNS of dimension 7 >= 6): integrated with
// zero angular momentum (RK4), the end-effector reaches the target position and
// orientation along the straight line and the slerp while the base does not turn.
TEST(SpatialPose, ResolvedRatesReachAPoseWithoutTurningTheBase) {
  int robots = 0;
  for (unsigned seed = 0; robots < 3 && seed < 50; ++seed) {
    const sp::Model m = randomChain(10, 7000 + seed);
    sp::Data d(m);
    const int n = m.nj();
    const Eigen::VectorXd s0 = reducedPositions(m, 9 + seed);
    sp::PoseTerms t(n);
    sp::computeFloatingBaseTerms(m, d, s0, Eigen::Vector3d::Zero(), TaskFrame::Inertial, t);
    sp::PoseRnsPinvLaw law;
    law.path_time = 1.0;
    sp::PoseWorkspaceTpl<double> ws(n);
    {  // well-conditioned starts of the 6 x n J_FAR only
      const Eigen::Matrix<double, 6, Eigen::Dynamic> J = law.taskJacobian(t, ws);
      const Eigen::Matrix<double, 6, 6> A = J * J.transpose();
      const auto ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(A, Eigen::EigenvaluesOnly).eigenvalues();
      if (!(ev(0) > 1e-3 * ev(5))) continue;
    }
    ++robots;
    const Eigen::Matrix3d Rd = sp::rotationVectorToMatrix<double>(Eigen::Vector3d(0.08, -0.05, 0.06)) * t.R;
    law.target.position << t.x.head<3>() + Eigen::Vector3d(0.02, -0.01, 0.015), sp::matrixToRotationVector<double>(Rd);
    const rnsim::PhaseState st = law.begin(t);
    Eigen::VectorXd dth(n), s = s0;
    Eigen::Vector3d wb;
    double worst_w = 0;
    auto deriv = [&](double time, const Eigen::VectorXd& y) {
      sp::computeFloatingBaseTerms(m, d, y, Eigen::Vector3d::Zero(), TaskFrame::Inertial, t);
      law.rates(t, st, time, ws, dth);
      wb = -t.Hw.ldlt().solve(t.Hwm * dth);
      worst_w = std::max(worst_w, wb.norm());
      return dth;
    };
    const double dt = 2e-3;
    for (int step = 0; step < 750; ++step) {  // 1.5 s: the path and 0.5 s of hold (joints only: w_b ~ 0)
      const double t0 = step * dt;
      const Eigen::VectorXd k1 = deriv(t0, s);
      Eigen::VectorXd y = s;
      y.tail(n) += 0.5 * dt * k1;
      const Eigen::VectorXd k2 = deriv(t0 + 0.5 * dt, y);
      y = s;
      y.tail(n) += 0.5 * dt * k2;
      const Eigen::VectorXd k3 = deriv(t0 + 0.5 * dt, y);
      y = s;
      y.tail(n) += dt * k3;
      const Eigen::VectorXd k4 = deriv(t0 + dt, y);
      s.tail(n) += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    sp::computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::Inertial, t);
    const Eigen::Matrix<double, 6, 1> e = law.target.error(t);
    EXPECT_LT(e.head<3>().norm(), 1e-6) << "seed " << seed;
    EXPECT_LT(e.tail<3>().norm(), 1e-6) << "seed " << seed;
    EXPECT_LT(worst_w, 1e-10) << "seed " << seed;  // the base never turns: attitude held exactly
  }
  EXPECT_EQ(robots, 3);
}

// The report's task diagnostics: sigma_min and the manipulability are the smallest and the
// product of the singular values (an SVD), and 0 when the Jacobian loses rank.
TEST(SpatialDiagnostics, ManipulabilityIsTheProductOfTheSingularValues) {
  std::mt19937 g(5);
  std::normal_distribution<double> u;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 9);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 9; ++j) J(i, j) = u(g);
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
    EXPECT_NEAR(rnsim::manipulability<6>(J), sv.prod(), 1e-12 * sv.prod());
    EXPECT_NEAR(rnsim::smallestSingularValue<6>(J), sv(5), 1e-10 * sv(0));
    const Eigen::Matrix3Xd J3 = J.topRows<3>();
    const Eigen::VectorXd s3 = Eigen::JacobiSVD<Eigen::MatrixXd>(J3).singularValues();
    EXPECT_NEAR(rnsim::manipulability<3>(J3), s3.prod(), 1e-12 * s3.prod());
  }
  Eigen::Matrix3Xd flat = Eigen::Matrix3Xd::Random(3, 5);
  flat.row(2).setZero();  // a planar robot's z row
  EXPECT_EQ(rnsim::manipulability<3>(flat), 0.0);
  EXPECT_EQ(rnsim::smallestSingularValue<3>(flat), 0.0);
}
