// Full-model algorithms: mass matrix, velocity terms, Jacobians, momentum, energy.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <limits>

#include "fixtures.hpp"

using namespace rnsim;
using rnsim_test::randomVector;

namespace {

// c_i = sum_jk (dH_ij/dq_k - 1/2 dH_jk/dq_i) qd_j qd_k, with dH/dq by central differences.
Eigen::VectorXd christoffel(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const int nq = m.nq();
  const double h = 1e-6;
  std::vector<Eigen::MatrixXd> dH(nq);
  Data d(m);
  for (int k = 0; k < nq; ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp(k) += h;
    qm(k) -= h;
    forwardKinematics(m, d, qp);
    const Eigen::MatrixXd Hp = massMatrix(m, d);
    forwardKinematics(m, d, qm);
    const Eigen::MatrixXd Hm = massMatrix(m, d);
    dH[k] = (Hp - Hm) / (2 * h);
  }
  Eigen::VectorXd c = Eigen::VectorXd::Zero(nq);
  for (int i = 0; i < nq; ++i)
    for (int j = 0; j < nq; ++j)
      for (int k = 0; k < nq; ++k) c(i) += (dH[k](i, j) - 0.5 * dH[i](j, k)) * qd(j) * qd(k);
  return c;
}

}  // namespace

TEST(Dynamics, MassMatrixSymmetricPositiveDefinite) {
  std::mt19937 rng(1);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m);
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd q = randomVector(rng, m.nq(), -3, 3);
      forwardKinematics(m, d, q);
      const Eigen::MatrixXd H = massMatrix(m, d);
      EXPECT_LT((H - H.transpose()).norm(), 1e-12 * H.norm()) << m.name;
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
      EXPECT_GT(es.eigenvalues().minCoeff(), 0.0) << m.name;
      EXPECT_NEAR(H(0, 0), m.totalMass(), 1e-12);
    }
  }
}

TEST(Dynamics, KineticEnergyMatchesBodySum) {
  std::mt19937 rng(2);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m);
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd q = randomVector(rng, m.nq(), -3, 3);
      const Eigen::VectorXd qd = randomVector(rng, m.nq(), -1, 1);
      forwardKinematics(m, d, q);
      forwardVelocities(m, d, qd);
      massMatrix(m, d);
      const double T_body = kineticEnergy(m, d);
      const double T_H = 0.5 * qd.dot(d.H * qd);
      EXPECT_NEAR(T_H, T_body, 1e-12 * T_body) << m.name;
    }
  }
}

TEST(Dynamics, NonlinearEffectsMatchChristoffelForm) {
  std::mt19937 rng(3);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m);
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::VectorXd q = randomVector(rng, m.nq(), -3, 3);
      const Eigen::VectorXd qd = randomVector(rng, m.nq(), -1, 1);
      forwardKinematics(m, d, q);
      forwardVelocities(m, d, qd);
      const Eigen::VectorXd c = nonlinearEffects(m, d);
      const Eigen::VectorXd cf = christoffel(m, q, qd);
      EXPECT_LT((c - cf).norm(), 1e-6 * std::max(1.0, cf.norm())) << m.name << "\n" << c.transpose() << "\n" << cf.transpose();
    }
  }
}

TEST(Dynamics, PointJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(4);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m);
    const Eigen::VectorXd q = randomVector(rng, m.nq(), -3, 3);
    forwardKinematics(m, d, q);
    const Eigen::MatrixXd J = endEffectorJacobian(m, d);
    const Eigen::MatrixXd Jb = bodyJacobian(m, d, m.nb() - 1);
    const double h = 1e-6;
    for (int k = 0; k < m.nq(); ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp(k) += h;
      qm(k) -= h;
      forwardKinematics(m, d, qp);
      const Eigen::Vector2d ep = d.ee, cp = d.com.col(m.nb() - 1);
      const double ap = d.angle(m.nb() - 1);
      forwardKinematics(m, d, qm);
      EXPECT_LT((J.col(k) - (ep - d.ee) / (2 * h)).norm(), 1e-8) << m.name << " dof " << k;
      EXPECT_LT((Jb.col(k).head<2>() - (cp - d.com.col(m.nb() - 1)) / (2 * h)).norm(), 1e-8);
      EXPECT_NEAR(Jb(2, k), (ap - d.angle(m.nb() - 1)) / (2 * h), 1e-8);
    }
  }
}

TEST(Dynamics, MomentaFromJacobiansAndMassMatrix) {
  // The base rows of H qdot are the linear momentum and the angular momentum about the
  // base origin: two independent computations of the same quantities.
  std::mt19937 rng(5);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m);
    const Eigen::VectorXd q = randomVector(rng, m.nq(), -3, 3);
    const Eigen::VectorXd qd = randomVector(rng, m.nq(), -1, 1);
    forwardKinematics(m, d, q);
    forwardVelocities(m, d, qd);
    massMatrix(m, d);
    const Eigen::VectorXd hq = d.H * qd;
    const Eigen::Vector2d p = linearMomentum(m, d);
    EXPECT_NEAR(hq(0), p(0), 1e-10 * (1 + p.norm()));
    EXPECT_NEAR(hq(1), p(1), 1e-10 * (1 + p.norm()));
    const double L0 = angularMomentum(m, d, d.origin.col(0));
    EXPECT_NEAR(hq(2), L0, 1e-10 * (1 + std::abs(L0)));
  }
}

// forwardDynamics against Lagrange's equations evaluated without H or c: the kinetic
// energy T(q, qd) summed body by body (kineticEnergy), its partial derivatives by central
// differences (exact in qd: T is quadratic there), and d/dt(dT/dqd) by central differences
// along the computed motion. Q = d/dt(dT/dqd) - dT/dq must be [0, 0, tau_rw, tau_m].
TEST(Dynamics, ForwardDynamicsSatisfiesLagrangeEquations) {
  std::mt19937 rng(6);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m);
    const int nq = m.nq();
    const Eigen::VectorXd q = randomVector(rng, nq, -3, 3);
    const Eigen::VectorXd qd = randomVector(rng, nq, -1, 1);
    const Eigen::VectorXd tau = randomVector(rng, m.nj(), -5, 5);
    const double trw = 0.7;
    const Eigen::VectorXd qdd = forwardDynamics(m, d, q, qd, trw, tau);
    Data e(m);
    auto T = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
      forwardKinematics(m, e, qq);
      forwardVelocities(m, e, vv);
      return kineticEnergy(m, e);
    };
    auto dTdqd = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv, int i) {
      const double h = 1e-3;
      Eigen::VectorXd vp = vv, vm = vv;
      vp(i) += h;
      vm(i) -= h;
      return (T(qq, vp) - T(qq, vm)) / (2 * h);
    };
    Eigen::VectorXd Q(nq), expected = Eigen::VectorXd::Zero(nq);
    expected(2) = trw;
    expected.tail(m.nj()) = tau;
    const double h = 1e-4;
    for (int i = 0; i < nq; ++i) {
      const Eigen::VectorXd qp = q + h * qd + 0.5 * h * h * qdd, qm = q - h * qd + 0.5 * h * h * qdd;
      const double ddt = (dTdqd(qp, qd + h * qdd, i) - dTdqd(qm, qd - h * qdd, i)) / (2 * h);
      Eigen::VectorXd q1 = q, q2 = q;
      q1(i) += h;
      q2(i) -= h;
      Q(i) = ddt - (T(q1, qd) - T(q2, qd)) / (2 * h);
    }
    EXPECT_LT((Q - expected).norm(), 1e-5 * (1 + expected.norm())) << m.name << ": Q = " << Q.transpose();
  }
}

// Two independent forward dynamics: the articulated-body algorithm (planar spatial
// algebra, never forms H) against the mass matrix + RNEA + Cholesky, on a branched tree
// with prismatic and fixed joints and on chains up to 48 links.
TEST(Dynamics, ArticulatedBodyMatchesMassMatrixForwardDynamics) {
  std::mt19937 rng(61);
  std::vector<Model> ms = rnsim_test::testModels();
  ms.push_back(planarChain(24));
  ms.push_back(planarChain(48));
  for (const Model& m : ms) {
    Data d(m), a(m);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = randomVector(rng, m.nq(), -3, 3);
      const Eigen::VectorXd qd = randomVector(rng, m.nq(), -1, 1);
      const Eigen::VectorXd tau = randomVector(rng, m.nj(), -5, 5);
      const double trw = randomVector(rng, 1, -1, 1)(0);
      const Eigen::VectorXd ref = forwardDynamics(m, d, q, qd, trw, tau);
      const Eigen::VectorXd qdd = forwardDynamicsAba(m, a, q, qd, trw, tau);
      EXPECT_LT((qdd - ref).norm(), 1e-10 * (1 + ref.norm())) << m.name << " trial " << trial;
    }
  }
}

// The O(n) base rows (what the laws use) against the full composite-rigid-body H.
TEST(Dynamics, MassMatrixBaseRowsMatchFullMatrix) {
  std::mt19937 rng(63);
  for (const Model& m : rnsim_test::testModels()) {
    Data full(m), rows(m);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = randomVector(rng, m.nq(), -3, 3);
      forwardKinematics(m, full, q);
      massMatrix(m, full);
      forwardKinematics(m, rows, q);
      rows.H.setConstant(std::numeric_limits<double>::quiet_NaN());
      massMatrixBaseRows(m, rows);
      EXPECT_LT((rows.H.topRows<3>() - full.H.topRows<3>()).norm(), 1e-12 * full.H.norm()) << m.name;
      EXPECT_LT((rows.H.leftCols<3>() - full.H.leftCols<3>()).norm(), 1e-12 * full.H.norm()) << m.name;
    }
  }
}

// Defect 9 of the foundation issue: wrong argument sizes are ArgumentErrors naming the
// function and the argument, never out-of-bounds reads.
TEST(ArgumentChecks, WrongSizesThrowNamedErrors) {
  const Model m = rnsim_test::paperModel();
  Data d(m);
  const Model other = planarChain(5);
  Data d_other(other);
  auto expectError = [](auto&& f, const std::string& needle) {
    try {
      f();
      ADD_FAILURE() << "no ArgumentError for " << needle;
    } catch (const ArgumentError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError([&] { forwardKinematics(m, d, Eigen::VectorXd::Zero(5)); }, "forwardKinematics: argument 'q' has size 5, expected 6");
  expectError([&] { forwardKinematics(m, d_other, Eigen::VectorXd::Zero(6)); }, "forwardKinematics: argument 'data (bodies)'");
  forwardKinematics(m, d, Eigen::VectorXd::Zero(6));
  expectError([&] { forwardVelocities(m, d, Eigen::VectorXd::Zero(4)); }, "forwardVelocities: argument 'qd'");
  expectError([&] { forwardDynamics(m, d, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), 0.0, Eigen::VectorXd::Zero(2)); },
              "forwardDynamics: argument 'tau_m' has size 2, expected 3");
  expectError([&] { forwardDynamicsAba(m, d, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(3), 0.0, Eigen::VectorXd::Zero(3)); },
              "forwardDynamicsAba: argument 'qd'");
  expectError([&] { reducedKinematics(m, d, Eigen::VectorXd::Zero(3), Eigen::Vector2d::Zero()); }, "reducedKinematics: argument 'r'");
  expectError([&] { reducedKinematics(m, d, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(3)); }, "argument 'com'");
  expectError([&] { reducedDynamics(m, d, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(2), Eigen::Vector2d::Zero()); },
              "reducedDynamics: argument 'rd'");
  expectError([&] { reducedForwardDynamicsAba(m, d, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(4), Eigen::Vector2d::Zero(), 0.0,
                                              Eigen::VectorXd::Zero(4)); }, "argument 'tau_m'");
  Eigen::MatrixXd P(2, 2);
  expectError([&] { rnsProjector(Eigen::RowVector3d(1, 2, 3), P); }, "rnsProjector: argument 'P (rows)'");
  Eigen::MatrixXd G(3, 3);
  Eigen::VectorXd gw(3);
  expectError([&] { splitJointMap(1.0, Eigen::RowVector3d(1, 2, 3), 0, G, gw); }, "splitJointMap: argument 'G (cols)'");
  PlanarTerms terms(2);
  expectError([&] { computeFloatingBaseTerms(m, d, 0.0, Eigen::VectorXd::Zero(3), Eigen::Vector2d::Zero().eval(),
                                             TaskFrame::A, terms); }, "argument 'terms (joints)'");
}
