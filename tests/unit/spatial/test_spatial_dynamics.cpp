// The spatial backend's algorithms against each other and against independent
// formulations: CRBA vs RNEA vs ABA, c against the Christoffel symbols of H in a local
// chart, H against the body-by-body kinetic energy, Jacobians against finite
// differences, momentum, a closed-form two-body case.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "random_tree.hpp"
#include "rnsim/math/dual.hpp"

using namespace rnsim::spatial;
using rnsim_test::randomState;
using rnsim_test::randomTree;

namespace {

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

const int kSizes[] = {1, 2, 3, 7, 12, 24, 48};

// tau = H a + c: H from CRBA, c from RNEA at a = 0, tau from RNEA; ABA and H + Cholesky
// invert it. Independent code paths (composite inertias / body forces / articulated inertias).
TEST(SpatialDynamics, CrbaRneaAbaAgreeOnRandomTrees) {
  double worst = 0;
  for (int n : kSizes)
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Model m = randomTree(n, seed * 31 + n);
      Data d(m);
      Eigen::VectorXd q, v, a, dummy;
      randomState(m, seed, q, v);
      randomState(m, seed + 100, dummy, a);
      const Eigen::MatrixXd H = massMatrix(m, d, q);
      const Eigen::VectorXd c = nonlinearEffects(m, d, q, v);
      const Eigen::VectorXd tau = inverseDynamics(m, d, q, v, a);
      worst = std::max(worst, rel(H * a + c, tau));
      ASSERT_LT(rel(H * a + c, tau), 1e-10) << "n " << n << " seed " << seed;
      ASSERT_LT(rel(forwardDynamicsAba(m, d, q, v, tau), a), 1e-10) << "n " << n << " seed " << seed;
      ASSERT_LT(rel(forwardDynamics(m, d, q, v, tau), a), 1e-10) << "n " << n << " seed " << seed;
      ASSERT_LT(rel(H, H.transpose()), 1e-14);
      ASSERT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff(), 0);
    }
  RecordProperty("worst_relative", rnsim_test::sci(worst));
}

// Local chart around the configuration q0: x = [p (inertial), phi, theta] with
// R = R0 exp([phi]) and v = A(x) xdot, A = blkdiag(R^T, Jr(phi), I). The Lagrangian
// T = xdot^T (A^T H A) xdot / 2 in these true coordinates has the Christoffel symbols of
// M = A^T H A; with xdot = A^-1 v the equations A^T (H vdot + c) = M xddot + c_x give
// c = A^-T c_x - H Adot xdot.
struct Chart {
  const Model& m;
  Eigen::Matrix3d R0;
  Eigen::VectorXd q0;
  static Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& phi) {
    const double t = phi.norm();
    const Eigen::Matrix3d K = skew<double>(phi);
    if (t < 1e-8) return Eigen::Matrix3d::Identity() - 0.5 * K + K * K / 6.0;
    return Eigen::Matrix3d::Identity() - (1 - std::cos(t)) / (t * t) * K + (t - std::sin(t)) / (t * t * t) * K * K;
  }
  Eigen::VectorXd q(const Eigen::VectorXd& x) const {
    Eigen::VectorXd out = q0;
    out.head<3>() = x.head<3>();
    out.segment<4>(3) = matrixToQuaternion<double>(R0 * rotationVectorToMatrix<double>(x.segment<3>(3)));
    out.tail(m.nj()) = x.tail(m.nj());
    return out;
  }
  Eigen::MatrixXd A(const Eigen::VectorXd& x) const {
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(m.nv(), m.nv());
    a.block<3, 3>(0, 0) = (R0 * rotationVectorToMatrix<double>(x.segment<3>(3))).transpose();
    a.block<3, 3>(3, 3) = rightJacobian(x.segment<3>(3));
    return a;
  }
  Eigen::MatrixXd M(const Eigen::VectorXd& x) const {
    Data d(m);
    const Eigen::MatrixXd a = A(x);
    return a.transpose() * massMatrix(m, d, q(x)) * a;
  }
};

TEST(SpatialDynamics, NonlinearEffectsMatchChristoffelSymbols) {
  for (int n : {1, 3, 7}) {
    const Model m = randomTree(n, 7 + n);
    Eigen::VectorXd q, v;
    randomState(m, 3 + n, q, v);
    Chart ch{m, quaternionToMatrix<double>(q.segment<4>(3)), q};
    const int N = m.nv();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(N);
    x.head<3>() = q.head<3>();
    x.tail(m.nj()) = q.tail(m.nj());
    const Eigen::VectorXd xd = ch.A(x).inverse() * v;  // A(x) at phi = 0
    const double h = 1e-5;
    std::vector<Eigen::MatrixXd> dM(N);
    for (int k = 0; k < N; ++k) {
      Eigen::VectorXd xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      dM[k] = (ch.M(xp) - ch.M(xm)) / (2 * h);
    }
    Eigen::VectorXd cx = Eigen::VectorXd::Zero(N);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        for (int k = 0; k < N; ++k) cx(i) += (dM[k](i, j) - 0.5 * dM[i](j, k)) * xd(j) * xd(k);
    const Eigen::MatrixXd Adot = (ch.A(x + h * xd) - ch.A(x - h * xd)) / (2 * h);
    Data d(m);
    const Eigen::MatrixXd H = massMatrix(m, d, q);
    const Eigen::VectorXd c_expected = ch.A(x).transpose().inverse() * cx - H * Adot * xd;
    const Eigen::VectorXd c = nonlinearEffects(m, d, q, v);
    EXPECT_LT(rel(c, c_expected), 1e-7) << "n " << n << "\n" << c.transpose() << "\n" << c_expected.transpose();
  }
}

TEST(SpatialDynamics, MassMatrixIsTheKineticEnergyHessian) {
  for (int n : kSizes) {
    const Model m = randomTree(n, 11 * n);
    Data d(m);
    Eigen::VectorXd q, v;
    randomState(m, n, q, v, 2.0);
    const Eigen::MatrixXd H = massMatrix(m, d, q);
    forwardVelocities(m, d, v);
    const double T = kineticEnergy(m, d);
    EXPECT_NEAR(0.5 * v.dot(H * v), T, 1e-12 * T) << "n " << n;
  }
}

// Advances q along v for dt (base: p += R v_b dt to first order is not exact, so the
// finite differences are taken along the true curve q(t) with constant v).
Eigen::VectorXd integrate(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double dt) {
  Eigen::VectorXd out = q;
  out.head<3>() += quaternionToMatrix<double>(q.segment<4>(3)) * v.head<3>() * dt;  // first order
  out.segment<4>(3) = integrateQuaternion<double>(q.segment<4>(3), v.segment<3>(3), dt);
  out.tail(m.nj()) += v.tail(m.nj()) * dt;
  return out;
}

TEST(SpatialKinematics, FrameAndComJacobiansMatchFiniteDifferences) {
  for (int n : {1, 4, 12}) {
    const Model m = randomTree(n, 5 * n);
    Data d(m);
    Eigen::VectorXd q, v;
    randomState(m, 2 * n, q, v);
    forwardKinematics(m, d, q);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, m.nv());
    frameJacobian(m, d, m.ee_frame, J);
    const Eigen::Matrix<double, 3, Eigen::Dynamic> Jc = comJacobian(m, d);
    const double h = 1e-6;
    Matrix3Tpl<double> Rp, Rm;
    Vector3Tpl<double> xp, xm;
    forwardKinematics(m, d, integrate(m, q, v, h));
    framePlacement(m, d, m.ee_frame, Rp, xp);
    const Eigen::Vector3d gp = centerOfMass(m, d);
    forwardKinematics(m, d, integrate(m, q, v, -h));
    framePlacement(m, d, m.ee_frame, Rm, xm);
    const Eigen::Vector3d gm = centerOfMass(m, d);
    EXPECT_LT(rel((xp - xm) / (2 * h), J.topRows<3>() * v), 1e-7) << "n " << n;
    const Eigen::Vector3d w = matrixToRotationVector<double>(Rp * Rm.transpose()) / (2 * h);
    EXPECT_LT(rel(w, J.bottomRows<3>() * v), 1e-7) << "n " << n;
    EXPECT_LT(rel((gp - gm) / (2 * h), Jc * v), 1e-7) << "n " << n;
  }
}

// The base rows of H v are the momentum in the base frame (linear; angular about the base
// origin); the centroidal momentum is computed body by body.
TEST(SpatialMomentum, CentroidalMomentumMatchesBaseRowsOfH) {
  for (int n : {1, 7, 24}) {
    const Model m = randomTree(n, 3 * n, 4);
    Data d(m);
    Eigen::VectorXd q, v;
    randomState(m, 9 * n, q, v);
    const Eigen::MatrixXd H = massMatrix(m, d, q);
    forwardVelocities(m, d, v);
    const Eigen::VectorXd h = Eigen::VectorXd::LinSpaced(4, -0.5, 1.0);
    const Vector6Tpl<double> hg = centroidalMomentum(m, d, h);
    const Eigen::Matrix3d R = d.R[0];
    const Eigen::VectorXd hb = H.topRows(6) * v;
    const Eigen::Vector3d P = R * hb.head<3>();
    Eigen::Vector3d hw = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) hw += h(k) * m.wheels[k].axis;
    const Eigen::Vector3d L = R * (hb.tail<3>() + hw) - comFromBase(m, d).cross(P);
    EXPECT_LT(rel(hg.head<3>(), P), 1e-12);
    EXPECT_LT(rel(hg.tail<3>(), L), 1e-12);
    EXPECT_LT(rel(linearMomentum(m, d), P), 1e-12);
  }
}

// Two bodies on one revolute joint about z, both CoMs on the axis: the joint torque tau
// accelerates them apart in the inverse ratio of their inertias, the base's rotation
// from zero momentum is -I_l/(I_b + I_l) of the joint's rotation.
TEST(SpatialDynamics, TwoBodiesSplitMomentumByInertiaRatio) {
  const double Ib = 40, Il = 8, mb = 200, ml = 10;
  ModelBuilder b("two", "base", mb, Eigen::Vector3d::Zero(), Eigen::Vector3d(30, 35, Ib).asDiagonal());
  BodySpec s;
  s.name = "rotor";
  s.parent = "base";
  s.joint_name = "j";
  s.joint_origin = Eigen::Vector3d(0, 0, 0.5);
  s.axis = Eigen::Vector3d::UnitZ();
  s.mass = ml;
  s.inertia = Eigen::Vector3d(5, 5, Il).asDiagonal();
  b.addBody(s);
  const Model m = b.build();
  Data d(m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq()), v = Eigen::VectorXd::Zero(m.nv()), tau = v;
  q(6) = 1;
  q(7) = 0.7;
  tau(6) = 3.0;
  const Eigen::VectorXd a = forwardDynamicsAba(m, d, q, v, tau);
  EXPECT_NEAR(a(5), -3.0 / Ib, 1e-14);
  EXPECT_NEAR(a(6), 3.0 * (1 / Ib + 1 / Il), 1e-14);
  EXPECT_NEAR(a.head<5>().norm(), 0, 1e-14);
  // reduced inertia: H~_w = I_b + I_l about z, H~_wm = I_l
  const Eigen::Vector3d g(0.3, -0.1, 2.0);
  Eigen::VectorXd s4(5), rd = Eigen::VectorXd::Zero(4);
  s4 << 0, 0, 0, 1, 0.7;
  const Eigen::MatrixXd Ht = reducedDynamics(m, d, s4, rd, g);
  EXPECT_NEAR(Ht(2, 2), Ib + Il, 1e-12);
  EXPECT_NEAR(Ht(2, 3), Il, 1e-12);
  EXPECT_NEAR((centerOfMass(m, d) - g).norm(), 0, 1e-14);
}

// The reduced forward dynamics by the Schur complement equals the articulated-body one,
// and the recovered state has zero linear momentum and its CoM at g.
TEST(SpatialReduced, SchurAndArticulatedBodyAgreeAndMomentumIsZero) {
  for (int n : {1, 7, 24, 48}) {
    const Model m = randomTree(n, 13 * n);
    Data d(m);
    Eigen::VectorXd q, v;
    randomState(m, 4 * n, q, v);
    const Eigen::VectorXd s = q.tail(4 + m.nj());
    const Eigen::VectorXd rd = v.tail(m.nr()), tau = Eigen::VectorXd::LinSpaced(m.nr(), -2, 3);
    const Eigen::Vector3d g(1, 2, 3);
    const Eigen::VectorXd r1 = reducedForwardDynamics(m, d, s, rd, g, tau);
    EXPECT_LT(linearMomentum(m, d).norm(), 1e-12 * d.mass);
    EXPECT_LT((centerOfMass(m, d) - g).norm(), 1e-12);
    const Eigen::VectorXd r2 = reducedForwardDynamicsAba(m, d, s, rd, g, tau);
    EXPECT_LT(rel(r1, r2), 1e-10) << "n " << n;
  }
}

// With the whole momentum zero the frame moves with J* theta_dot.
TEST(SpatialReduced, GeneralizedJacobianGivesTheFrameVelocityAtZeroMomentum) {
  const Model m = randomTree(7, 77);
  Data d(m);
  Eigen::VectorXd q, v;
  randomState(m, 5, q, v);
  const Eigen::MatrixXd H = massMatrix(m, d, q);
  Eigen::VectorXd vz = v;  // base velocity that zeroes the momentum H_bb v_b + H_bm thd = 0
  vz.head<6>() = -H.topLeftCorner(6, 6).llt().solve(H.topRightCorner(6, m.nj()) * v.tail(m.nj()));
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, m.nv());
  frameJacobian(m, d, m.ee_frame, J);
  const Eigen::VectorXd expected = J * vz;
  const Eigen::MatrixXd Jg = generalizedJacobian(m, d, m.ee_frame);
  EXPECT_LT(rel(Jg * v.tail(m.nj()), expected), 1e-12);
}

TEST(SpatialRotation, ConversionsRoundTrip) {
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d r = rnsim_test::draw3(u, g).cwiseProduct(Eigen::Vector3d(1, 1 / 2.1, 1));
    const Eigen::Matrix3d R = rpyToMatrix<double>(r(0), r(1), r(2));
    EXPECT_LT((matrixToRpy<double>(R) - r).norm(), 1e-12);
    const Eigen::Matrix3d R2 = quaternionToMatrix<double>(matrixToQuaternion<double>(R));
    EXPECT_LT((R2 - R).norm(), 1e-14);
    EXPECT_LT((rotationVectorToMatrix<double>(matrixToRotationVector<double>(R)) - R).norm(), 1e-12);
  }
  // URDF rpy: yaw about z first applied last; quaternion of 90 deg about z is (0, 0, s, s)
  const Quat4Tpl<double> qz = matrixToQuaternion<double>(rpyToMatrix<double>(0, 0, M_PI / 2));
  EXPECT_NEAR(qz(2), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(qz(3), std::sqrt(0.5), 1e-15);
}

}  // namespace

namespace {

// The algorithms are templates on Scalar: with Dual<double> they carry the exact
// derivative along a direction, which must match central differences of the double
// results (forward-mode AD through ABA, the reduced model and the momentum).
TEST(SpatialDual, DerivativesMatchFiniteDifferences) {
  using DualD = rnsim::Dual<double>;
  const Model m = randomTree(7, 99, 3);
  const ModelTpl<DualD> dm = m.cast<DualD>();
  Data d(m);
  DataTpl<DualD> dd(dm);
  Eigen::VectorXd q, v;
  randomState(m, 21, q, v);
  const Eigen::VectorXd s = q.tail(4 + m.nj()), rd = v.tail(m.nr());
  const Eigen::VectorXd dir = Eigen::VectorXd::LinSpaced(s.size(), -1, 1);  // along s
  const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(m.nr(), 1, -1);
  const Eigen::Vector3d g(0.3, 0.1, -0.2);
  Eigen::Matrix<DualD, Eigen::Dynamic, 1> sd(s.size());
  for (int i = 0; i < s.size(); ++i) sd(i) = DualD(s(i), dir(i));
  const Eigen::Matrix<DualD, Eigen::Dynamic, 1> rdd =
      reducedForwardDynamicsAba(dm, dd, sd, rd.cast<DualD>().eval(), g.cast<DualD>().eval(), tau.cast<DualD>().eval());
  const double h = 1e-6;
  const Eigen::VectorXd fp = reducedForwardDynamicsAba(m, d, (s + h * dir).eval(), rd, g, tau);
  const Eigen::VectorXd fm = reducedForwardDynamicsAba(m, d, (s - h * dir).eval(), rd, g, tau);
  const Eigen::VectorXd fd = (fp - fm) / (2 * h);
  for (int i = 0; i < m.nr(); ++i) EXPECT_NEAR(rdd(i).d, fd(i), 1e-6 * (1 + fd.cwiseAbs().maxCoeff())) << i;
  const Eigen::VectorXd f0 = reducedForwardDynamicsAba(m, d, s, rd, g, tau);
  for (int i = 0; i < m.nr(); ++i) EXPECT_NEAR(rdd(i).v, f0(i), 1e-12 * (1 + f0.cwiseAbs().maxCoeff()));
}

}  // namespace

namespace {

// The (q, v) form of centroidalMomentum (placements without spatial inertias) gives what
// the kinematics + velocities + momentum sequence gives.
TEST(SpatialMomentum, QvFormEqualsTheStepByStepForm) {
  const Model m = randomTree(12, 5, 2);
  Data d(m);
  Eigen::VectorXd q, v;
  randomState(m, 8, q, v);
  const Eigen::Vector2d h(0.3, -1.2);
  forwardKinematics(m, d, q);
  forwardVelocities(m, d, v);
  const Vector6Tpl<double> a = centroidalMomentum(m, d, h);
  const Vector6Tpl<double> b = centroidalMomentum(m, d, q, v, h);
  EXPECT_LT((a - b).norm(), 1e-13 * a.norm());
}

}  // namespace

namespace {

// The O(n) angular rows of H~ (base rows of H only) equal those of the full H~.
TEST(SpatialReduced, AngularRowsFromTheBaseRowsEqualTheFullReducedInertia) {
  for (int n : {1, 7, 30}) {
    const Model m = randomTree(n, 41 * n);
    Data d(m), e(m);
    Eigen::VectorXd q, v;
    randomState(m, n + 2, q, v);
    const Eigen::VectorXd s = q.tail(4 + m.nj());
    const Eigen::Vector3d g(0.5, -0.5, 1);
    const Eigen::MatrixXd Ht = reducedDynamics(m, d, s, v.tail(m.nr()), g);
    reducedAngularTerms(m, e, s, g);
    EXPECT_LT(rel(e.Ht.topRows(3), Ht.topRows(3)), 1e-13) << "n " << n;
    EXPECT_LT(rel(e.Ht.leftCols(3), Ht.leftCols(3)), 1e-13) << "n " << n;
  }
}

}  // namespace
