// CVODE integration of the full and reduced models: conservation laws, agreement of the
// two formulations, the generalized Jacobian along a real motion, a closed-form case.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fixtures.hpp"
#include "rnsim/sim/integrator.hpp"
#include "rnsim/sim/systems.hpp"

using namespace rnsim;
using rnsim_test::randomVector;

namespace {

template <typename System>
Integrator makeIntegrator(System& sys, IntegratorOptions opt) {
  return Integrator(sys.size(), [&sys](double t, const auto& y, auto yd) { sys.rhs(t, y, yd); }, opt);
}

struct Invariants {
  Eigen::Vector2d p, com;
  double L, E;
};

Invariants invariants(const Model& m, const Eigen::VectorXd& y) {
  Data d(m);
  forwardKinematics(m, d, y.head(m.nq()));
  forwardVelocities(m, d, y.segment(m.nq(), m.nq()));
  return {linearMomentum(m, d), centerOfMass(m, d),
          angularMomentumAboutCom(m, d) + y(2 * m.nq()), kineticEnergy(m, d)};
}

}  // namespace

// Tolerances that reach the conservation bounds below over 100 s. Measured on the paper's
// robot: at rtol 1e-10 the angular momentum drifts 2-4e-8 (Adams) and 0.6-1.3e-7 (BDF)
// relative; Adams needs rtol 1e-12 and BDF 1e-13 for 1e-9. The drift falls in proportion
// to rtol, so it is integration error, not a modelling error.
IntegratorOptions conservationOptions(Method m) {
  IntegratorOptions opt;
  opt.method = m;
  opt.rtol = m == Method::Adams ? 1e-12 : 1e-13;
  opt.atol = 1e-14;
  return opt;
}

class Conservation : public ::testing::TestWithParam<Method> {};

TEST_P(Conservation, ZeroTorqueHundredSeconds) {
  std::mt19937 rng(21);
  for (const Model& m : {rnsim_test::paperModel(), rnsim_test::branchedModel()}) {
    FullSystem sys(m);
    Integrator integ = makeIntegrator(sys, conservationOptions(GetParam()));
    Eigen::VectorXd y = Eigen::VectorXd::Zero(sys.size());
    y.head(m.nq()) = randomVector(rng, m.nq(), -1, 1);
    y.segment(m.nq(), m.nq()) = randomVector(rng, m.nq(), -0.3, 0.3);
    const Invariants a = invariants(m, y);
    integ.reset(0, y);
    integ.setStopTime(100);
    integ.advance(100, y);
    const Invariants b = invariants(m, y);
    EXPECT_LT((b.p - a.p).norm(), 1e-9 * a.p.norm()) << m.name;
    EXPECT_LT(std::abs(b.L - a.L), 1e-9 * std::abs(a.L)) << m.name;
    EXPECT_LT(std::abs(b.E - a.E), 1e-8 * a.E) << m.name;
    // the CoM moves uniformly: x_G(100) = x_G(0) + 100 p / M
    EXPECT_LT((b.com - a.com - 100 * a.p / m.totalMass()).norm(), 1e-9) << m.name;
    EXPECT_GT(integ.stats().steps, 10);
  }
}

TEST_P(Conservation, WheelTorqueProfileKeepsTotalAngularMomentum) {
  const Model m = rnsim_test::paperModel();
  FullSystem sys(m, [](double t, const auto&, auto tau, double& trw) {
    trw = 0.8 * std::sin(0.7 * t);
    tau << 0.5 * std::cos(t), -0.3, 0.2 * std::sin(2 * t);
  });
  Integrator integ = makeIntegrator(sys, conservationOptions(GetParam()));
  Eigen::VectorXd y = Eigen::VectorXd::Zero(sys.size());
  y.segment(m.nq(), m.nq()) << 0.01, -0.02, 0.003, 0.05, -0.04, 0.02;
  y(2 * m.nq()) = 2.0;  // the wheel starts with some stored momentum
  const Invariants a = invariants(m, y);
  integ.reset(0, y);
  integ.advance(100, y);
  const Invariants b = invariants(m, y);
  EXPECT_LT(std::abs(b.L - a.L), 1e-9 * std::abs(a.L));
  EXPECT_LT((b.p - a.p).norm(), 1e-9 * a.p.norm());
  // the wheel did exchange momentum with the bodies
  EXPECT_GT(std::abs(y(2 * m.nq()) - 2.0), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Methods, Conservation, ::testing::Values(Method::Adams, Method::Bdf),
                         [](const auto& info) { return std::string(methodName(info.param)); });

TEST(Integration, FullAndReducedAgreeOverTwentySeconds) {
  std::mt19937 rng(22);
  for (const Model& m : {rnsim_test::paperModel(), rnsim_test::branchedModel()}) {
    const int nr = m.nj() + 1, nq = m.nq();
    const Eigen::Vector2d com(0.2, -0.1);
    auto torque = [](double t, const auto&, auto tau, double& trw) {
      trw = 0.3 * std::sin(t);
      for (int i = 0; i < tau.size(); ++i) tau(i) = std::cos(0.5 * t + i);
    };
    ReducedSystem red(m, com, torque);
    FullSystem full(m, torque);
    Eigen::VectorXd yr = Eigen::VectorXd::Zero(red.size());
    yr.head(nr) = randomVector(rng, nr, -1, 1);
    yr.segment(nr, nr) = randomVector(rng, nr, -0.1, 0.1);
    Data d(m);
    reducedDynamics(m, d, yr.head(nr), yr.segment(nr, nr), com);
    Eigen::VectorXd yf = Eigen::VectorXd::Zero(full.size());
    yf.head(nq) = d.q;
    yf.segment(nq, nq) = d.qd;
    IntegratorOptions opt;
    opt.rtol = 1e-12;
    opt.atol = 1e-13;
    Integrator ir = makeIntegrator(red, opt), ifu = makeIntegrator(full, opt);
    ir.reset(0, yr);
    ifu.reset(0, yf);
    for (double t = 5; t <= 20; t += 5) {
      ir.advance(t, yr);
      ifu.advance(t, yf);
      const Eigen::Vector2d xb = reducedKinematics(m, d, yr.head(nr), com);
      EXPECT_LT((yf.segment(2, nr) - yr.head(nr)).norm(), 1e-8) << m.name << " t=" << t;
      EXPECT_LT((yf.head(2) - xb).norm(), 1e-8) << m.name << " t=" << t;
      EXPECT_LT(std::abs(yf(2 * nq) - yr(2 * nr)), 1e-8);
    }
  }
}

TEST(Integration, GeneralizedJacobianAlongZeroMomentumMotion) {
  for (const Model& m : {rnsim_test::paperModel(), rnsim_test::branchedModel()}) {
    const int nr = m.nj() + 1, n = m.nj();
    const Eigen::Vector2d com(0, 0);
    ReducedSystem red(m, com, [](double t, const auto&, auto tau, double&) {
      for (int i = 0; i < tau.size(); ++i) tau(i) = 2 * std::sin(t + i);
    });
    Data d(m);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(red.size());
    y.head(nr) = Eigen::VectorXd::LinSpaced(nr, 0.2, 1.0);
    Eigen::VectorXd thd = Eigen::VectorXd::LinSpaced(n, 0.1, -0.1);
    reducedKinematics(m, d, y.head(nr), com);
    y(nr) = -(d.H.row(2).segment(3, n).dot(thd) -
              (d.H(0, 2) * d.H.row(0).segment(3, n).dot(thd) + d.H(1, 2) * d.H.row(1).segment(3, n).dot(thd)) / d.H(0, 0)) /
            (d.H(2, 2) - (d.H(0, 2) * d.H(0, 2) + d.H(1, 2) * d.H(1, 2)) / d.H(0, 0));
    y.segment(nr + 1, n) = thd;
    IntegratorOptions opt;
    opt.rtol = 1e-12;
    opt.atol = 1e-14;
    Integrator integ = makeIntegrator(red, opt);
    integ.reset(0, y);
    const double t = 3.0, h = 1e-4;
    Eigen::Vector2d e[2];
    Eigen::VectorXd ymid;
    integ.advance(t - h, y);
    reducedKinematics(m, d, y.head(nr), com);
    e[0] = d.ee;
    integ.advance(t, y);
    ymid = y;
    integ.advance(t + h, y);
    reducedKinematics(m, d, y.head(nr), com);
    e[1] = d.ee;
    reducedKinematics(m, d, ymid.head(nr), com);
    // the motion really has zero angular momentum, and J_gen predicts the EE velocity
    reducedDynamics(m, d, ymid.head(nr), ymid.segment(nr, nr), com);
    EXPECT_LT(std::abs(d.Ht.row(0).dot(ymid.segment(nr, nr))), 1e-9);
    const Eigen::Vector2d v = generalizedJacobian(m, d) * ymid.segment(nr + 1, n);
    EXPECT_LT((v - (e[1] - e[0]) / (2 * h)).norm(), 1e-6 * (1 + v.norm())) << m.name;
    EXPECT_GT(v.norm(), 1e-3);
  }
}

TEST(Integration, ClosedFormOneLinkBaseRotation) {
  const double Mb = 500, Ib = 40, mass = 30, l = 1.5, I1 = mass * l * l / 12;
  ModelBuilder b("one_link", "base", Mb, Eigen::Vector2d::Zero(), Ib);
  BodySpec s;
  s.name = "link"; s.parent = "base"; s.joint_name = "j"; s.joint = JointType::Revolute;
  s.mass = mass; s.com = Eigen::Vector2d(l / 2, 0); s.izz = I1;
  b.addBody(s).setEndEffector("link", Eigen::Vector2d(l, 0));
  const Model m = b.build();
  ReducedSystem red(m, Eigen::Vector2d::Zero(), [](double t, const auto&, auto tau, double&) { tau(0) = 5 * std::cos(t); });
  Integrator integ(red.size(), [&](double t, const auto& y, auto yd) { red.rhs(t, y, yd); }, {Method::Adams, 1e-11, 1e-13});
  Eigen::VectorXd y = Eigen::VectorXd::Zero(red.size());
  integ.reset(0, y);
  integ.advance(10, y);
  const double mu = Mb * mass / (Mb + mass);
  const double k = (I1 + mu * l * l / 4) / (Ib + I1 + mu * l * l / 4);
  EXPECT_GT(std::abs(y(1)), 0.1);
  EXPECT_NEAR(y(0), -k * y(1), 1e-9);
}

TEST(Integration, ErrorsCarryFlagNameAndTime) {
  const Model m = rnsim_test::paperModel();
  ReducedSystem red(m, Eigen::Vector2d::Zero());
  IntegratorOptions opt;
  opt.max_step = 1e-9;
  opt.max_num_steps = 100;
  Integrator integ = makeIntegrator(red, opt);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(red.size());
  y(red.size() / 2) = 0.1;
  integ.reset(0, y);
  try {
    integ.advance(1.0, y);
    FAIL() << "expected CV_TOO_MUCH_WORK";
  } catch (const IntegrationError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("CV_TOO_MUCH_WORK"), std::string::npos) << w;
    EXPECT_NE(w.find("t = "), std::string::npos) << w;
  }
  opt.rtol = -1;
  EXPECT_THROW(makeIntegrator(red, opt), IntegrationError);
  // an exception in the right-hand side is rethrown, not lost in C
  Integrator bad(3, [](double t, const auto& yy, auto yd) {
    if (t > 0.5) throw ControlError("boom at t > 0.5");
    yd = -yy;
  }, {});
  Eigen::VectorXd z = Eigen::VectorXd::Ones(3);
  bad.reset(0, z);
  EXPECT_THROW(bad.advance(1.0, z), ControlError);
}

namespace {

struct Trajectory {
  std::vector<Eigen::VectorXd> y;
  IntegratorStats stats;
};

// The paper robot under a smooth torque and wheel profile, sampled every 0.5 s for 20 s,
// restarted (CVodeReInit) at 10 s as a phase switch would.
Trajectory torqueDrivenRun(IntegratorOptions opt) {
  const Model m = rnsim_test::paperModel();
  FullSystem sys(m, [](double t, const auto&, auto tau, double& trw) {
    trw = 0.4 * std::sin(0.9 * t);
    tau << 0.5 * std::cos(t), -0.3 * std::sin(0.5 * t), 0.2 * std::sin(2 * t);
  });
  Integrator integ = makeIntegrator(sys, opt);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(sys.size());
  y.segment(m.nq(), m.nq()) << 0.01, -0.02, 0.003, 0.05, -0.04, 0.02;
  Trajectory out;
  integ.reset(0, y);
  for (int k = 1; k <= 40; ++k) {
    if (k == 21) integ.reset(10, y);
    integ.advance(0.5 * k, y);
    out.y.push_back(y);
  }
  out.stats = integ.stats();
  return out;
}

}  // namespace

// rnsim's vector operations (src/sim/small_vector.cpp) and dense LU (dense_lu.cpp) replace
// SUNDIALS' serial vector and SUNLinSol_Dense with the same arithmetic: every method and
// nonlinear solver gives bit-identical states and identical step counts with either.
TEST(Integration, RnsimKernelsAreBitIdenticalToSundials) {
  for (Method method : {Method::Adams, Method::Bdf})
    for (NonlinearSolver nls : {NonlinearSolver::FixedPoint, NonlinearSolver::Newton}) {
      IntegratorOptions opt;
      opt.method = method;
      opt.nonlinear_solver = nls;
      opt.rtol = 1e-10;
      opt.atol = 1e-12;
      opt.kernels = Kernels::Sundials;
      const Trajectory ref = torqueDrivenRun(opt);
      opt.kernels = Kernels::Rnsim;
      const Trajectory got = torqueDrivenRun(opt);
      const std::string what = integratorName(opt);
      ASSERT_EQ(got.y.size(), ref.y.size());
      for (size_t k = 0; k < ref.y.size(); ++k)
        ASSERT_TRUE((got.y[k].array() == ref.y[k].array()).all()) << what << " sample " << k;
      EXPECT_GT(ref.stats.steps, 100) << what;
      EXPECT_EQ(got.stats.steps, ref.stats.steps) << what;
      EXPECT_EQ(got.stats.rhs_evals, ref.stats.rhs_evals) << what;
      EXPECT_EQ(got.stats.error_test_failures, ref.stats.error_test_failures) << what;
      EXPECT_EQ(got.stats.jacobian_evals > 0, usesNewton(opt)) << what;
    }
}

// The same with row pivoting in the LU: y1' = -y1, y2' = k (y1 - y2) (k = 1000, stiff) has
// the Newton matrix [[1 + g, 0], [-g k, 1 + g k]] (g = gamma h), whose first column pivots
// on its second row once g (k - 1) > 1, i.e. at every step longer than ~1/k, which BDF
// takes once the fast mode has decayed.
TEST(Integration, RnsimDenseLuIsBitIdenticalWithPivoting) {
  const double k = 1000;
  auto run = [k](Kernels kernels) {
    IntegratorOptions opt;
    opt.method = Method::Bdf;
    opt.rtol = 1e-9;
    opt.atol = 1e-12;
    opt.kernels = kernels;
    Integrator integ(2, [k](double, const auto& y, auto yd) {
      yd(0) = -y(0);
      yd(1) = k * (y(0) - y(1));
    }, opt);
    Eigen::VectorXd y(2);
    y << 1, 0;
    integ.reset(0, y);
    std::vector<Eigen::VectorXd> out;
    for (int i = 1; i <= 20; ++i) {
      integ.advance(0.5 * i, y);
      out.push_back(y);
    }
    return std::make_pair(out, integ.stats());
  };
  const auto ref = run(Kernels::Sundials), got = run(Kernels::Rnsim);
  for (size_t i = 0; i < ref.first.size(); ++i)
    ASSERT_TRUE((got.first[i].array() == ref.first[i].array()).all()) << "sample " << i;
  EXPECT_EQ(got.second.steps, ref.second.steps);
  EXPECT_GT(ref.second.jacobian_evals, 0);
  // the exact solution y1 = e^-t, y2 = k / (k - 1) (e^-t - e^-kt): right, not just repeatable
  EXPECT_NEAR(ref.first[1](0), std::exp(-1.0), 1e-7);
  EXPECT_NEAR(ref.first[1](1), k / (k - 1) * std::exp(-1.0), 1e-7);
}

// nonlinear_solver: Newton lets Adams step past the fixed-point iteration's stability
// limit on a stiff system. y' = -k (y - cos t) with k = 1000 has the exact solution
// y = (k^2 cos t + k sin t) / (k^2 + 1) + C e^{-k t}; both solvers must reach it, and
// fixed-point iteration needs steps of order 1/k where Newton does not.
TEST(Integration, AdamsNewtonStepsPastTheFixedPointLimit) {
  const double k = 1000;
  auto run = [&](NonlinearSolver nls) {
    IntegratorOptions opt;
    opt.nonlinear_solver = nls;
    opt.rtol = 1e-8;
    opt.atol = 1e-10;
    Integrator integ(1, [k](double t, const auto& y, auto yd) { yd(0) = -k * (y(0) - std::cos(t)); }, opt);
    Eigen::VectorXd y(1);
    y(0) = 0;
    integ.reset(0, y);
    integ.advance(5, y);
    const double exact = (k * k * std::cos(5.0) + k * std::sin(5.0)) / (k * k + 1);
    EXPECT_NEAR(y(0), exact, 1e-7) << nonlinearSolverName(opt);
    return integ.stats();
  };
  const IntegratorStats fp = run(NonlinearSolver::FixedPoint), newton = run(NonlinearSolver::Newton);
  EXPECT_EQ(fp.jacobian_evals, 0);
  EXPECT_GT(newton.jacobian_evals, 0);
  EXPECT_LT(3 * newton.steps, fp.steps) << "fixed point " << fp.steps << " steps, Newton " << newton.steps;
}

TEST(Integration, IntegratorNamesTheSolverOnlyWhenNotTheDefault) {
  IntegratorOptions o;
  EXPECT_EQ(integratorName(o), "adams");
  o.nonlinear_solver = NonlinearSolver::Newton;
  EXPECT_EQ(integratorName(o), "adams+newton");
  o.method = Method::Bdf;
  EXPECT_EQ(integratorName(o), "bdf");
  o.nonlinear_solver = NonlinearSolver::FixedPoint;
  EXPECT_EQ(integratorName(o), "bdf+fixed_point");
  EXPECT_FALSE(usesNewton(o));
}
