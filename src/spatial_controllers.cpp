// The reactionless rate laws in spatial plans (src/spatial_controllers.hpp).
#include "spatial_controllers.hpp"

#include <limits>

#include "rnsim/control/laws.hpp"
#include "rnsim/control/registry.hpp"
#include "rnsim/control/split.hpp"
#include "rnsim/control/wheel.hpp"
#include "rnsim/spatial/terms.hpp"

namespace rnsim::spatial {

namespace {

using namespace yamlio;

// A key's default as the registry declares it for the planar controller of that name.
double registryDefault(const std::string& controller, const std::string& key) {
  const ParamSpec* p = rnsim::controller(controller).param(key);
  return p ? p->default_value : std::numeric_limits<double>::quiet_NaN();
}

double numberKey(const Field& f, const std::string& controller, const std::string& key, bool positive) {
  if (!f.has(key)) return registryDefault(controller, key);
  return positive ? f[key].positive() : f[key].nonNegative();
}

// goal: {ee: [x, y, z], frame: inertial|A, tolerance}
EndEffectorTarget readGoal(const Field& goal, bool frame_A, double& tolerance) {
  goal.allowOnly({"ee", "frame", "tolerance"});
  EndEffectorTarget t;
  const Field ee = goal["ee"];
  if (ee.node().IsSequence() && ee.size() == 2)
    ee.fail("a spatial robot's end-effector goal has 3 coordinates [x, y, z] (m), got 2");
  t.position = ee.vector(3);
  if (goal.has("frame")) {
    t.frame = goal["frame"].choice({"inertial", "A"}) == "A" ? TaskFrame::A : TaskFrame::Inertial;
    if (t.frame == TaskFrame::A && !frame_A) goal["frame"].fail("this controller takes inertial targets only");
  }
  tolerance = positiveOr(goal, "tolerance", kDefaultEndEffectorTolerance);
  return t;
}

// kv: one number (times the identity) or [kx, ky, kz], each > 0
Eigen::Matrix3d gain3(const Field& f, const std::string& key, double def) {
  if (!f.has(key)) return Eigen::Matrix3d::Identity() * def;
  const Field v = f[key];
  if (!v.node().IsSequence()) return Eigen::Matrix3d::Identity() * v.positive();
  const Eigen::Vector3d d = v.vector(3);
  for (int i = 0; i < 3; ++i)
    if (!(d(i) > 0)) v.at(static_cast<size_t>(i)).fail("gains must be > 0, got " + v.at(static_cast<size_t>(i)).shown());
  return d.asDiagonal();
}

// attitude_joints: three distinct joints (numbers 1..n or names); checked at the start
// posture when it is known
AttitudeJoints<3> attitudeJoints(const Field& f, const Model& m, const Eigen::VectorXd& theta_start,
                                 const AttitudeJoints<3>& def) {
  AttitudeJoints<3> a = def;
  if (m.nj() < 4) f.fail("a spatial split-joint law needs at least 4 joints (3 attitude joints and a free one)");
  if (f.has("attitude_joints")) {
    const Field v = f["attitude_joints"];
    if (!v.node().IsSequence() || v.size() != 3) v.fail("expected 3 joints (numbers or names), got " + v.shown());
    for (size_t i = 0; i < 3; ++i) {
      a[i] = jointRef(v.at(i), m);
      for (size_t j = 0; j < i; ++j)
        if (a[j] == a[i]) v.at(i).fail("joint listed twice");
    }
  }
  if (theta_start.size() == m.nj()) {
    Data d(m);
    SpatialTerms t(m.nj());
    Eigen::VectorXd s(4 + m.nj());
    s << 0, 0, 0, 1, theta_start;
    computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::Inertial, t);
    const double c = attitudeBlockCondition<3>(t.Hwm, a);
    if (!(c > kSplitConditionThreshold)) {
      double best_c = 0;
      const auto best = bestAttitudeJoints<3>(t.Hwm, &best_c);
      const Field at = f.has("attitude_joints") ? f["attitude_joints"] : f;
      if (!(best_c > kSplitConditionThreshold))
        at.fail("H~_wm has rank < 3 at the start posture: no three joints can absorb the base's reaction there "
                "(a singular posture for eq. 7; start from another posture or use a transposed-FAR law)");
      at.fail("the attitude joints' block of H~_wm is singular at the start posture (condition " + fmt(c) +
              "): they cannot absorb the reaction; the best-conditioned joints there are [" + m.jointName(best[0]) + ", " +
              m.jointName(best[1]) + ", " + m.jointName(best[2]) + "] (condition " + fmt(best_c) + ")");
    }
  }
  return a;
}

// joints: controlled joints (default: all but @p skip); goal: {joints_deg: [one per controlled joint]}
std::vector<int> controlledJoints(const Field& f, const Model& m, const AttitudeJoints<3>& skip) {
  std::vector<int> js;
  if (f.has("joints")) {
    const Field v = f["joints"];
    if (!v.node().IsSequence() || v.size() == 0) v.fail("expected a non-empty list of joints, got " + v.shown());
    for (size_t i = 0; i < v.size(); ++i) {
      const int k = jointRef(v.at(i), m);
      if (std::find(js.begin(), js.end(), k) != js.end()) v.at(i).fail("joint listed twice");
      if (std::find(skip.begin(), skip.end(), k) != skip.end()) v.at(i).fail("an attitude joint cannot also be in 'joints'");
      js.push_back(k);
    }
    return js;
  }
  for (int k = 0; k < m.nj(); ++k)
    if (std::find(skip.begin(), skip.end(), k) == skip.end()) js.push_back(k);
  return js;
}

Eigen::VectorXd jointGoal(const Field& f, const Model& m, const std::vector<int>& js) {
  const Field goal = f["goal"];
  goal.allowOnly({"joints_deg"});
  const Field v = goal["joints_deg"];
  const Eigen::VectorXd g = v.vector(static_cast<int>(js.size()));
  Eigen::VectorXd out(static_cast<Eigen::Index>(js.size()));
  for (size_t i = 0; i < js.size(); ++i)
    out(static_cast<Eigen::Index>(i)) =
        g(static_cast<Eigen::Index>(i)) * (m.bodies[m.dof_body[js[i]]].joint == JointType::Revolute ? kDeg : 1.0);
  return out;
}

// the phase's goal vector (dim n, NaN for joints the law does not drive)
Eigen::VectorXd fullGoal(const Model& m, const std::vector<int>& js, const Eigen::VectorXd& g) {
  Eigen::VectorXd full = Eigen::VectorXd::Constant(m.nj(), std::numeric_limits<double>::quiet_NaN());
  for (size_t i = 0; i < js.size(); ++i) full(js[i]) = g(static_cast<Eigen::Index>(i));
  return full;
}

// rw_attitude: wheel: {kp, kd}; the model's wheel axes must span 3-D space
void wheelAttitude(const Field& f, const Model& m, TorquePhase& ph) {
  ph.wheel_attitude = true;
  if (f.has("wheel")) {
    const Field w = f["wheel"];
    w.allowOnly({"kp", "kd"});
    ph.wheel_gains.kp = positiveOr(w, "kp", ph.wheel_gains.kp);
    ph.wheel_gains.kd = positiveOr(w, "kd", ph.wheel_gains.kd);
  }
  if (f.has("wheel_torques_Nm")) f["wheel_torques_Nm"].fail("rw_attitude sets the wheel torques itself");
  Eigen::Matrix3Xd A(3, m.nw());
  for (int k = 0; k < m.nw(); ++k) A.col(k) = m.wheels[k].axis;
  try {
    if (m.nw() < 3) throw ControlError("");
    Eigen::VectorXd tau(m.nw());
    allocateWheelTorques(A, Eigen::Vector3d::Zero(), tau);
  } catch (const ControlError&) {
    f["controller"].fail("rw_attitude needs reaction wheels whose axes span 3-D space (model.wheels; this robot has " +
                         std::to_string(m.nw()) + (m.nw() == 1 ? " wheel)" : " wheels)"));
  }
}

FarTransposeLaw farTransposeKeys(const Field& f) {
  FarTransposeLaw l;
  l.K_v = gain3(f, "kv", registryDefault("far_transpose", "kv"));
  l.ramp_time = numberKey(f, "far_transpose", "ramp_time", false);
  return l;
}

SplitPtpLaw splitPtpKeys(const Field& f, const Model& m, const Eigen::VectorXd& theta_start) {
  SplitPtpLaw l;
  l.K_p = numberKey(f, "split_ptp", "kp", true);
  l.ramp_time = numberKey(f, "split_ptp", "ramp_time", false);
  l.attitude_joints = attitudeJoints(f, m, theta_start, SplitPtpLaw::firstJoints());
  return l;
}

}  // namespace

const std::vector<std::string>& sweepControllerNames() {
  static const std::vector<std::string> names = {"far_transpose", "split_ptp"};
  return names;
}

SweepLaw parseSweepLaw(const Field& f, const std::string& name, const Model& m) {
  std::vector<std::string> keys = rateControllerKeys(name);
  keys.erase(std::remove(keys.begin(), keys.end(), "goal"), keys.end());
  keys.push_back("controller");
  f.allowOnly(keys);
  SweepLaw l;
  l.kind = name;
  if (name == "far_transpose") {
    const FarTransposeLaw law = farTransposeKeys(f);
    l.make = [law](const EndEffectorTarget& t) {
      FarTransposeLaw c = law;
      c.target = t;
      return makeLaw(c);
    };
  } else {
    const SplitPtpLaw law = splitPtpKeys(f, m, Eigen::VectorXd());
    l.make = [law](const EndEffectorTarget& t) {
      SplitPtpLaw c = law;
      c.target = t;
      return makeLaw(c);
    };
  }
  return l;
}

const std::vector<std::string>& rateControllerNames() {
  static const std::vector<std::string> names = {"far_transpose", "rns_pinv", "split_ptp", "joint_pd_quintic",
                                                 "rw_attitude", "rns_joint_ptp"};
  return names;
}

std::vector<std::string> rateControllerKeys(const std::string& name) {
  if (name == "far_transpose") return {"goal", "kv", "ramp_time"};
  if (name == "rns_pinv") return {"goal", "gain", "path_time", "damping"};
  if (name == "split_ptp") return {"goal", "kp", "ramp_time", "attitude_joints"};
  if (name == "joint_pd_quintic") return {"goal", "gain", "joints", "attitude_joints"};
  if (name == "rw_attitude") return {"goal", "gain", "joints", "wheel"};
  return {"goal", "gain", "joints"};  // rns_joint_ptp
}

void parseRatePhase(const Field& f, const std::string& name, const Model& m, const Eigen::VectorXd& theta_start,
                    TorquePhase& ph) {
  ph.law = TorquePhase::Law::Rate;
  if (name == "far_transpose") {
    FarTransposeLaw l = farTransposeKeys(f);
    l.target = readGoal(f["goal"], true, ph.goal_tolerance);
    ph.rate_law = makeLaw(l);
  } else if (name == "rns_pinv") {
    RnsPinvLaw l;
    l.target = readGoal(f["goal"], false, ph.goal_tolerance);
    l.gain = numberKey(f, name, "gain", false);
    l.path_time = f.has("path_time") ? f["path_time"].positive() : ph.duration;
    l.damping = numberKey(f, name, "damping", false);
    ph.rate_law = makeLaw(l);
  } else if (name == "split_ptp") {
    SplitPtpLaw l = splitPtpKeys(f, m, theta_start);
    l.target = readGoal(f["goal"], true, ph.goal_tolerance);
    ph.rate_law = makeLaw(l);
  } else if (name == "joint_pd_quintic" || name == "rw_attitude") {
    JointQuinticLaw l;
    l.gain = numberKey(f, name, "gain", true);
    if (f.has("attitude_joints")) l.attitude_joints = attitudeJoints(f, m, theta_start, l.attitude_joints);
    if (name == "rw_attitude") wheelAttitude(f, m, ph);
    l.joints = controlledJoints(f, m, l.attitude_joints);
    l.goal = jointGoal(f, m, l.joints);
    l.duration = ph.duration;
    ph.goal = fullGoal(m, l.joints, l.goal);
    if (name == "rw_attitude") {
      RwAttitudeLaw r;
      static_cast<JointQuinticLaw&>(r) = l;
      ph.rate_law = makeLaw(r);
    } else {
      ph.rate_law = makeLaw(l);
    }
  } else {
    RnsJointPtpLaw l;
    l.gain = numberKey(f, name, "gain", true);
    const std::vector<int> js = controlledJoints(f, m, JointQuinticLaw::noAttitudeJoints());
    l.goal = fullGoal(m, js, jointGoal(f, m, js));
    ph.goal = l.goal;
    ph.rate_law = makeLaw(l);
  }
}

}  // namespace rnsim::spatial
