// ModelBuilder and the paper's robot as CONVENTIONS.md defines it.
#include <gtest/gtest.h>

#include "fixtures.hpp"

using namespace rnsim;

TEST(PaperRobot, MatchesConventions) {
  const Model m = rnsim_test::paperModel();
  ASSERT_EQ(m.nj(), 3);
  ASSERT_EQ(m.nb(), 4);
  EXPECT_EQ(m.bodies[0].name, "base");
  EXPECT_DOUBLE_EQ(m.bodies[0].mass, 1000.0);
  EXPECT_DOUBLE_EQ(m.bodies[0].izz, 60.0);
  EXPECT_EQ(m.bodies[0].com, Eigen::Vector2d(0, 0));
  for (int i = 1; i <= 3; ++i) {
    const Body& b = m.bodies[i];
    EXPECT_EQ(b.joint, JointType::Revolute);
    EXPECT_DOUBLE_EQ(b.mass, 20.0);
    EXPECT_NEAR(b.izz, 20.0 / 12.0, 1e-15);
    EXPECT_EQ(b.com, Eigen::Vector2d(0.5, 0));
    EXPECT_EQ(b.axis_sign, 1.0);
  }
  EXPECT_EQ(m.bodies[1].joint_xy, Eigen::Vector2d(0, 0.3));
  EXPECT_NEAR(m.bodies[1].joint_angle, M_PI, 1e-15);
  EXPECT_EQ(m.bodies[2].joint_xy, Eigen::Vector2d(1, 0));
  EXPECT_EQ(m.endEffector().body, 3);
  EXPECT_EQ(m.endEffector().offset, Eigen::Vector2d(1, 0));
  EXPECT_EQ(m.endEffector().name, "end_effector");
  EXPECT_EQ(m.first_ee_joint_body, 1);  // frame {A} at joint 1

  // theta = 0: link 1 points along -x from (0, 0.3); the arm lies along -x.
  Data d(m);
  forwardKinematics(m, d, Eigen::VectorXd::Zero(6));
  EXPECT_LT((d.origin.col(1) - Eigen::Vector2d(0, 0.3)).norm(), 1e-15);
  EXPECT_LT((d.ee - Eigen::Vector2d(-3, 0.3)).norm(), 1e-14);
  // CONVENTIONS.md: arm CoM to base CoM at [29 170 10] deg is about 0.18 m.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q.tail(3) << 29 * M_PI / 180, 170 * M_PI / 180, 10 * M_PI / 180;
  forwardKinematics(m, d, q);
  Eigen::Vector2d arm = Eigen::Vector2d::Zero();
  for (int i = 1; i <= 3; ++i) arm += 20.0 * d.com.col(i);
  arm /= 60.0;
  EXPECT_NEAR(arm.norm(), 0.18, 0.01);
}

TEST(Builder, DepthFirstOrderAndSupport) {
  const Model m = rnsim_test::branchedModel();
  ASSERT_EQ(m.nb(), 7);
  EXPECT_EQ(m.nj(), 5);  // jb2 is fixed
  // preorder: base, a1, a2, a3, b1, b2, b3
  EXPECT_EQ(m.bodies[3].name, "a3");
  EXPECT_EQ(m.bodies[4].name, "b1");
  EXPECT_EQ(m.bodies[1].last_descendant, 3);
  EXPECT_EQ(m.bodies[0].last_descendant, 6);
  EXPECT_EQ(m.support[6], (std::vector<int>{0, 1, 2, 3 + m.bodies[4].dof, 3 + m.bodies[6].dof}));
  EXPECT_TRUE(m.isAncestor(4, 6));
  EXPECT_FALSE(m.isAncestor(1, 6));
  EXPECT_EQ(m.jointIndex("jb3"), m.bodies[6].dof);
}

TEST(Builder, RejectsBadInput) {
  EXPECT_THROW(ModelBuilder("m", "base", 0.0, Eigen::Vector2d::Zero(), 1.0), ModelError);
  EXPECT_THROW(ModelBuilder("m", "base", 1.0, Eigen::Vector2d::Zero(), -1.0), ModelError);
  ModelBuilder b("m", "base", 1.0, Eigen::Vector2d::Zero(), 1.0);
  BodySpec s;
  s.name = "l"; s.parent = "nowhere"; s.joint_name = "j"; s.mass = 1;
  try {
    b.addBody(s);
    FAIL() << "missing parent accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("parent link 'nowhere'"), std::string::npos) << e.what();
  }
  s.parent = "base";
  s.mass = std::nan("");
  EXPECT_THROW(b.addBody(s), ModelError);
  s.mass = 1;
  b.addBody(s);
  EXPECT_THROW(b.addBody(s), ModelError);  // duplicate name
  b.setEndEffector("missing", Eigen::Vector2d::Zero());
  EXPECT_THROW(b.build(), ModelError);
}

TEST(Builder, PointMassParallelAxis) {
  const Model m = rnsim_test::paperModel();
  const Model p = addPointMass(m, m.endEffector().body, m.endEffector().offset, 10.0);
  const Body& b = p.bodies[m.endEffector().body];
  EXPECT_DOUBLE_EQ(b.mass, 30.0);
  EXPECT_NEAR(b.com.x(), (20 * 0.5 + 10 * 1.0) / 30, 1e-15);
  // rod about its own CoM + parallel axis for rod and point
  const double c = (20 * 0.5 + 10.0) / 30;
  EXPECT_NEAR(b.izz, 20.0 / 12 + 20 * (0.5 - c) * (0.5 - c) + 10 * (1 - c) * (1 - c), 1e-13);
  EXPECT_THROW(addPointMass(m, m.endEffector().body, m.endEffector().offset, -25.0), ModelError);
}

TEST(Frames, PositionAndJacobianAgainstFiniteDifferences) {
  // a branched robot with an extra frame on a middle body, prismatic and fixed joints
  Model m = rnsim_test::branchedModel();
  m.frames.push_back({"mid", m.bodyIndex("b2"), Eigen::Vector2d(0.2, 0.3)});
  std::mt19937 rng(5);
  for (const Model& model : {rnsim_test::paperModel(), m}) {
    Data d(model);
    const Eigen::VectorXd q = rnsim_test::randomVector(rng, model.nq(), -1.5, 1.5);
    forwardKinematics(model, d, q);
    EXPECT_LT((framePosition(model, d, model.ee_frame) - d.ee).norm(), 1e-15);
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
      Eigen::Matrix2Xd J(2, model.nq());
      frameJacobian(model, d, f, J);
      for (int k = 0; k < model.nq(); ++k) {
        const double h = 1e-6;
        Eigen::VectorXd qp = q, qm = q;
        qp(k) += h;
        qm(k) -= h;
        Data dp(model), dm(model);
        forwardKinematics(model, dp, qp);
        forwardKinematics(model, dm, qm);
        const Eigen::Vector2d fd = (framePosition(model, dp, f) - framePosition(model, dm, f)) / (2 * h);
        EXPECT_LT((J.col(k) - fd).norm(), 1e-8) << "frame " << f << " dof " << k;
      }
    }
  }
  EXPECT_THROW(framePosition(m, Data(m), static_cast<int>(m.frames.size())), ArgumentError);
}
