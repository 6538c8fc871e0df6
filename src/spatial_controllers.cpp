// The reactionless rate laws in spatial plans (src/spatial_controllers.hpp).
#include "spatial_controllers.hpp"

#include <limits>
#include <type_traits>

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

// goal: {ee: [x, y, z], frame: inertial|A, tolerance}; a target of frame {A} beyond the
// arm's full reach from joint 1 (chainReach: no posture gets there) is refused
EndEffectorTarget readGoal(const Field& goal, bool frame_A, double& tolerance, const Model& m) {
  goal.allowOnly({"ee", "frame", "tolerance", "orientation_rpy_deg", "quaternion", "orientation_tolerance_deg"});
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
  if (t.frame == TaskFrame::A) {
    double reach = 0;
    try {
      reach = chainReach(m);
    } catch (const ModelError& e) {
      goal["frame"].fail(e.what());
    }
    if (t.position.norm() > reach)
      ee.fail("target [" + fmt(t.position(0)) + ", " + fmt(t.position(1)) + ", " + fmt(t.position(2)) + "] m of {A} is " +
              fmt(t.position.norm()) + " m from joint 1, beyond the arm's reach of " + fmt(reach) + " m");
  }
  return t;
}

// The goal's orientation (orientation_rpy_deg: URDF roll-pitch-yaw, or quaternion: [x, y, z,
// w], in the goal's frame) into R, its tolerance [rad]; false if the goal has none.
bool readOrientation(const Field& goal, Eigen::Matrix3d& R, double& tolerance) {
  const bool rpy = goal.has("orientation_rpy_deg"), quat = goal.has("quaternion");
  if (rpy && quat) goal["quaternion"].fail("give orientation_rpy_deg or quaternion, not both");
  if (!rpy && !quat) {
    if (goal.has("orientation_tolerance_deg")) goal["orientation_tolerance_deg"].fail("the goal has no orientation");
    return false;
  }
  if (rpy) {
    const Eigen::Vector3d a = goal["orientation_rpy_deg"].vector(3) * kDeg;
    R = rpyToMatrix<double>(a(0), a(1), a(2));
  } else {
    const Field qf = goal["quaternion"];
    const Eigen::Vector4d q = qf.vector(4);
    if (!(std::abs(q.norm() - 1) < 1e-6)) qf.fail("must be a unit quaternion [x, y, z, w], |q| = " + fmt(q.norm()));
    R = quaternionToMatrix<double>(q);
  }
  tolerance = positiveOr(goal, "orientation_tolerance_deg", kDefaultOrientationToleranceDeg) * kDeg;
  return true;
}

// A pose target from a position target and an orientation.
PoseTarget poseTarget(const EndEffectorTarget& t, const Eigen::Matrix3d& R) {
  PoseTarget p;
  p.frame = t.frame;
  p.position << t.position, matrixToRotationVector<double>(R);
  return p;
}

// A pose task on a robot whose RNS (n - 3) is smaller than 6: a note (the law descends in
// that subspace and generally stops short), or for eq. (4) without damping an error.
void poseTaskDimension(const Field& f, const Model& m, bool pinv, double damping, std::vector<std::string>& notes,
                       const std::string& phase) {
  const int rns = m.nj() - 3;
  if (rns >= 6) return;
  const std::string what = "a pose goal (position and orientation: 6 task dimensions) on a robot whose reaction null "
                           "space has dimension n - 3 = " + std::to_string(rns) + " (" + std::to_string(m.nj()) + " joints)";
  if (pinv && !(damping > 0))
    f["goal"].fail(what + ": eq. (4) cannot track it (J_FAR has rank <= " + std::to_string(rns) +
                   " < 6); give damping > 0 for a least-squares compromise, drop the orientation, or use a robot with "
                   ">= 9 joints");
  notes.push_back("phase '" + phase + "': " + what + ": reactionless motion spans at most " + std::to_string(rns) +
                  " of the 6 directions, so the law generally stops short of the pose");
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

// H~_wm at posture theta (base at rest, identity attitude: H~_wm does not depend on it).
Eigen::Matrix3Xd hwmAt(const Model& m, const Eigen::VectorXd& theta) {
  Data d(m);
  SpatialTerms t(m.nj());
  Eigen::VectorXd s(4 + m.nj());
  s << 0, 0, 0, 1, theta;
  computeFloatingBaseTerms(m, d, s, Eigen::Vector3d::Zero(), TaskFrame::Inertial, t);
  return t.Hwm;
}

std::string jointList(const Model& m, const AttitudeJoints<3>& a) {
  return "[" + m.jointName(a[0]) + ", " + m.jointName(a[1]) + ", " + m.jointName(a[2]) + "]";
}

bool isAuto(const Field& f) {
  return f.has("attitude_joints") && f["attitude_joints"].node().IsScalar() && f["attitude_joints"].text() == "auto";
}

// The best-conditioned attitude joints at theta (bestAttitudeJoints); ControlError if no
// three joints can absorb the reaction there.
AttitudeJoints<3> autoAttitudeJoints(const Model& m, const Eigen::VectorXd& theta, double& condition) {
  const AttitudeJoints<3> a = bestAttitudeJoints<3>(hwmAt(m, theta), &condition);
  if (!(condition > kSplitConditionThreshold))
    throw ControlError("attitude_joints auto: H~_wm has rank < 3 at the start posture (no three joints can absorb the "
                       "base's reaction there)");
  return a;
}

// attitude_joints: three distinct joints (numbers 1..n or names), or auto (the best-
// conditioned block of H~_wm at the start posture, which must then be known: @p note says
// which); checked at the start posture when it is known
AttitudeJoints<3> attitudeJoints(const Field& f, const Model& m, const Eigen::VectorXd& theta_start,
                                 const AttitudeJoints<3>& def, std::string* note = nullptr) {
  AttitudeJoints<3> a = def;
  if (m.nj() < 4) f.fail("a spatial split-joint law needs at least 4 joints (3 attitude joints and a free one)");
  if (isAuto(f)) {
    if (theta_start.size() != m.nj())
      f["attitude_joints"].fail("auto needs the phase's start posture, known here for the first phase only: give "
                                "three joints (or make this phase the first)");
    double c = 0;
    try {
      a = autoAttitudeJoints(m, theta_start, c);
    } catch (const ControlError& e) {
      f["attitude_joints"].fail(e.what());
    }
    if (note) *note = "attitude_joints auto: " + jointList(m, a) + " (condition " + fmt(c) + " at the start posture)";
    return a;
  }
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
    const Eigen::Matrix3Xd Hwm = hwmAt(m, theta_start);
    const double c = attitudeBlockCondition<3>(Hwm, a);
    if (!(c > kSplitConditionThreshold)) {
      double best_c = 0;
      const auto best = bestAttitudeJoints<3>(Hwm, &best_c);
      const Field at = f.has("attitude_joints") ? f["attitude_joints"] : f;
      if (!(best_c > kSplitConditionThreshold))
        at.fail("H~_wm has rank < 3 at the start posture: no three joints can absorb the base's reaction there "
                "(a singular posture for eq. 7; start from another posture or use a transposed-FAR law)");
      at.fail("the attitude joints' block of H~_wm is singular at the start posture (condition " + fmt(c) +
              "): they cannot absorb the reaction; the best-conditioned joints there are " + jointList(m, best) +
              " (condition " + fmt(best_c) + "; attitude_joints: auto picks them)");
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

// split_ptp's kp and ramp_time
SplitPtpLaw splitPtpGains(const Field& f) {
  SplitPtpLaw l;
  l.K_p = numberKey(f, "split_ptp", "kp", true);
  l.ramp_time = numberKey(f, "split_ptp", "ramp_time", false);
  return l;
}

SplitPtpLaw splitPtpKeys(const Field& f, const Model& m, const Eigen::VectorXd& theta_start, std::string* note) {
  SplitPtpLaw l = splitPtpGains(f);
  l.attitude_joints = attitudeJoints(f, m, theta_start, SplitPtpLaw::firstJoints(), note);
  return l;
}

}  // namespace

const std::vector<std::string>& sweepControllerNames() {
  static const std::vector<std::string> names = {"far_transpose", "split_ptp"};
  return names;
}

SweepLaw parseSweepLaw(const Field& f, const std::string& name, const Model& m) {
  std::vector<std::string> keys = rateControllerKeys(name);
  for (const char* k : {"goal", "kw"}) keys.erase(std::remove(keys.begin(), keys.end(), k), keys.end());
  keys.push_back("controller");
  f.allowOnly(keys);
  SweepLaw l;
  l.kind = name;
  if (name == "far_transpose") {
    const FarTransposeLaw law = farTransposeKeys(f);
    l.make = [law](const EndEffectorTarget& t, const Eigen::VectorXd&) {
      FarTransposeLaw c = law;
      c.target = t;
      return makeLaw(c);
    };
  } else if (isAuto(f)) {  // per case: the best-conditioned block at the case's start
    if (m.nj() < 4) f.fail("a spatial split-joint law needs at least 4 joints (3 attitude joints and a free one)");
    const SplitPtpLaw law = splitPtpGains(f);
    auto model = std::make_shared<const Model>(m);
    l.make = [law, model](const EndEffectorTarget& t, const Eigen::VectorXd& theta0) {
      SplitPtpLaw c = law;
      double cond = 0;
      c.attitude_joints = autoAttitudeJoints(*model, theta0, cond);
      c.target = t;
      return makeLaw(c);
    };
  } else {
    const SplitPtpLaw law = splitPtpKeys(f, m, Eigen::VectorXd(), nullptr);
    l.make = [law](const EndEffectorTarget& t, const Eigen::VectorXd&) {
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
  if (name == "far_transpose") return {"goal", "kv", "kw", "ramp_time"};
  if (name == "rns_pinv") return {"goal", "gain", "path_time", "damping", "posture_gain", "posture_deg"};
  if (name == "split_ptp") return {"goal", "kp", "ramp_time", "attitude_joints"};
  if (name == "joint_pd_quintic") return {"goal", "gain", "joints", "attitude_joints"};
  if (name == "rw_attitude") return {"goal", "gain", "joints", "wheel"};
  return {"goal", "gain", "joints"};  // rns_joint_ptp
}

namespace {

// The phase's law: @p l, or, when its goal has an orientation, the pose law PoseLaw with
// l's parameters (@p copy) and the pose target.
template <typename PoseLaw, typename Law, typename Copy>
void setTargetLaw(const Field& f, const Model& m, const Law& l, TorquePhase& ph, std::vector<std::string>& notes,
                  Copy copy) {
  Eigen::Matrix3d R;
  if (!readOrientation(f["goal"], R, ph.orientation_tolerance)) {
    ph.rate_law = makeLaw(l);
    return;
  }
  PoseLaw p;
  copy(p);
  p.target = poseTarget(l.target, R);
  if constexpr (std::is_same_v<PoseLaw, PoseRnsPinvLaw>)
    poseTaskDimension(f, m, true, l.damping, notes, ph.name);
  else
    poseTaskDimension(f, m, false, 0, notes, ph.name);
  ph.pose_law = makeLaw(p);
}

void farTransposePhase(const Field& f, const Model& m, TorquePhase& ph, std::vector<std::string>& notes) {
  FarTransposeLaw l = farTransposeKeys(f);
  l.target = readGoal(f["goal"], true, ph.goal_tolerance, m);
  setTargetLaw<PoseFarTransposeLaw>(f, m, l, ph, notes, [&](PoseFarTransposeLaw& p) {
    p.K_v.setZero();
    p.K_v.topLeftCorner<3, 3>() = l.K_v;
    p.K_v.bottomRightCorner<3, 3>() = gain3(f, "kw", l.K_v.diagonal().mean());
    p.ramp_time = l.ramp_time;
  });
  if (f.has("kw") && !ph.pose_law) f["kw"].fail("kw is the orientation gain of a goal with an orientation");
}

void rnsPinvPhase(const Field& f, const Model& m, TorquePhase& ph, std::vector<std::string>& notes) {
  RnsPinvLaw l;
  l.target = readGoal(f["goal"], false, ph.goal_tolerance, m);
  l.gain = numberKey(f, "rns_pinv", "gain", false);
  l.path_time = f.has("path_time") ? f["path_time"].positive() : ph.duration;
  l.damping = numberKey(f, "rns_pinv", "damping", false);
  l.posture_gain = numberKey(f, "rns_pinv", "posture_gain", false);
  if (f.has("posture_deg")) {
    l.posture = f["posture_deg"].vector(m.nj());
    for (int k = 0; k < m.nj(); ++k) l.posture(k) *= planUnitToSI(m, k);
  }
  setTargetLaw<PoseRnsPinvLaw>(f, m, l, ph, notes, [&](PoseRnsPinvLaw& p) {
    p.path_time = l.path_time;
    p.gain = l.gain;
    p.damping = l.damping;
    p.posture = l.posture;
    p.posture_gain = l.posture_gain;
  });
}

void splitPtpPhase(const Field& f, const Model& m, const Eigen::VectorXd& theta_start, TorquePhase& ph,
                   std::vector<std::string>& notes, std::string& note) {
  SplitPtpLaw l = splitPtpKeys(f, m, theta_start, &note);
  l.target = readGoal(f["goal"], true, ph.goal_tolerance, m);
  setTargetLaw<PoseSplitPtpLaw>(f, m, l, ph, notes, [&](PoseSplitPtpLaw& p) {
    p.attitude_joints = l.attitude_joints;
    p.K_p = l.K_p;
    p.ramp_time = l.ramp_time;
  });
}

// joint_pd_quintic, rw_attitude: PD + quintic on `joints` (the attitude joints by eq. 7)
void jointQuinticPhase(const Field& f, const std::string& name, const Model& m, const Eigen::VectorXd& theta_start,
                       TorquePhase& ph, std::string& note) {
  JointQuinticLaw l;
  l.gain = numberKey(f, name, "gain", true);
  if (f.has("attitude_joints")) l.attitude_joints = attitudeJoints(f, m, theta_start, l.attitude_joints, &note);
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
}

}  // namespace

void parseRatePhase(const Field& f, const std::string& name, const Model& m, const Eigen::VectorXd& theta_start,
                    TorquePhase& ph, std::vector<std::string>& notes) {
  std::string note;
  ph.law = TorquePhase::Law::Rate;
  if (name == "far_transpose") {
    farTransposePhase(f, m, ph, notes);
  } else if (name == "rns_pinv") {
    rnsPinvPhase(f, m, ph, notes);
  } else if (name == "split_ptp") {
    splitPtpPhase(f, m, theta_start, ph, notes, note);
  } else if (name == "joint_pd_quintic" || name == "rw_attitude") {
    jointQuinticPhase(f, name, m, theta_start, ph, note);
  } else {
    RnsJointPtpLaw l;
    l.gain = numberKey(f, name, "gain", true);
    const std::vector<int> js = controlledJoints(f, m, JointQuinticLaw::noAttitudeJoints());
    l.goal = fullGoal(m, js, jointGoal(f, m, js));
    ph.goal = l.goal;
    ph.rate_law = makeLaw(l);
  }
  if (!note.empty()) notes.push_back("phase '" + ph.name + "': " + note);
}

}  // namespace rnsim::spatial
