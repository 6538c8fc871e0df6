// The spatial URDF loader: the shipped spatial robots, every documented rejection (with
// the file:line and the link or joint named), and the planar robot loaded spatially
// agreeing with the planar backend.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rnsim/io/urdf.hpp"
#include "rnsim/planar/dynamics.hpp"
#include "rnsim/planar/reduced.hpp"
#include "rnsim/spatial.hpp"

namespace sp = rnsim::spatial;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string errorOf(const std::string& xml) {
  try {
    sp::loadUrdfString(xml, "robot.urdf");
  } catch (const rnsim::ModelError& e) {
    return e.what();
  }
  return "";
}

const char* kBase = "<robot name=\"r\">\n<link name=\"base\"><inertial><mass value=\"100\"/>"
                    "<inertia ixx=\"10\" ixy=\"0\" ixz=\"0\" iyy=\"10\" iyz=\"0\" izz=\"10\"/></inertial></link>\n";

std::string link(const std::string& name, const std::string& inertial = "<inertial><origin xyz=\"0.2 0 0\"/><mass value=\"5\"/>"
                                                                    "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.2\" iyz=\"0\" izz=\"0.2\"/></inertial>") {
  return "<link name=\"" + name + "\">" + inertial + "</link>\n";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  const std::string& axis = "0 1 0") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"0.5 0.1 0.2\" rpy=\"0.3 -0.2 0.1\"/><axis xyz=\"" + axis +
         "\"/><limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"1\"/></joint>\n";
}

TEST(SpatialUrdf, LoadsTheShippedSpatialRobots) {
  const sp::Model s7 = sp::loadUrdf(RNSIM_MODELS_DIR "/sat7.urdf");
  EXPECT_EQ(s7.nj(), 7);
  EXPECT_EQ(s7.nb(), 8);
  EXPECT_NEAR(s7.totalMass(), 1340.0, 1e-9);
  EXPECT_EQ(s7.endEffector().name, "tool");
  EXPECT_NEAR(s7.bodies[0].inertia(0, 1), 12.0, 1e-12);
  const sp::Model e7 = sp::loadUrdf(RNSIM_MODELS_DIR "/ets_vii.urdf");
  EXPECT_EQ(e7.nj(), 6);
  EXPECT_NEAR(e7.totalMass(), 2552 + 35 + 22.7 + 21.4 + 16.8 + 26.2 + 18.1, 1e-9);
  EXPECT_NEAR(e7.bodies[0].inertia(0, 2), 118.1, 1e-12);
  EXPECT_NEAR(e7.bodies[e7.dof_body[2]].axis.x(), -1.0, 1e-15);
  // joint 1 at (-0.79, -0.29, 1.0) m in the base frame
  sp::Data d(e7);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(e7.nq());
  q(6) = 1;
  sp::forwardKinematics(e7, d, q);
  EXPECT_LT((d.p[1] - Eigen::Vector3d(-0.79, -0.29, 1.0)).norm(), 1e-15);
}

// OnOrbitROS's link_5 tensor as published fails the triangle inequality: refused with
// the file, line and link.
TEST(SpatialUrdf, RefusesTheNonPhysicalInertiaOfTheSource) {
  std::string xml = readFile(RNSIM_MODELS_DIR "/ets_vii.urdf");
  const std::string ok = "ixz=\"-0.2\" iyy=\"0.599\"";
  ASSERT_NE(xml.find(ok), std::string::npos);
  xml.replace(xml.find(ok), ok.size(), "ixz=\"-0.231\" iyy=\"0.599\"");
  const std::string e = errorOf(xml);
  EXPECT_NE(e.find("robot.urdf:"), std::string::npos) << e;
  EXPECT_NE(e.find("link 'link_5'"), std::string::npos) << e;
  EXPECT_NE(e.find("triangle inequality"), std::string::npos) << e;
}

struct Rejection {
  const char* what;
  std::string xml;
  const char* expect;
};

TEST(SpatialUrdf, RejectionsNameTheFileLineAndElement) {
  const std::string b = kBase;
  const std::vector<Rejection> cases = {
      {"floating joint", b + link("l1") + joint("j1", "floating", "base", "l1") + "</robot>",
       "robot.urdf:4: joint 'j1': type 'floating' inside the tree"},
      {"planar joint", b + link("l1") + joint("j1", "planar", "base", "l1") + "</robot>",
       "robot.urdf:4: joint 'j1': type 'planar'"},
      {"zero axis", b + link("l1") + joint("j1", "revolute", "base", "l1", "0 0 0") + "</robot>",
       "robot.urdf:4: joint 'j1': axis (0 0 0) is zero"},
      {"non-unit axis", b + link("l1") + joint("j1", "prismatic", "base", "l1", "0 2 0") + "</robot>",
       "robot.urdf:4: joint 'j1': axis (0 2 0) has length 2"},
      {"moving link without inertial", b + link("l1", "") + joint("j1", "revolute", "base", "l1") + "</robot>",
       "robot.urdf:3: link 'l1': missing <inertial> on a moving joint"},
      {"moving link of zero mass", b + link("l1", "<inertial><mass value=\"0\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial>") +
           joint("j1", "continuous", "base", "l1") + "</robot>",
       "robot.urdf:4: model 'r': link 'l1': mass must be > 0 kg"},
      {"negative mass", b + link("l1", "<inertial><mass value=\"-1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>") +
           joint("j1", "fixed", "base", "l1") + "</robot>",
       "robot.urdf:3: link 'l1': mass must be >= 0 kg, got -1"},
      {"negative moment", b + link("l1", "<inertial><mass value=\"1\"/><inertia ixx=\"-1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>") +
           joint("j1", "revolute", "base", "l1") + "</robot>",
       "robot.urdf:3: link 'l1': <inertia> has principal moments (-1 1 1) kg m^2: a negative moment"},
      {"triangle inequality", b + link("l1", "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"3\"/></inertial>") +
           joint("j1", "revolute", "base", "l1") + "</robot>",
       "failing the triangle inequality (1 + 1 < 3)"},
      {"loop", b + link("l1") + link("l2") + joint("j1", "revolute", "base", "l1") + joint("j2", "revolute", "l1", "l2") +
           joint("j3", "revolute", "l2", "l1") + "</robot>",
       "l1"},
      {"base without inertial", "<robot name=\"r\"><link name=\"base\"/>" + link("l1") + joint("j1", "revolute", "base", "l1") + "</robot>",
       "link 'base': (the base) missing <inertial>"},
      {"point mass on its own axis", b + link("l1", "<inertial><mass value=\"1\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial>") +
           joint("j1", "revolute", "base", "l1") + "</robot>",
       "robot.urdf:4: model 'r': joint 'j1': the link 'l1' it moves has no inertia about its axis"},
  };
  for (const Rejection& c : cases) {
    const std::string e = errorOf(c.xml);
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.what << ": got '" << e << "'";
  }
}

TEST(SpatialUrdf, FixedJointsKeepTheirMassAndMasslessLeavesAreFrames) {
  const std::string xml = std::string(kBase) + link("l1") + joint("j1", "revolute", "base", "l1") + link("l2") +
                          joint("j2", "fixed", "l1", "l2") + link("mount", "") + joint("jm", "fixed", "l2", "mount") +
                          link("l3") + joint("j3", "prismatic", "mount", "l3") + link("cam", "") +
                          joint("jc", "fixed", "l3", "cam") + "</robot>";
  const sp::Model m = sp::loadUrdfString(xml, "robot.urdf");
  EXPECT_EQ(m.nj(), 2);
  EXPECT_EQ(m.nb(), 5);  // base, l1, l2 (fixed, 5 kg), mount (fixed, massless with a child), l3
  EXPECT_NEAR(m.totalMass(), 115, 1e-12);
  EXPECT_EQ(m.endEffector().name, "cam");
  EXPECT_TRUE(rnsim::urdfIsPlanar(RNSIM_MODELS_DIR "/paper_3r.urdf"));
  EXPECT_FALSE(rnsim::urdfIsPlanar(RNSIM_MODELS_DIR "/sat7.urdf"));
}

// The paper's planar robot through the spatial loader: the same dynamics as the planar
// backend (in-plane motion, all axes z), and the same reduced angular row (m~w, m~wm).
TEST(SpatialUrdf, PlanarRobotInTheSpatialBackendMatchesThePlanarBackend) {
  const rnsim::Model pm = rnsim::loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf");
  const sp::Model sm = sp::loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf");
  ASSERT_EQ(sm.nj(), pm.nj());
  rnsim::Data pd(pm);
  sp::Data sd(sm);
  const double phi = 0.4, wz = 0.3;
  Eigen::VectorXd qp(6), qdp(6), tau_m(3);
  qp << 0.2, -0.1, phi, -0.5, 1.2, 0.4;
  qdp << 0.05, -0.02, wz, 0.3, -0.2, 0.5;
  tau_m << 2, -1, 0.5;
  const double tau_rw = 0.7;
  const Eigen::VectorXd app = rnsim::forwardDynamicsAba(pm, pd, qp, qdp, tau_rw, tau_m);
  Eigen::VectorXd qs = Eigen::VectorXd::Zero(sm.nq()), vs = Eigen::VectorXd::Zero(sm.nv()), tau = vs;
  qs.head<2>() = qp.head<2>();
  qs.segment<4>(3) << 0, 0, std::sin(phi / 2), std::cos(phi / 2);
  qs.tail(3) = qp.tail(3);
  const Eigen::Matrix3d R = sp::rpyToMatrix<double>(0, 0, phi);
  vs.head<3>() = R.transpose() * Eigen::Vector3d(qdp(0), qdp(1), 0);
  vs(5) = wz;
  vs.tail(3) = qdp.tail(3);
  tau(5) = tau_rw;
  tau.tail(3) = tau_m;
  const Eigen::VectorXd as = sp::forwardDynamicsAba(sm, sd, qs, vs, tau);
  // inertial acceleration of the base origin: R (vdot_b + w_b x v_b)
  const Eigen::Vector3d acc = R * (as.head<3>() + vs.segment<3>(3).cross(vs.head<3>()));
  EXPECT_NEAR(acc.x(), app(0), 1e-12);
  EXPECT_NEAR(acc.y(), app(1), 1e-12);
  EXPECT_NEAR(acc.z(), 0, 1e-12);
  EXPECT_NEAR(as(5), app(2), 1e-12);
  EXPECT_NEAR(as.segment<2>(3).norm(), 0, 1e-12);
  EXPECT_LT((as.tail(3) - app.tail(3)).norm(), 1e-12);
  // the reduced angular row
  const Eigen::Vector2d g(0.1, 0.2);
  Eigen::VectorXd r(4), rd = Eigen::VectorXd::Zero(4);
  r << phi, qp.tail(3);
  rnsim::reducedDynamics(pm, pd, r, rd, g);
  Eigen::VectorXd s(7), rds = Eigen::VectorXd::Zero(6);
  s << qs.segment<4>(3), qp.tail(3);
  sp::reducedDynamics(sm, sd, s, rds, Eigen::Vector3d(g.x(), g.y(), 0));
  EXPECT_NEAR(sd.Ht(2, 2), pd.Ht(0, 0), 1e-10 * pd.Ht(0, 0));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sd.Ht(2, 3 + k), pd.Ht(0, 1 + k), 1e-10 * pd.Ht(0, 0));
}

}  // namespace
