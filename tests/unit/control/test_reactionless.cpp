// Reactionlessness of eqs. (3), (4), (6), (7), the split Jacobian of (8), and the
// paper's claim that (8) reaches any target inside the R_ex disc.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "fixtures.hpp"
#include "rnsim/sim/simulator.hpp"

using namespace rnsim;
using rnsim_test::randomVector;

namespace {

// Base angular velocity that eq. (2) gives for joint rates dtheta (zero momentum).
double baseRate(const Data& d, const Eigen::VectorXd& dtheta) {
  return -d.Ht.row(0).tail(dtheta.size()).dot(dtheta) / d.Ht(0, 0);
}

std::vector<Model> models() { return {rnsim_test::paperModel(), planarChain(6)}; }

}  // namespace

TEST(Reactionless, RatesFromAllLawsGiveNoBaseRotation) {
  std::mt19937 rng(41);
  for (const Model& m : models()) {
    Data d(m);
    const int n = m.nj();
    PlanarTerms terms(n);
    for (int trial = 0; trial < 100; ++trial) {
      const double phi = randomVector(rng, 1, -1, 1)(0);
      computeFloatingBaseTerms(m, d, phi, randomVector(rng, n, -M_PI, M_PI), Eigen::Vector2d::Zero().eval(),
                               TaskFrame::Inertial, terms);
      const auto mwm = terms.Hwm;
      const double scale = d.Ht.norm();
      // (3): P_RNS applied to an arbitrary rate
      Eigen::MatrixXd P(n, n);
      rnsProjector(mwm, P);
      const Eigen::VectorXd dth_a = randomVector(rng, n, -1, 1);
      EXPECT_LT(std::abs(baseRate(d, P * dth_a)), 1e-12 * (1 + scale));
      EXPECT_LT((P * P - P).norm(), 1e-12);
      // (4) and (6)
      Eigen::Matrix<double, 2, Eigen::Dynamic> J(2, n);
      farJacobian(terms.J, P, J);
      const Eigen::Vector2d v = randomVector(rng, 2, -1, 1);
      Eigen::VectorXd dth(n);
      rnsPinvRates(J, v, 0.0, dth);
      EXPECT_LT(std::abs(baseRate(d, dth)), 1e-12);
      EXPECT_LT((J * dth - v).norm(), 1e-9) << "pinv(J_FAR) realises v_e";
      rnsPinvRates(J, v, 0.1, dth);
      EXPECT_LT(std::abs(baseRate(d, dth)), 1e-12);
      farTransposeRates(J, Eigen::Matrix2d(Eigen::Vector2d(10, 4).asDiagonal()), v, dth);
      EXPECT_LT(std::abs(baseRate(d, dth)), 1e-12);
      // (7) with w_b = 0, every choice of attitude joint
      for (int a = 0; a < n; ++a) {
        const Eigen::VectorXd free = randomVector(rng, n - 1, -1, 1);
        splitJointRates(d.Ht(0, 0), mwm, a, free, 0.0, dth);
        EXPECT_LT(std::abs(baseRate(d, dth)), 1e-12);
        // with w_b != 0, (7) gives exactly that base rate
        splitJointRates(d.Ht(0, 0), mwm, a, free, 0.25, dth);
        EXPECT_NEAR(baseRate(d, dth), 0.25, 1e-12);
      }
    }
  }
}

TEST(Reactionless, SplitJacobianMatchesFiniteDifferencesAlongEq7) {
  std::mt19937 rng(42);
  const Model m = rnsim_test::paperModel();
  Data d(m);
  SplitPtpLaw law;
  PlanarTerms terms(3);
  LawWorkspace ws(3);
  const Eigen::Vector2d com(0.05, 0.02);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd theta = randomVector(rng, 3, -M_PI, M_PI);
    computeFloatingBaseTerms(m, d, 0.0, theta, com, TaskFrame::Inertial, terms);
    const Eigen::Matrix2Xd Js = law.maps(terms, ws);
    const Eigen::MatrixXd G = ws.G;
    const Eigen::Vector2d free = randomVector(rng, 2, -1, 1);
    const Eigen::VectorXd dth = G * free;  // eq. (7), w_b = 0
    const double h = 1e-6;
    Eigen::Vector4d rp, rm;
    rp << 0.0, theta + h * dth;
    rm << 0.0, theta - h * dth;
    reducedKinematics(m, d, rp, com);
    const Eigen::Vector2d ep = d.ee;
    reducedKinematics(m, d, rm, com);
    EXPECT_LT((Js * free - (ep - d.ee) / (2 * h)).norm(), 1e-8);
  }
}

TEST(Reactionless, StallSetsOfLaws6And8Coincide) {
  // J_FAR^T dx = P J_v^T dx and J^^T dx = G^T J_v^T dx, and P is the orthogonal projector
  // onto range(G) (both are the reaction null space): P = G (G^T G)^-1 G^T. Hence
  // J_FAR^T dx = G (G^T G)^-1 J^^T dx for every dx, and one vanishes iff the other does.
  std::mt19937 rng(43);
  const Model m = rnsim_test::paperModel();
  Data d(m);
  SplitPtpLaw split;
  PlanarTerms terms(3);
  LawWorkspace ws(3);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd theta = randomVector(rng, 3, -M_PI, M_PI);
    if (trial % 2) theta(2) = 0;  // the singular posture of J^ (eq. 9)
    computeFloatingBaseTerms(m, d, 0.0, theta, Eigen::Vector2d::Zero().eval(), TaskFrame::Inertial, terms);
    const Eigen::Matrix2Xd Js = split.maps(terms, ws);
    const Eigen::MatrixXd G = ws.G;
    const Eigen::Matrix2Xd Jf = farTaskJacobian(terms, ws);
    Eigen::MatrixXd P(3, 3);
    rnsProjector(terms.Hwm, P);
    EXPECT_LT((P - G * (G.transpose() * G).inverse() * G.transpose()).norm(), 1e-12);
    const Eigen::Vector2d dx = randomVector(rng, 2, -1, 1);
    const Eigen::VectorXd lhs = Jf.transpose() * dx;
    const Eigen::VectorXd rhs = G * (G.transpose() * G).inverse() * (Js.transpose() * dx);
    EXPECT_LT((lhs - rhs).norm(), 1e-12 * (1 + lhs.norm()));
    // along the weakest left singular direction u of J^ (near-singular at theta_3 = 0),
    // |J_FAR^T u| <= ||G (G^T G)^-1|| |J^^T u|: the FAR drive is small exactly when the
    // split drive is, so they vanish together at a singular posture
    Eigen::JacobiSVD<Eigen::Matrix2Xd> svd(Js, Eigen::ComputeFullU);
    const Eigen::Vector2d u = svd.matrixU().col(1);
    const Eigen::MatrixXd W = G * (G.transpose() * G).inverse();
    EXPECT_LE((Jf.transpose() * u).norm(), W.norm() * (Js.transpose() * u).norm() * (1 + 1e-9) + 1e-14);
  }
}

TEST(Reactionless, SplitPtpInsideAccessibleDiscReachesOrStallsFolded) {
  // The paper's claim for eq. (10): from any start (|theta_3| in [10, 170] deg) every
  // target inside the disc of radius R_ex around joint 1 (frame {A}) is reached
  // reactionlessly. Measured: most cases are, but a few starts make the law fold the
  // arm (|theta_3| -> ~180 deg) and come to rest on a singular posture of J^ with
  // J^^T dx = 0 and dx != 0: a real stall, which persists over any time limit (the
  // closing note of the controller issue lists them). This test pins that split: every
  // case either reaches the target to 1 mm or is such a folded stall, and the attitude
  // never moves.
  const Model m = rnsim_test::paperModel();
  const AccessibleArea area = accessibleArea(m);
  ASSERT_NEAR(area.radius, 1.0, 1e-12);
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), th3(10 * M_PI / 180, 170 * M_PI / 180), u01(0, 1);
  SimOptions o;
  o.mode = SimMode::Kinematic;
  o.integrator.method = Method::Bdf;  // at rest the PTP flow is mildly stiff (rate K_p |J|^2)
  o.integrator.rtol = 1e-10;
  o.integrator.atol = 1e-12;
  o.output_dt = 4.0;  // samples only feed the attitude maximum and the final state
  int reached = 0, stalled_folded = 0, creeping = 0;
  double worst_att = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // drawn in order (a call's arguments are evaluated in an unspecified order)
    const double th1 = ang(rng), th2 = ang(rng), sign = u01(rng) < 0.5 ? -1 : 1, th3_abs = th3(rng);
    const Eigen::Vector3d theta0(th1, th2, sign * th3_abs);
    const double rad = area.radius * std::sqrt(u01(rng)), a = ang(rng);
    SplitPtpLaw law;
    law.target = {EndEffectorTarget::Frame::A, Eigen::Vector2d(rad * std::cos(a), rad * std::sin(a))};
    std::vector<Phase> ph(1);
    ph[0].name = "ptp";
    ph[0].duration = 400;  // one folded case creeps into its stall for ~300 s
    ph[0].law = makeLaw(law);
    Simulator sim(m, o);
    double att = 0;
    Eigen::Vector3d fin;
    const SimResult res = sim.run(theta0, Eigen::Vector3d::Zero(), ph, [&](const Sample& s) {
      att = std::max(att, std::abs(s.phi_b));
      fin = s.theta;
    });
    const PhaseReport& p = res.phases[0];
    const double folded = std::abs(std::remainder(fin(2), 2 * M_PI));
    if (p.final_error < 1e-3) {
      ++reached;
    } else if (!p.stalled && p.final_error < 1e-2 && folded > 170 * M_PI / 180) {
      // still creeping towards the target along a near-folded (near-singular) posture:
      // V decreases monotonically (tested in AFrameLyapunov), but at a rate ~sigma_min^2
      ++creeping;
      std::printf("creeping inside R_ex: start [%.4f %.4f %.4f] rad, error %.4f m at t = 400 s, theta_3 %.1f deg\n",
                  theta0(0), theta0(1), theta0(2), p.final_error, fin(2) * 180 / M_PI);
    } else {
      EXPECT_TRUE(p.stalled) << "neither reached nor stalled: start " << theta0.transpose() << " target {A} "
                             << law.target.position.transpose() << " error " << p.final_error;
      EXPECT_GT(folded, 150 * M_PI / 180) << "stall away from the folded posture: " << fin.transpose();
      if (p.stalled && folded > 150 * M_PI / 180) ++stalled_folded;
      std::printf("stall inside R_ex: start [%.4f %.4f %.4f] rad, target {A} [%.4f %.4f] m (|.| = %.3f), "
                  "error %.4f m, rest at [%.1f %.1f %.1f] deg\n", theta0(0), theta0(1), theta0(2),
                  law.target.position(0), law.target.position(1), law.target.position.norm(), p.final_error,
                  fin(0) * 180 / M_PI, fin(1) * 180 / M_PI, fin(2) * 180 / M_PI);
    }
    EXPECT_LT(att, 1e-9);
    worst_att = std::max(worst_att, att);
  }
  EXPECT_EQ(reached + stalled_folded + creeping, 200);
  EXPECT_LE(creeping, 2);
  EXPECT_GE(reached, 190);  // measured 195 of 200 with this seed (frame-{A} Jacobian)
  std::printf("split PTP inside R_ex: %d of 200 reached (< 1 mm), %d folded stalls, worst |phi_b| %.3g rad\n",
              reached, stalled_folded, worst_att);
}

TEST(Reactionless, KinematicModeKeepsAttitudeForEveryLaw) {
  const Model m = rnsim_test::paperModel();
  SimOptions o;
  o.mode = SimMode::Kinematic;
  o.integrator.rtol = 1e-10;
  o.integrator.atol = 1e-12;
  const Eigen::Vector3d theta0(0.3, 1.2, 0.9);
  const std::vector<std::shared_ptr<const RateLaw>> laws = rnsim_test::oneLawOfEachKind();
  for (const auto& law : laws) {
    std::vector<Phase> ph(1);
    ph[0].name = law->kind();
    ph[0].duration = 10;
    ph[0].law = law;
    Simulator sim(m, o);
    double att = 0, moved = 0;
    sim.run(theta0, Eigen::Vector3d::Zero(), ph, [&](const Sample& smp) {
      att = std::max(att, std::abs(smp.phi_b));
      moved = std::max(moved, (smp.theta - theta0).norm());
    });
    EXPECT_LT(att, 1e-9) << law->kind();
    EXPECT_GT(moved, 0.1) << law->kind() << " did not move";
  }
}
