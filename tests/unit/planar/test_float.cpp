// The Scalar-templated algorithms instantiate and run with float and with Dual<double>.
#include <gtest/gtest.h>

#include "fixtures.hpp"

using namespace rnsim;

TEST(Scalar, FloatInstantiationAgreesWithDouble) {
  const Model md = rnsim_test::paperModel();
  const ModelTpl<float> mf = md.cast<float>();
  Data dd(md);
  DataTpl<float> df(mf);
  Eigen::Vector4d r(0.1, 0.2, 0.5, -0.7), rd(0.01, 0.1, -0.2, 0.3);
  const Eigen::Vector3d tau(1, -2, 0.5);
  reducedForwardDynamics(md, dd, r, rd, Eigen::Vector2d(0, 0.05), 0.2, tau);
  reducedForwardDynamics(mf, df, Eigen::Vector4f(r.cast<float>()), Eigen::Vector4f(rd.cast<float>()),
                         Eigen::Vector2f(0, 0.05f), 0.2f, Eigen::Vector3f(tau.cast<float>()));
  EXPECT_LT((df.Ht.cast<double>() - dd.Ht).norm(), 1e-4 * dd.Ht.norm());
  EXPECT_LT((df.rdd.cast<double>() - dd.rdd).norm(), 1e-3 * (1 + dd.rdd.norm()));
  generalizedJacobian(mf, df);
  generalizedJacobian(md, dd);
  EXPECT_LT((df.J_gen.cast<double>() - dd.J_gen).norm(), 1e-4);
}

TEST(Scalar, DualGivesExactDirectionalDerivative) {
  // d/dt of the end-effector position along a motion equals J_red rdot.
  using D = Dual<double>;
  const Model md = rnsim_test::paperModel();
  const ModelTpl<D> mdual = md.cast<D>();
  DataTpl<D> dd(mdual);
  Data d(md);
  Eigen::Vector4d r(0.1, 0.2, 0.5, -0.7), rd(0.01, 0.1, -0.2, 0.3);
  Eigen::Matrix<D, 4, 1> rD;
  for (int i = 0; i < 4; ++i) rD(i) = D(r(i), rd(i));
  reducedKinematics(mdual, dd, rD, Eigen::Matrix<D, 2, 1>(D(0), D(0)));
  reducedKinematics(md, d, r, Eigen::Vector2d::Zero());
  const Eigen::Vector2d v = reducedEndEffectorJacobian(md, d) * rd;
  EXPECT_NEAR(dd.ee(0).d, v(0), 1e-13);
  EXPECT_NEAR(dd.ee(1).d, v(1), 1e-13);
  EXPECT_NEAR(dd.ee(0).v, d.ee(0), 1e-15);
}
