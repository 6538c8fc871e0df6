// The unit tests' shared robots, laws and probes (fixtures.hpp), compiled once.
#include "fixtures.hpp"

namespace rnsim_test {

rnsim::Model paperModel() { return rnsim::loadUrdf(RNSIM_MODELS_DIR "/paper_3r.urdf"); }

rnsim::Model branchedModel() {
  using rnsim::BodySpec;
  using rnsim::JointType;
  rnsim::ModelBuilder b("branched", "base", 300.0, Eigen::Vector2d(0.05, -0.02), 25.0);
  auto add = [&](const char* name, const char* parent, const char* joint, JointType t,
                 Eigen::Vector2d xy, double yaw, double m, Eigen::Vector2d com, double izz,
                 double sign = 1.0, Eigen::Vector2d axis = Eigen::Vector2d::UnitX()) {
    BodySpec s;
    s.name = name; s.parent = parent; s.joint_name = joint; s.joint = t; s.joint_xy = xy;
    s.joint_angle = yaw; s.mass = m; s.com = com; s.izz = izz; s.axis_sign = sign; s.axis = axis;
    b.addBody(s);
  };
  add("a1", "base", "ja1", JointType::Revolute, {0.0, 0.4}, 0.3, 12.0, {0.4, 0.05}, 0.9);
  add("a2", "a1", "ja2", JointType::Prismatic, {0.8, 0.0}, 0.0, 6.0, {0.1, 0.0}, 0.2, 1.0, {1.0, 0.2});
  add("a3", "a2", "ja3", JointType::Revolute, {0.3, 0.0}, -0.2, 4.0, {0.25, -0.03}, 0.1, -1.0);
  add("b1", "base", "jb1", JointType::Revolute, {0.1, -0.4}, -1.2, 10.0, {0.35, 0.0}, 0.6);
  add("b2", "b1", "jb2", JointType::Fixed, {0.7, 0.0}, 0.5, 3.0, {0.1, 0.1}, 0.05);
  add("b3", "b2", "jb3", JointType::Revolute, {0.2, 0.0}, 0.0, 5.0, {0.3, 0.0}, 0.15);
  b.setEndEffector("a3", Eigen::Vector2d(0.5, 0.0), "tip");
  return b.build();
}

std::vector<rnsim::Model> testModels() { return {paperModel(), branchedModel(), rnsim::planarChain(6)}; }

std::vector<std::shared_ptr<const rnsim::RateLaw>> oneLawOfEachKind() {
  using namespace rnsim;
  std::vector<std::shared_ptr<const RateLaw>> laws;
  const EndEffectorTarget tA{EndEffectorTarget::Frame::A, Eigen::Vector2d(-0.4, 0.5)};
  SplitPtpLaw s;
  s.target = tA;
  laws.push_back(makeLaw(s));
  FarTransposeLaw f;
  f.target = tA;
  laws.push_back(makeLaw(f));
  RnsPinvLaw p;
  p.target = {EndEffectorTarget::Frame::Inertial, Eigen::Vector2d(-1.2, 1.4)};
  p.path_time = 8;
  p.damping = 0.01;
  laws.push_back(makeLaw(p));
  JointQuinticLaw q;
  q.joints = {1, 2};
  q.goal = Eigen::Vector2d(2.5, -0.4);
  q.duration = 10;
  q.attitude_joints = {0};
  laws.push_back(makeLaw(q));
  return laws;
}

LawProbe::LawProbe(const rnsim::Model& model)
    : m(model), md(model.cast<rnsim::DualD>()), d(m), dd(md), terms(m.nj()), dterms(m.nj()), ws(m.nj()),
      dws(m.nj()), dtheta_in(m.nj()) {}

const rnsim::PlanarTerms& LawProbe::termsAt(rnsim::TaskFrame frame, const Eigen::VectorXd& theta, double phi_b) {
  rnsim::computeFloatingBaseTerms(m, d, phi_b, theta, com, frame, terms);
  return terms;
}

rnsim::PhaseState LawProbe::begin(const rnsim::RateLaw& law, const Eigen::VectorXd& theta, double phi_b) {
  return law.begin(termsAt(law.taskFrame(), theta, phi_b));
}

void LawProbe::rates(const rnsim::RateLaw& law, const rnsim::PhaseState& st, double t, const Eigen::VectorXd& theta,
                     double phi_b, Eigen::VectorXd& out) {
  law.rates(termsAt(law.taskFrame(), theta, phi_b), st, t, ws, out);
}

void LawProbe::dualRates(const rnsim::RateLaw& law, const rnsim::PhaseState& st, double t,
                         const Eigen::VectorXd& theta, double phi_b, double wb, const Eigen::VectorXd& dtheta,
                         rnsim::VectorXdual& out) {
  using rnsim::DualD;
  for (int i = 0; i < m.nj(); ++i) dtheta_in(i) = DualD(theta(i), dtheta(i));
  const Eigen::Matrix<DualD, 2, 1> c(DualD(com.x()), DualD(com.y()));
  rnsim::computeFloatingBaseTerms(md, dd, DualD(phi_b, wb), dtheta_in, c, law.taskFrame(), dterms);
  law.rates(dterms, st, DualD(t, 1.0), dws, out);
}

Eigen::VectorXd randomVector(std::mt19937& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

}  // namespace rnsim_test
