// Singularity measures, stall detection, accessible area and frame {A}.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "fixtures.hpp"
#include "rnsim/sim/sweep.hpp"

using namespace rnsim;

namespace {
// J^ of eq. (8) (inertial frame) at theta.
Eigen::Matrix2Xd splitJacobianAt(const Model& m, Data& d, double t1, double t2, double t3,
                                 TaskFrame frame = TaskFrame::Inertial) {
  PlanarTerms terms(3);
  LawWorkspace ws(3);
  computeFloatingBaseTerms(m, d, 0.0, Eigen::VectorXd(Eigen::Vector3d(t1, t2, t3)), Eigen::Vector2d::Zero().eval(),
                           frame, terms);
  return SplitPtpLaw{}.maps(terms, ws);
}
double splitDet(const Model& m, Data& d, double t1, double t2, double t3) { return det2(splitJacobianAt(m, d, t1, t2, t3)); }
}  // namespace

TEST(Diagnostics, AccessibleAreaOfPaperRobotAndChains) {
  const AccessibleArea a = accessibleArea(rnsim_test::paperModel());
  EXPECT_NEAR(a.attitude_link, 1.0, 1e-12);
  EXPECT_NEAR(a.free_reach, 2.0, 1e-12);
  EXPECT_NEAR(a.radius, 1.0, 1e-12);  // R_ex = -l1 + l2 + l3
  EXPECT_TRUE(a.valid);
  const AccessibleArea c = accessibleArea(planarChain(6, 0.5));
  EXPECT_NEAR(c.radius, 5 * 0.5 - 0.5, 1e-12);
  const AccessibleArea two = accessibleArea(planarChain(2));
  EXPECT_NEAR(two.radius, 0.0, 1e-12);
  EXPECT_FALSE(two.valid);  // l1 < l2 fails with equal links
  EXPECT_THROW(accessibleArea(planarChain(1)), ModelError);
}

TEST(Diagnostics, FrameARoundTrip) {
  const Eigen::Vector2d o1(0.1, 0.35), x(-0.5, 2.2);
  const double phi = 0.3;
  const Eigen::Vector2d xa = inertialToA(x, o1, phi);
  EXPECT_LT((aToInertial(xa, o1, phi) - x).norm(), 1e-15);
  EXPECT_NEAR(xa.norm(), (x - o1).norm(), 1e-15);
  // with phi = 0, {A} is a pure translation to joint 1
  EXPECT_LT((inertialToA(x, o1, 0.0) - (x - o1)).norm(), 1e-15);
}

TEST(Diagnostics, SmallestSingularValueMatchesSvd) {
  std::mt19937 rng(51);
  for (int k = 1; k <= 4; ++k) {
    const Eigen::Matrix<double, 2, Eigen::Dynamic> J = Eigen::MatrixXd::Random(2, k);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    const double expect = k == 1 ? 0.0 : svd.singularValues()(1);
    EXPECT_NEAR(smallestSingularValue(J), expect, 1e-7) << k;
  }
}

TEST(Diagnostics, SplitThresholdReportedNotDivided) {
  Eigen::MatrixXd G(3, 2);
  Eigen::VectorXd gw(3);
  const Eigen::RowVector3d mwm(0.0, 2.0, 1.0);
  try {
    splitJointMap(30.0, mwm, 0, G, gw);
    FAIL() << "m~wm_1 = 0 accepted";
  } catch (const ControlError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot absorb the reaction"), std::string::npos);
  }
  EXPECT_THROW(splitJointMap(30.0, mwm, 3, G, gw), ControlError);
  splitJointMap(30.0, mwm, 1, G, gw);  // joint 2 can absorb it
  EXPECT_NEAR(mwm * G.col(0), 0.0, 1e-15);
  EXPECT_NEAR(mwm * gw, -30.0, 1e-12);
}

TEST(Diagnostics, SingularPosturesOfSplitJacobianAreNotTheta3Zero) {
  // PAPER.md (9) says J^_v23 is singular only at theta_3 = 0 or +-pi. That holds for the
  // plain 2-link Jacobian with joint 1 and the base frozen; J^_v23 of (8) includes the
  // induced joint-1 motion and base translation. Measured on a grid of (theta_1,
  // theta_2): det J^ has two roots in theta_3 per (theta_1, theta_2), and they lie
  // tens of degrees away from 0 and pi.
  const Model m = rnsim_test::paperModel();
  Data d(m);
  int grid = 0, roots = 0;
  double max_dev = 0;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      const double t1 = -M_PI + (i + 0.5) * 2 * M_PI / 12, t2 = -M_PI + (j + 0.5) * 2 * M_PI / 12;
      const int N = 720;
      int here = 0;
      double a = -M_PI, fa = splitDet(m, d, t1, t2, a);
      for (int k = 1; k <= N; ++k) {
        const double b = -M_PI + k * 2 * M_PI / N, fb = splitDet(m, d, t1, t2, b);
        if ((fa > 0) != (fb > 0)) {
          double lo = a, hi = b;
          for (int it = 0; it < 60; ++it) {
            const double c = 0.5 * (lo + hi);
            if ((splitDet(m, d, t1, t2, c) > 0) == (splitDet(m, d, t1, t2, lo) > 0)) lo = c; else hi = c;
          }
          const double root = 0.5 * (lo + hi);
          // a genuine singular posture: the smallest singular value vanishes there
          EXPECT_LT(smallestSingularValue(splitJacobianAt(m, d, t1, t2, root)), 1e-7);
          max_dev = std::max(max_dev, std::min(std::abs(root), M_PI - std::abs(root)));
          ++here;
        }
        a = b;
        fa = fb;
      }
      EXPECT_EQ(here, 2) << "theta_1 " << t1 << " theta_2 " << t2;
      roots += here;
      ++grid;
    }
  // the frozen 2-link Jacobian, by contrast, is singular exactly at theta_3 = 0
  forwardKinematics(m, d, (Eigen::VectorXd(6) << 0, 0, 0, 0.4, 1.1, 0.0).finished());
  endEffectorJacobian(m, d);
  EXPECT_LT(std::abs(det2(d.J_ee.middleCols(4, 2))), 1e-14);
  EXPECT_GT(std::abs(splitDet(m, d, 0.4, 1.1, 0.0)), 1e-2);
  EXPECT_GT(max_dev * 180 / M_PI, 20.0);
  std::printf("J^_v23 singular postures: %d roots on a %d-point (theta_1, theta_2) grid, up to %.1f deg from "
              "theta_3 = 0 or pi\n", roots, grid, max_dev * 180 / M_PI);
}

TEST(Diagnostics, PinnedStallOfBothPtpLaws) {
  // Found by `build/tests/rnsim_stall_search 1` (random starts and targets between the
  // R_ex disc and the full reach): the target lies outside the accessible disc, the
  // error ends in the null space of J^T and both laws come to rest at the same posture.
  const Model m = rnsim_test::paperModel();
  const Eigen::Vector3d theta0(1.0785, 0.5847, 1.0715);
  const EndEffectorTarget target{EndEffectorTarget::Frame::A, Eigen::Vector2d(1.2387, -0.7667)};
  EXPECT_GT(target.position.norm(), accessibleArea(m).radius);
  SimOptions o;
  o.mode = SimMode::Kinematic;
  o.integrator.rtol = 1e-10;
  o.integrator.atol = 1e-12;
  Eigen::Vector3d final_split, final_far;
  for (const char* kind : {"split_ptp", "far_transpose"}) {
    std::vector<Phase> ph(1);
    ph[0].name = kind;
    ph[0].duration = 60;
    SweepLaw sl;
    sl.kind = kind;  // K = 10, attitude joint 1; alpha ramp 2 s for (8), none for (6)
    sl.params.numbers["ramp_time"] = sl.kind == "split_ptp" ? 2.0 : 0.0;
    ph[0].law = makePtpLaw(sl, target, m);
    Simulator sim(m, o);
    Eigen::Vector3d fin;
    double att = 0;
    const SimResult res = sim.run(theta0, Eigen::Vector3d::Zero(), ph, [&](const Sample& s) {
      fin = s.theta;
      att = std::max(att, std::abs(s.phi_b));
    });
    const PhaseReport& p = res.phases[0];
    EXPECT_TRUE(p.stalled) << kind;
    EXPECT_FALSE(p.goal_met) << kind;
    EXPECT_GT(p.final_error, 0.2) << kind;
    EXPECT_LT(p.final_drive, 1e-6 * p.final_error) << kind;
    EXPECT_LT(att, 1e-9) << kind;
    (std::string(kind) == "split_ptp" ? final_split : final_far) = fin;
    std::printf("%s stalls %.4f m short at theta = [%.2f %.2f %.2f] deg\n", kind, p.final_error,
                fin(0) * 180 / M_PI, fin(1) * 180 / M_PI, fin(2) * 180 / M_PI);
  }
  // same equilibrium, reached along different paths
  EXPECT_LT((final_split - final_far).norm(), 2e-2);
  Data d(m);
  // the stall posture is a singular posture of the law's J^ (frame {A}, the target's
  // frame) with theta_3 well away from 0
  EXPECT_LT(std::abs(det2(splitJacobianAt(m, d, final_split(0), final_split(1), final_split(2), TaskFrame::A))), 1e-4);
  EXPECT_GT(std::abs(final_split(2)), 1.0 * M_PI / 180);
}

TEST(Diagnostics, IsStalled) {
  Eigen::Matrix<double, 2, 2> J;
  J << 1, 0, 0, 0;  // drives x only
  EXPECT_TRUE(isStalled(J, Eigen::Vector2d(0, 0.5), 1e-3, 1e-6));
  EXPECT_FALSE(isStalled(J, Eigen::Vector2d(0.1, 0.5), 1e-3, 1e-6));
  EXPECT_FALSE(isStalled(J, Eigen::Vector2d(0, 1e-4), 1e-3, 1e-6));  // already at target
}
