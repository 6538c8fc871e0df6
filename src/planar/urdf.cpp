// URDF input through urdfdom. Only this file includes urdfdom headers.
#include <console_bridge/console.h>

#include <sys/stat.h>

#include <cerrno>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <mutex>
#include <sstream>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include "rnsim/io/format.hpp"
#include "rnsim/io/urdf.hpp"
#include "io/urdf_parse.hpp"

namespace rnsim {

namespace {

// Captures urdfdom's console_bridge messages so they end up in our one-line errors
// instead of on stderr.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

std::mutex& parserMutex() {
  static std::mutex m;
  return m;
}

std::string num(double v) { return formatNumber(v, 10); }

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

constexpr double kTol = 1e-9;

struct Frame {
  std::string body;            // body the frame is rigidly attached to
  Eigen::Vector2d xy{0, 0};    // frame origin in that body
  double yaw = 0;              // frame yaw in that body
};

// Turns a parsed URDF into a planar Model: one method per concern, every rejection a
// ModelError "SOURCE: what is wrong" naming the link or joint.
class PlanarBuilder {
 public:
  PlanarBuilder(const urdf::ModelInterface& u, const std::string& src, const UrdfOptions& opt)
      : u_(u), src_(src), opt_(opt) {}
  Model build();

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ModelError(src_ + ": " + what); }
  void inertialOf(const urdf::Link& l, double& m, Eigen::Vector2d& com, double& izz) const;
  void planarOrigin(const urdf::Joint& j, Eigen::Vector2d& xy, double& yaw) const;
  void jointType(const urdf::Joint& j, BodySpec& s) const;
  void jointLimits(const urdf::Joint& j, BodySpec& s) const;
  void addLink(const urdf::Link& link, ModelBuilder& builder);
  void chooseEndEffector(ModelBuilder& builder) const;

  const urdf::ModelInterface& u_;
  const std::string& src_;
  const UrdfOptions& opt_;
  std::map<std::string, Frame> frames_;  // massless fixed leaf links
  std::vector<std::string> body_order_;
};

void PlanarBuilder::inertialOf(const urdf::Link& l, double& m, Eigen::Vector2d& com, double& izz) const {
  const urdf::Inertial& in = *l.inertial;
  const urdf::Pose& p = in.origin;
  double qx, qy, qz, qw;
  p.rotation.getQuaternion(qx, qy, qz, qw);
  // izz of the link-frame tensor R I R^T (only the zz entry matters in the plane)
  const Eigen::Matrix3d R = Eigen::Quaterniond(qw, qx, qy, qz).toRotationMatrix();
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  m = in.mass;
  com = Eigen::Vector2d(p.position.x, p.position.y);
  izz = (R * I * R.transpose())(2, 2);
  if (!std::isfinite(m) || m <= 0) fail("link '" + l.name + "': mass must be > 0 kg, got " + num(m));
  if (!std::isfinite(izz) || izz < 0) fail("link '" + l.name + "': izz must be >= 0 kg m^2, got " + num(izz));
}

void PlanarBuilder::planarOrigin(const urdf::Joint& j, Eigen::Vector2d& xy, double& yaw) const {
  const urdf::Pose& p = j.parent_to_joint_origin_transform;
  if (std::abs(p.position.z) > kTol)
    fail("joint '" + j.name + "': origin z = " + num(p.position.z) + " m, a planar model needs z = 0");
  double roll, pitch, y;
  p.rotation.getRPY(roll, pitch, y);
  if (std::abs(roll) > kTol || std::abs(pitch) > kTol)
    fail("joint '" + j.name + "': origin rpy = (" + num(roll) + " " + num(pitch) + " " + num(y) +
         "), a planar model needs roll = pitch = 0");
  xy = Eigen::Vector2d(p.position.x, p.position.y);
  yaw = y;
}

void PlanarBuilder::jointType(const urdf::Joint& j, BodySpec& s) const {
  const urdf::Vector3& a = j.axis;
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      s.joint = JointType::Revolute;
      if (std::abs(a.x) > kTol || std::abs(a.y) > kTol || std::abs(std::abs(a.z) - 1) > kTol)
        fail("joint '" + j.name + "': axis (" + num(a.x) + " " + num(a.y) + " " + num(a.z) +
             ") is not +-z; a planar revolute joint needs axis \"0 0 1\" or \"0 0 -1\"");
      s.axis_sign = a.z > 0 ? 1.0 : -1.0;
      return;
    case urdf::Joint::PRISMATIC:
      s.joint = JointType::Prismatic;
      if (std::abs(a.z) > kTol || std::hypot(a.x, a.y) < kTol)
        fail("joint '" + j.name + "': prismatic axis (" + num(a.x) + " " + num(a.y) + " " + num(a.z) +
             ") must lie in the plane (z = 0)");
      s.axis = Eigen::Vector2d(a.x, a.y);
      return;
    case urdf::Joint::FIXED:
      s.joint = JointType::Fixed;
      return;
    case urdf::Joint::FLOATING:
      fail("joint '" + j.name + "': type 'floating' is not supported (only the root floats)");
    case urdf::Joint::PLANAR:
      fail("joint '" + j.name + "': type 'planar' is not supported (use revolute, prismatic or fixed)");
    default:
      fail("joint '" + j.name + "': unsupported joint type");
  }
}

void PlanarBuilder::jointLimits(const urdf::Joint& j, BodySpec& s) const {
  if (s.joint != JointType::Fixed) readJointLimits(j, src_, s.limits);
}

// A non-root link: a body on its joint, or (massless on a fixed joint, no children) a frame.
void PlanarBuilder::addLink(const urdf::Link& link, ModelBuilder& builder) {
  const urdf::Joint& j = *link.parent_joint;
  Eigen::Vector2d xy;
  double yaw;
  planarOrigin(j, xy, yaw);
  if (!link.inertial) {
    if (j.type != urdf::Joint::FIXED)
      fail("link '" + link.name + "': missing <inertial> (only a link on a fixed joint may be massless)");
    if (!link.child_links.empty()) fail("link '" + link.name + "': missing <inertial> on a link that has children");
    if (frames_.count(j.parent_link_name))
      fail("link '" + link.name + "': parent '" + j.parent_link_name + "' is massless");
    frames_[link.name] = Frame{j.parent_link_name, xy, yaw};
    return;
  }
  BodySpec s;
  s.name = link.name;
  s.parent = j.parent_link_name;
  s.joint_name = j.name;
  s.joint_xy = xy;
  s.joint_angle = yaw;
  jointType(j, s);
  jointLimits(j, s);
  inertialOf(link, s.mass, s.com, s.izz);
  try {
    builder.addBody(s);
  } catch (const ModelError& e) {
    fail(e.what());
  }
  body_order_.push_back(link.name);
}

// Named frames: every massless link on a fixed joint (a tool point). End-effector: the
// frame or link the options name; else the only frame; else the origin of the last leaf
// body. Two or more frames and no choice: an error that lists them.
void PlanarBuilder::chooseEndEffector(ModelBuilder& builder) const {
  for (const auto& [fname, f] : frames_) builder.addFrame(fname, f.body, f.xy);
  std::string ee_link = opt_.end_effector_link;
  if (ee_link.empty()) {
    if (frames_.size() > 1) {
      std::string list;
      for (const auto& fr : frames_) list += (list.empty() ? "" : ", ") + fr.first;
      fail(std::to_string(frames_.size()) + " massless tool frames (" + list +
           ") and no end-effector chosen: set model.end_effector.link in the plan (rnsim model --ee-link) to one of them");
    }
    ee_link = frames_.size() == 1 ? frames_.begin()->first : body_order_.back();
  }
  const auto f = frames_.find(ee_link);
  if (f == frames_.end()) {
    if (!u_.getLink(ee_link)) fail("end-effector link '" + ee_link + "' does not exist");
    builder.setEndEffector(ee_link, opt_.end_effector_offset, ee_link);
  } else if (opt_.end_effector_offset.isZero()) {
    builder.selectEndEffector(ee_link);
  } else {  // a point offset from the frame, in the frame's axes
    const double c = std::cos(f->second.yaw), s = std::sin(f->second.yaw);
    const Eigen::Vector2d& o = opt_.end_effector_offset;
    builder.setEndEffector(f->second.body, f->second.xy + Eigen::Vector2d(c * o.x() - s * o.y(), s * o.x() + c * o.y()),
                           ee_link + "+offset");
  }
}

Model PlanarBuilder::build() {
  const urdf::LinkConstSharedPtr root = u_.getRoot();
  if (!root) fail("no root link");
  if (!root->inertial) fail("link '" + root->name + "' (the base): missing <inertial>");
  double bm, bizz;
  Eigen::Vector2d bcom;
  inertialOf(*root, bm, bcom, bizz);
  ModelBuilder builder(u_.getName(), root->name, bm, bcom, bizz);
  body_order_ = {root->name};
  std::vector<urdf::LinkConstSharedPtr> stack{root};
  std::map<std::string, int> seen;
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    if (seen[link->name]++)
      fail("link '" + link->name + "' is the child of more than one joint (a kinematic loop); the model must be a tree");
    // reverse so that the first child is visited first
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) stack.push_back(*it);
    if (link != root) addLink(*link, builder);
  }
  chooseEndEffector(builder);
  try {
    return builder.build();
  } catch (const ModelError& e) {
    fail(e.what());
  }
}

Model build(const urdf::ModelInterface& u, const std::string& src, const UrdfOptions& opt) {
  return PlanarBuilder(u, src, opt).build();
}

}  // namespace

namespace {

// Every element below @p node, depth first (checkText bounds the nesting).
template <typename Fn>
void forEachElement(const TiXmlNode& node, Fn&& fn) {
  for (const TiXmlElement* e = node.FirstChildElement(); e; e = e->NextSiblingElement()) {
    fn(*e);
    forEachElement(*e, fn);
  }
}

long lineAt(const std::string& xml, size_t at) { return 1 + std::count(xml.begin(), xml.begin() + static_cast<long>(at), '\n'); }

// urdfdom turns an unreadable number into 0 without a word (ixx="abc", mass value="20kg",
// izz="nan"). Before parsing, every numeric attribute rnsim uses is read here from the
// text: each whitespace-separated token must be a finite number. The message names the
// file, line, element, attribute and the text found.
void checkNumericAttributes(const TiXmlDocument& doc, const std::string& src) {
  static const std::map<std::string, std::vector<std::string>> numeric = {
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"origin", {"xyz", "rpy"}},
      {"axis", {"xyz"}},
      {"limit", {"lower", "upper", "effort", "velocity"}},
  };
  forEachElement(doc, [&](const TiXmlElement& e) {
    const auto it = numeric.find(e.ValueStr());
    if (it == numeric.end()) return;
    for (const std::string& attr : it->second) {
      const char* value = e.Attribute(attr.c_str());
      if (!value) continue;
      std::istringstream tokens(value);
      std::string tok;
      bool ok = true;
      while (tokens >> tok) {
        double v = 0;
        const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
        ok = ok && r.ec == std::errc() && r.ptr == tok.data() + tok.size() && std::isfinite(v);
      }
      if (!ok)
        throw ModelError(src + ":" + std::to_string(e.Row()) + ": <" + e.ValueStr() + " " + attr + "=\"" + value +
                         "\">: expected finite numbers");
    }
  });
}

// urdfdom leaks the whole model when the joints form a cycle (its links own their
// children). Before urdfdom sees the text: every link is the child of at most one joint,
// and following parents from any link ends at a root. The joints are read with urdfdom's
// own XML parser (TinyXML 2.6, a dependency of liburdfdom-dev) exactly as urdfdom reads
// them: the <joint> children of the first <robot> element, each with the "link" attribute
// of its first <parent> and first <child> element. (An emulation of TinyXML's reading,
// which this replaced, kept diverging on the inputs the fuzzer made: entities, stray
// nodes, unquoted values.)
void checkJointTree(const TiXmlDocument& doc, const std::string& src) {
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) return;
  struct Edge {
    std::string joint, parent;
    int row = 0;
  };
  std::map<std::string, Edge> parent_of;  // child link -> its joint
  auto linkOf = [](const TiXmlElement* joint, const char* which) {
    const TiXmlElement* e = joint->FirstChildElement(which);
    const char* name = e ? e->Attribute("link") : nullptr;
    return std::string(name ? name : "");
  };
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string parent = linkOf(j, "parent"), child = linkOf(j, "child");
    if (parent.empty() || child.empty()) continue;  // urdfdom refuses the joint
    const char* name = j->Attribute("name");
    const auto [it, fresh] = parent_of.emplace(child, Edge{name ? name : "", parent, j->Row()});
    if (!fresh)
      throw ModelError(src + ":" + std::to_string(j->Row()) + ": link '" + child + "' is the child of joints '" +
                       it->second.joint + "' and '" + (name ? name : "") + "': a loop (a URDF is a tree)");
  }
  // follow parents from each link until a root or a link already known to reach one:
  // O(n log n) in all, each link walked once
  std::set<std::string> reaches_root;
  for (const auto& [link, edge] : parent_of) {
    std::vector<std::string> path = {link};
    std::set<std::string> on_path = {link};
    for (std::string at = link; parent_of.count(at) && !reaches_root.count(at);) {
      at = parent_of.at(at).parent;
      path.push_back(at);
      if (!on_path.insert(at).second) {
        std::string loop = at;
        for (size_t i = path.size() - 1; i-- > 0 && path[i] != at;) loop = path[i] + " -> " + loop;
        throw ModelError(src + ":" + std::to_string(parent_of.at(at).row) + ": the joints form a loop (" + at +
                         " -> " + loop + "; a URDF is a tree)");
      }
    }
    reaches_root.insert(path.begin(), path.end());
  }
}

// TinyXML (inside urdfdom) reads past its buffer on truncated UTF-8 and stops at a NUL:
// only well-formed UTF-8 without NUL bytes reaches it.
void checkText(const std::string& xml, const std::string& src) {
  auto fail = [&](size_t at, const char* what, const char* hint = " (a URDF must be UTF-8 text)") {
    throw ModelError(src + ":" + std::to_string(lineAt(xml, at)) + ": " + what + " at byte " + std::to_string(at) + hint);
  };
  for (size_t i = 0; i < xml.size();) {
    const unsigned char c = static_cast<unsigned char>(xml[i]);
    if (c == 0) fail(i, "NUL byte");
    const int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (len == 0 || i + static_cast<size_t>(len) > xml.size()) fail(i, "malformed or truncated UTF-8");
    for (int k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(xml[i + static_cast<size_t>(k)]) >> 6) != 0x2) fail(i, "malformed UTF-8");
    i += static_cast<size_t>(len);
  }
  // TinyXML parses nested elements recursively: bound the nesting depth (a URDF needs 3)
  constexpr int kMaxDepth = 256;
  int depth = 0;
  for (size_t lt = xml.find('<'); lt != std::string::npos; lt = xml.find('<', lt + 1)) {
    if (xml.compare(lt, 4, "<!--") == 0) {
      lt = xml.find("-->", lt + 4);
      if (lt == std::string::npos) break;
      continue;
    }
    const size_t gt = xml.find('>', lt);
    if (gt == std::string::npos) break;  // urdfdom reports the malformed XML
    if (xml[lt + 1] == '?' || xml[lt + 1] == '!') continue;
    if (xml[lt + 1] == '/') {
      --depth;
    } else if (xml[gt - 1] != '/' && ++depth > kMaxDepth) {
      fail(lt, "elements nested deeper than 256 levels", "");
    }
  }
}

}  // namespace

urdf::ModelInterfaceSharedPtr parseUrdfChecked(const std::string& xml, const std::string& source_name) {
  checkText(xml, source_name);
  {
    // rnsim's checks read the text with urdfdom's XML parser, as urdfdom will; a text it
    // cannot parse is left to urdfdom to report
    TiXmlDocument doc;
    doc.Parse(xml.c_str());
    if (!doc.Error()) {
      checkNumericAttributes(doc, source_name);
      checkJointTree(doc, source_name);
    }
  }
  urdf::ModelInterfaceSharedPtr u;
  std::string err;
  {
    std::lock_guard<std::mutex> lock(parserMutex());
    CaptureHandler h;
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&h);
    try {
      u = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      h.first_error = e.what();
    }
    console_bridge::useOutputHandler(previous);
    err = h.first_error;
  }
  if (!u) throw ModelError(source_name + ": not a valid URDF: " + oneLine(err.empty() ? "parse failed" : err));
  return u;
}

std::string urdfLocation(const std::string& xml, const std::string& src, const char* element, const std::string& name) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  int row = 0;
  if (!doc.Error())
    forEachElement(doc, [&](const TiXmlElement& e) {
      const char* n = e.Attribute("name");
      if (row == 0 && e.ValueStr() == element && n && name == n) row = e.Row();
    });
  return row > 0 ? src + ":" + std::to_string(row) : src;
}

// URDF: lower/upper bound revolute and prismatic joints (not continuous ones; both 0 means
// not given); velocity and effort of 0 mean "not given" (ROS's convention for passive joints).
void readJointLimits(const urdf::Joint& j, const std::string& src, JointLimits& out) {
  if (!j.limits) return;
  const urdf::JointLimits& l = *j.limits;
  if (!std::isfinite(l.lower) || !std::isfinite(l.upper) || l.velocity < 0 || l.effort < 0 || l.lower > l.upper)
    throw ModelError(src + ": joint '" + j.name + "': <limit lower=\"" + num(l.lower) + "\" upper=\"" + num(l.upper) +
                     "\" velocity=\"" + num(l.velocity) + "\" effort=\"" + num(l.effort) +
                     "\"> needs lower <= upper and velocity, effort >= 0");
  if (j.type != urdf::Joint::CONTINUOUS && (l.lower != 0 || l.upper != 0)) {
    out.lower = l.lower;
    out.upper = l.upper;
  }
  if (l.velocity > 0) out.velocity = l.velocity;
  if (l.effort > 0) out.effort = l.effort;
}

std::string readUrdfFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw ModelError(path + ": cannot open URDF file (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw ModelError(path + ": the URDF file is not a regular file");
  if (st.st_size > (64 << 20)) throw ModelError(path + ": the URDF file is larger than 64 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path + ": cannot open URDF file (does it exist?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Model loadUrdfString(const std::string& xml, const std::string& source_name, const UrdfOptions& options) {
  return build(*parseUrdfChecked(xml, source_name), source_name, options);
}

Model loadUrdf(const std::string& path, const UrdfOptions& options) {
  return loadUrdfString(readUrdfFile(path), path, options);
}

}  // namespace rnsim
