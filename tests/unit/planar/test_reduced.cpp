// Reduced (base-translation-eliminated) dynamics of eq. (1).
#include <gtest/gtest.h>

#include "fixtures.hpp"

using namespace rnsim;
using rnsim_test::randomVector;

TEST(Reduced, BaseRecoveredFromFixedCom) {
  std::mt19937 rng(11);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m);
    const Eigen::Vector2d com(0.3, -1.2);
    const Eigen::VectorXd r = randomVector(rng, m.nj() + 1, -3, 3);
    reducedKinematics(m, d, r, com);
    Data f(m);
    forwardKinematics(m, f, d.q);
    EXPECT_LT((centerOfMass(m, f) - com).norm(), 1e-12);
    EXPECT_LT((f.ee - d.ee).norm(), 1e-12);
  }
}

TEST(Reduced, ZeroLinearMomentumAndAngularMomentumRow) {
  std::mt19937 rng(12);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m);
    const Eigen::VectorXd r = randomVector(rng, m.nj() + 1, -3, 3);
    const Eigen::VectorXd rd = randomVector(rng, m.nj() + 1, -1, 1);
    reducedDynamics(m, d, r, rd, Eigen::Vector2d(0.1, 0.2));
    EXPECT_LT(linearMomentum(m, d).norm(), 1e-10);
    // eq. (2): the first row of H~ rdot is the angular momentum (about any point, p = 0)
    const double L = d.Ht.row(0).dot(rd);
    EXPECT_NEAR(L, angularMomentumAboutCom(m, d), 1e-9 * (1 + std::abs(L)));
    EXPECT_NEAR(L, angularMomentumAboutBase(m, d), 1e-9 * (1 + std::abs(L)));
    // kinetic energy: 1/2 rd^T H~ rd equals the body sum under p = 0
    EXPECT_NEAR(0.5 * rd.dot(d.Ht * rd), kineticEnergy(m, d), 1e-10 * kineticEnergy(m, d));
  }
}

TEST(Reduced, NonlinearTermsMatchChristoffelFormOfReducedInertia) {
  // c~ = S^T c is derived, not assumed: check it against the Christoffel symbols of
  // H~(r) itself, which depends on r only (Routh reduction with p = 0).
  std::mt19937 rng(13);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m);
    const int nr = m.nj() + 1;
    const Eigen::Vector2d com(0.0, 0.0);
    const Eigen::VectorXd r = randomVector(rng, nr, -3, 3);
    const Eigen::VectorXd rd = randomVector(rng, nr, -1, 1);
    reducedDynamics(m, d, r, rd, com);
    const Eigen::VectorXd ct = d.ct;
    const double h = 1e-6;
    std::vector<Eigen::MatrixXd> dH(nr);
    for (int k = 0; k < nr; ++k) {
      Eigen::VectorXd rp = r, rm = r;
      rp(k) += h;
      rm(k) -= h;
      reducedDynamics(m, d, rp, rd, com);
      const Eigen::MatrixXd Hp = d.Ht;
      reducedDynamics(m, d, rm, rd, com);
      dH[k] = (Hp - d.Ht) / (2 * h);
    }
    Eigen::VectorXd cf = Eigen::VectorXd::Zero(nr);
    for (int i = 0; i < nr; ++i)
      for (int j = 0; j < nr; ++j)
        for (int k = 0; k < nr; ++k) cf(i) += (dH[k](i, j) - 0.5 * dH[i](j, k)) * rd(j) * rd(k);
    EXPECT_LT((ct - cf).norm(), 1e-6 * std::max(1.0, cf.norm())) << m.name;
  }
}

TEST(Reduced, ReducedForwardDynamicsMatchesFullForwardDynamics) {
  std::mt19937 rng(14);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m), f(m);
    const int nr = m.nj() + 1;
    const Eigen::VectorXd r = randomVector(rng, nr, -3, 3);
    const Eigen::VectorXd rd = randomVector(rng, nr, -1, 1);
    const Eigen::VectorXd tau = randomVector(rng, m.nj(), -5, 5);
    const Eigen::VectorXd rdd = reducedForwardDynamics(m, d, r, rd, Eigen::Vector2d(1, 2), 0.3, tau);
    const Eigen::VectorXd qdd = forwardDynamics(m, f, d.q, d.qd, 0.3, tau);
    EXPECT_LT((qdd.tail(nr) - rdd).norm(), 1e-9 * (1 + rdd.norm())) << m.name;
  }
}

TEST(Reduced, EndEffectorJacobianWithTranslationEliminated) {
  std::mt19937 rng(15);
  for (const Model& m : rnsim_test::testModels()) {
    Data d(m);
    const int nr = m.nj() + 1;
    const Eigen::Vector2d com(0.4, 0.1);
    const Eigen::VectorXd r = randomVector(rng, nr, -3, 3);
    reducedKinematics(m, d, r, com);
    const Eigen::MatrixXd J = reducedEndEffectorJacobian(m, d);
    const double h = 1e-6;
    for (int k = 0; k < nr; ++k) {
      Eigen::VectorXd rp = r, rm = r;
      rp(k) += h;
      rm(k) -= h;
      reducedKinematics(m, d, rp, com);
      const Eigen::Vector2d ep = d.ee;
      reducedKinematics(m, d, rm, com);
      EXPECT_LT((J.col(k) - (ep - d.ee) / (2 * h)).norm(), 1e-8) << m.name << " col " << k;
    }
  }
}

TEST(Reduced, ClosedFormOneLinkOnBase) {
  // One uniform rod (m, l) hinged at the base CoM. Zero angular momentum gives
  // phi_b' = -k theta' with k = (I1 + mu l^2/4) / (Ib + I1 + mu l^2/4), mu = Mb m/(Mb+m),
  // independent of the posture.
  const double Mb = 500, Ib = 40, m = 30, l = 1.5, I1 = m * l * l / 12;
  ModelBuilder b("one_link", "base", Mb, Eigen::Vector2d::Zero(), Ib);
  BodySpec s;
  s.name = "link"; s.parent = "base"; s.joint_name = "j"; s.joint = JointType::Revolute;
  s.mass = m; s.com = Eigen::Vector2d(l / 2, 0); s.izz = I1;
  b.addBody(s).setEndEffector("link", Eigen::Vector2d(l, 0));
  const Model model = b.build();
  Data d(model);
  const double mu = Mb * m / (Mb + m);
  const double k = (I1 + mu * l * l / 4) / (Ib + I1 + mu * l * l / 4);
  for (double th : {-2.0, 0.0, 0.7, 2.5}) {
    reducedDynamics(model, d, Eigen::Vector2d(0.3, th), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    EXPECT_NEAR(-d.Ht(0, 1) / d.Ht(0, 0), -k, 1e-14);
  }
}

// The O(n) reduced forward dynamics (ABA with the base translation from the momentum)
// against the Schur complement + Cholesky of eq. (1).
TEST(Reduced, ArticulatedBodyReducedDynamicsMatchesSchurComplement) {
  std::mt19937 rng(62);
  std::vector<Model> ms = rnsim_test::testModels();
  ms.push_back(planarChain(48));
  for (const Model& m : ms) {
    Data d(m), a(m);
    const int nr = m.nj() + 1;
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd r = randomVector(rng, nr, -3, 3);
      const Eigen::VectorXd rd = randomVector(rng, nr, -1, 1);
      const Eigen::VectorXd tau = randomVector(rng, m.nj(), -5, 5);
      const Eigen::Vector2d com = randomVector(rng, 2, -2, 2);
      const Eigen::VectorXd ref = reducedForwardDynamics(m, d, r, rd, com, 0.3, tau);
      const Eigen::VectorXd rdd = reducedForwardDynamicsAba(m, a, r, rd, com, 0.3, tau);
      EXPECT_LT((rdd - ref).norm(), 1e-10 * (1 + ref.norm())) << m.name << " trial " << trial;
      EXPECT_LT((a.q - d.q).norm(), 1e-12 * (1 + d.q.norm()));
      EXPECT_LT((a.qd - d.qd).norm(), 1e-12 * (1 + d.qd.norm()));
    }
  }
}
