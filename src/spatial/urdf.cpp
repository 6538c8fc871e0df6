// URDF input of the spatial backend through urdfdom (shared parse: urdf_parse.hpp).
#include <Eigen/Geometry>
#include <map>

#include "rnsim/io/format.hpp"
#include "rnsim/io/urdf.hpp"
#include "io/urdf_parse.hpp"

namespace rnsim {

namespace {

constexpr double kPlanarTol = 1e-9;

std::string num(double v) { return formatNumber(v, 10); }

std::string vec(const urdf::Vector3& a) { return "(" + num(a.x) + " " + num(a.y) + " " + num(a.z) + ")"; }

void pose(const urdf::Pose& p, Eigen::Matrix3d& R, Eigen::Vector3d& t) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  R = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
}

bool jointIsPlanar(const urdf::Joint& j) {
  const urdf::Pose& p = j.parent_to_joint_origin_transform;
  double r, pi, y;
  p.rotation.getRPY(r, pi, y);
  if (std::abs(p.position.z) > kPlanarTol || std::abs(r) > kPlanarTol || std::abs(pi) > kPlanarTol) return false;
  const urdf::Vector3& a = j.axis;
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return std::abs(a.x) <= kPlanarTol && std::abs(a.y) <= kPlanarTol;
    case urdf::Joint::PRISMATIC: return std::abs(a.z) <= kPlanarTol;
    case urdf::Joint::FIXED: return true;
    default: return false;
  }
}

// Turns a parsed URDF into a spatial Model; every rejection "SOURCE:LINE: ..." naming the
// link or joint.
class SpatialBuilder {
 public:
  SpatialBuilder(const urdf::ModelInterface& u, const std::string& xml, const std::string& src,
                 const spatial::UrdfOptions& opt)
      : u_(u), xml_(xml), src_(src), opt_(opt) {}
  spatial::Model build();

 private:
  [[noreturn]] void fail(const char* element, const std::string& name, const std::string& what) const {
    throw ModelError(urdfLocation(xml_, src_, element, name) + ": " + element + " '" + name + "': " + what);
  }
  void inertialOf(const urdf::Link& l, double& m, Eigen::Vector3d& com, Eigen::Matrix3d& I) const;
  void jointOf(const urdf::Joint& j, spatial::BodySpec& s) const;
  void addLink(const urdf::Link& link, spatial::ModelBuilder& b);
  void chooseEndEffector(spatial::ModelBuilder& b) const;

  struct ToolFrame {
    std::string body;
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
  };
  const urdf::ModelInterface& u_;
  const std::string& xml_;
  const std::string& src_;
  const spatial::UrdfOptions& opt_;
  std::map<std::string, ToolFrame> frames_;
};

void SpatialBuilder::inertialOf(const urdf::Link& l, double& m, Eigen::Vector3d& com, Eigen::Matrix3d& I) const {
  const urdf::Inertial& in = *l.inertial;
  Eigen::Matrix3d R;
  pose(in.origin, R, com);
  Eigen::Matrix3d Ii;
  Ii << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  I = R * Ii * R.transpose();
  m = in.mass;
  if (!std::isfinite(m) || m < 0) fail("link", l.name, "mass must be >= 0 kg, got " + num(m));
  const std::string p = spatial::inertiaProblem(Ii);
  if (!p.empty()) fail("link", l.name, "<inertia> " + p);
}

void SpatialBuilder::jointOf(const urdf::Joint& j, spatial::BodySpec& s) const {
  pose(j.parent_to_joint_origin_transform, s.joint_rotation, s.joint_origin);
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: s.joint = JointType::Revolute; break;
    case urdf::Joint::PRISMATIC: s.joint = JointType::Prismatic; break;
    case urdf::Joint::FIXED: s.joint = JointType::Fixed; return;
    case urdf::Joint::FLOATING: fail("joint", j.name, "type 'floating' inside the tree is not supported (only the base floats)");
    case urdf::Joint::PLANAR: fail("joint", j.name, "type 'planar' is not supported (use revolute, prismatic or fixed)");
    default: fail("joint", j.name, "unsupported joint type");
  }
  const urdf::Vector3& a = j.axis;
  const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  if (!(n > 1e-12)) fail("joint", j.name, "axis " + vec(a) + " is zero; a moving joint needs a unit axis");
  if (std::abs(n - 1) > 1e-6) fail("joint", j.name, "axis " + vec(a) + " has length " + num(n) + ", expected a unit vector");
  s.axis = Eigen::Vector3d(a.x, a.y, a.z) / n;
  readJointLimits(j, src_, s.limits);
}

void SpatialBuilder::addLink(const urdf::Link& link, spatial::ModelBuilder& b) {
  const urdf::Joint& j = *link.parent_joint;
  spatial::BodySpec s;
  s.name = link.name;
  s.parent = j.parent_link_name;
  s.joint_name = j.name;
  jointOf(j, s);
  if (!link.inertial) {
    if (s.joint != JointType::Fixed)
      fail("link", link.name, "missing <inertial> on a moving joint ('" + j.name + "'): a moving body needs mass");
    if (link.child_links.empty()) {  // a tool frame (a frame has no children, so no frame is a parent)
      frames_[link.name] = ToolFrame{s.parent, s.joint_rotation, s.joint_origin};
      return;
    }
  } else {
    inertialOf(link, s.mass, s.com, s.inertia);
  }
  try {
    b.addBody(s);
    if (s.joint != JointType::Fixed) {  // the builder checks this at build(); here the error gets its line
      spatial::Body body;
      body.name = s.name;
      body.joint_name = s.joint_name;
      body.joint = s.joint;
      body.axis = s.axis;
      body.mass = s.mass;
      body.com = s.com;
      body.inertia = s.inertia;
      spatial::detail::checkJointInertia(u_.getName(), body);
    }
  } catch (const ModelError& e) {
    throw ModelError(urdfLocation(xml_, src_, s.joint == JointType::Fixed ? "link" : "joint",
                                  s.joint == JointType::Fixed ? link.name : j.name) + ": " + e.what());
  }
}

void SpatialBuilder::chooseEndEffector(spatial::ModelBuilder& b) const {
  for (const auto& [name, f] : frames_) b.addFrame(name, f.body, f.t, f.R);
  std::string ee = opt_.end_effector_link;
  if (ee.empty()) {
    if (frames_.size() > 1) {
      std::string list;
      for (const auto& f : frames_) list += (list.empty() ? "" : ", ") + f.first;
      throw ModelError(src_ + ": " + std::to_string(frames_.size()) + " massless tool frames (" + list +
                       ") and no end-effector chosen: set model.end_effector.link (rnsim model --ee-link) to one of them");
    }
    if (frames_.empty()) return;  // the builder's default: the last body's origin
    ee = frames_.begin()->first;
  }
  const Eigen::Vector3d& o = opt_.end_effector_offset;
  const auto f = frames_.find(ee);
  if (f == frames_.end()) {
    if (!u_.getLink(ee)) throw ModelError(src_ + ": end-effector link '" + ee + "' does not exist");
    b.addFrame(ee + (o.isZero() ? "" : "+offset"), ee, o);
    b.selectEndEffector(ee + (o.isZero() ? "" : "+offset"));
  } else if (o.isZero()) {
    b.selectEndEffector(ee);
  } else {
    b.addFrame(ee + "+offset", f->second.body, f->second.t + f->second.R * o, f->second.R);
    b.selectEndEffector(ee + "+offset");
  }
}

spatial::Model SpatialBuilder::build() {
  const urdf::LinkConstSharedPtr root = u_.getRoot();
  if (!root) throw ModelError(src_ + ": no root link");
  if (!root->inertial) fail("link", root->name, "(the base) missing <inertial>");
  double m;
  Eigen::Vector3d com;
  Eigen::Matrix3d I;
  inertialOf(*root, m, com, I);
  if (!(m > 0)) fail("link", root->name, "(the base) mass must be > 0 kg, got " + num(m));
  spatial::ModelBuilder b(u_.getName(), root->name, m, com, I);
  std::vector<urdf::LinkConstSharedPtr> stack{root};
  while (!stack.empty()) {  // parents before children, children in file order
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) stack.push_back(*it);
    if (link != root) addLink(*link, b);
  }
  chooseEndEffector(b);
  try {
    return b.build();
  } catch (const ModelError& e) {
    throw ModelError(src_ + ": " + e.what());
  }
}

}  // namespace

bool urdfIsPlanar(const std::string& path) {
  const urdf::ModelInterfaceSharedPtr u = parseUrdfChecked(readUrdfFile(path), path);
  for (const auto& [name, j] : u->joints_)
    if (!jointIsPlanar(*j)) return false;
  return true;
}

}  // namespace rnsim

namespace rnsim::spatial {

Model loadUrdfString(const std::string& xml, const std::string& source_name, const UrdfOptions& options) {
  const urdf::ModelInterfaceSharedPtr u = parseUrdfChecked(xml, source_name);
  return SpatialBuilder(*u, xml, source_name, options).build();
}

Model loadUrdf(const std::string& path, const UrdfOptions& options) {
  return loadUrdfString(readUrdfFile(path), path, options);
}

}  // namespace rnsim::spatial
