// Phase-plan YAML parsing. Only this file includes yaml-cpp.
#include "rnsim/io/plan.hpp"

#include <yaml-cpp/yaml.h>

#include "yaml_field.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "rnsim/io/urdf.hpp"

namespace fs = std::filesystem;

namespace rnsim {

namespace {

using namespace yamlio;

const std::vector<std::string> kControllers = {"hold", "joint_pd_quintic", "rw_attitude", "far_transpose",
                                               "rns_pinv", "split_ptp", "torque"};

struct Context {
  const Model* model;
  double reach;              // sum of the end-effector chain's link lengths [m]
  bool have_area;
  AccessibleArea area;
  Eigen::Vector2d joint1_0;  // frame {A} origin at t = 0
  std::vector<std::string>* warnings;
};

EndEffectorTarget parseTarget(const Field& goal, const Context& cx, bool allow_A) {
  goal.allowOnly({"ee", "frame", "tolerance"});
  EndEffectorTarget t;
  t.position = goal["ee"].vector(2);
  if (goal.has("frame")) {
    const std::string fr = goal["frame"].choice({"inertial", "A"});
    t.frame = fr == "A" ? EndEffectorTarget::Frame::A : EndEffectorTarget::Frame::Inertial;
  }
  if (t.frame == EndEffectorTarget::Frame::A && !allow_A) goal["frame"].fail("this controller takes inertial targets only");
  // reachability, from joint 1 (frame {A} origin; its t = 0 position for inertial targets)
  const double dist = t.frame == EndEffectorTarget::Frame::A ? t.position.norm() : (t.position - cx.joint1_0).norm();
  if (dist > cx.reach)
    goal["ee"].fail("target [" + fmt(t.position(0)) + ", " + fmt(t.position(1)) + "] m is " + fmt(dist) +
                    " m from joint 1, beyond the arm's reach of " + fmt(cx.reach) + " m");
  return t;
}

std::shared_ptr<RateLaw> parsePhaseLaw(const Field& f, Phase& ph, const std::string& controller, const Context& cx,
                                       int& attitude_joint_out) {
  const Model& m = *cx.model;
  const int n = m.nj();
  auto attitudeJoint = [&]() { return f.has("attitude_joint") ? jointRef(f["attitude_joint"], m) : 0; };
  // The `goal` of a PTP phase: the target (reachability checked), a warning if it lies
  // outside the accessible area (for the transposed laws), and the phase goal.
  auto endEffectorGoal = [&](const Field& phase, Phase& p, bool allow_A, bool warn) {
    const Field goal = phase["goal"];
    const EndEffectorTarget t = parseTarget(goal, cx, allow_A);
    if (warn && cx.have_area && t.frame == EndEffectorTarget::Frame::A && t.position.norm() >= cx.area.radius)
      cx.warnings->push_back(goal["ee"].key() + ": target {A} [" + fmt(t.position(0)) + ", " + fmt(t.position(1)) +
                             "] m lies outside the accessible area (R_ex = " + fmt(cx.area.radius) +
                             " m, eq. 10): reaching it is not guaranteed and the PTP law may stall");
    if (warn && cx.have_area && t.frame == EndEffectorTarget::Frame::Inertial &&
        (t.position - cx.joint1_0).norm() >= cx.area.radius)
      cx.warnings->push_back(goal["ee"].key() + ": target is " + fmt((t.position - cx.joint1_0).norm()) +
                             " m from joint 1, outside the accessible area (R_ex = " + fmt(cx.area.radius) +
                             " m, eq. 10): reaching it is not guaranteed and the PTP law may stall");
    p.goal.kind = PhaseGoal::Kind::EndEffector;
    p.goal.target = t;
    p.goal.tolerance = positiveOr(goal, "tolerance", 1e-3);
    return t;
  };
  const std::vector<std::string> common = {"name", "duration", "controller", "payload", "constraints", "wheel"};
  auto allow = [&](std::vector<std::string> extra) {
    extra.insert(extra.end(), common.begin(), common.end());
    f.allowOnly(extra);
  };
  attitude_joint_out = -1;
  if (controller == "hold") {
    allow({});
    return makeLaw(controller, HoldLaw{});
  }
  if (controller == "joint_pd_quintic" || controller == "rw_attitude") {
    allow({"goal", "gain", "joints", "attitude_joint"});
    JointQuinticLaw law;
    law.gain = positiveOr(f, "gain", 3.0);
    if (f.has("joints")) {
      const Field js = f["joints"];
      if (!js.node().IsSequence() || js.size() == 0) js.fail("expected a non-empty list of joints, got " + js.shown());
      for (size_t i = 0; i < js.size(); ++i) {
        const int k = jointRef(js.at(i), m);
        if (std::find(law.joints.begin(), law.joints.end(), k) != law.joints.end()) js.at(i).fail("joint listed twice");
        law.joints.push_back(k);
      }
    }
    if (f.has("attitude_joint")) {
      if (controller == "rw_attitude") f["attitude_joint"].fail("rw_attitude moves every joint; the wheel holds the attitude");
      law.split_joint = attitudeJoint();
      attitude_joint_out = law.split_joint;
      if (law.joints.empty())
        for (int k = 0; k < n; ++k)
          if (k != law.split_joint) law.joints.push_back(k);
      if (std::find(law.joints.begin(), law.joints.end(), law.split_joint) != law.joints.end())
        f["attitude_joint"].fail("the attitude joint cannot also be in 'joints'");
    }
    if (law.joints.empty())
      for (int k = 0; k < n; ++k) law.joints.push_back(k);
    const Field goal = f["goal"];
    goal.allowOnly({"joints_deg", "tolerance_deg"});
    law.trajectory.x1 = goal["joints_deg"].vector(static_cast<int>(law.joints.size())) * kDeg;
    law.trajectory.duration = ph.duration;
    ph.goal.kind = PhaseGoal::Kind::Joints;
    ph.goal.tolerance = positiveOr(goal, "tolerance_deg", 0.1) * kDeg;
    ph.goal.joints = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
    for (size_t i = 0; i < law.joints.size(); ++i) ph.goal.joints(law.joints[i]) = law.trajectory.x1(i);
    if (controller == "rw_attitude") ph.wheel = true;
    return makeLaw(controller, law);
  }
  if (controller == "far_transpose") {
    allow({"goal", "kv", "ramp_time"});
    FarTransposeLaw law;
    law.target = endEffectorGoal(f, ph, true, true);
    if (f.has("kv")) {
      const Field kv = f["kv"];
      if (kv.node().IsSequence()) {
        const Eigen::Vector2d d = kv.vector(2);
        if ((d.array() <= 0).any()) kv.fail("gains must be > 0");
        law.K_v = d.asDiagonal();
      } else {
        law.K_v = Eigen::Matrix2d::Identity() * kv.positive();
      }
    }
    law.ramp_time = nonNegativeOr(f, "ramp_time", 0.0);
    return makeLaw(controller, law);
  }
  if (controller == "rns_pinv") {
    allow({"goal", "gain", "path_time", "damping"});
    RnsPinvLaw law;
    law.target = endEffectorGoal(f, ph, false, false);
    law.gain = nonNegativeOr(f, "gain", 5.0);
    law.path_time = positiveOr(f, "path_time", ph.duration);
    law.damping = nonNegativeOr(f, "damping", 0.0);
    return makeLaw(controller, law);
  }
  if (controller == "split_ptp") {
    allow({"goal", "kp", "ramp_time", "attitude_joint"});
    SplitPtpLaw law;
    law.target = endEffectorGoal(f, ph, true, true);
    law.K_p = positiveOr(f, "kp", 10.0);
    law.ramp_time = nonNegativeOr(f, "ramp_time", 2.0);
    law.attitude_joint = attitudeJoint();
    attitude_joint_out = law.attitude_joint;
    return makeLaw(controller, law);
  }
  // torque
  allow({"torques"});
  ph.torque = f["torques"].vector(n);
  return nullptr;
}

}  // namespace

const std::vector<std::string>& controllerNames() { return kControllers; }

std::string Plan::defaultCsvPath() const {
  fs::path p(path);
  p.replace_extension(".csv");
  return p.string();
}

Plan loadPlanString(const std::string& yaml, const std::string& path) {
  const YAML::Node root = parseYaml(yaml, path);
  const Field top(path, root, "", root.Mark());
  if (!root.IsMap()) top.fail("a plan must be a mapping with keys model, initial, phases, ...");
  top.allowOnly({"name", "model", "initial", "simulation", "integrator", "constraints", "phases"});

  Plan plan;
  plan.path = path;
  plan.name = top.has("name") ? top["name"].text() : fs::path(path).stem().string();

  // model
  const Field mf = top["model"];
  plan.model = parseModel(mf, path, plan.urdf_path);
  const Model& m = plan.model;
  const int n = m.nj();
  if (n < 1) mf["urdf"].fail("the robot has no moving joint");

  // initial state
  const Field in = top["initial"];
  in.allowOnly({"joints_deg", "rates_deg_s"});
  plan.theta0 = in["joints_deg"].vector(n) * kDeg;
  plan.dtheta0 = in.has("rates_deg_s") ? Eigen::VectorXd(in["rates_deg_s"].vector(n) * kDeg) : Eigen::VectorXd::Zero(n);

  // simulation and integrator
  if (top.has("simulation")) {
    const Field s = top["simulation"];
    s.allowOnly({"mode", "servo_time_constant", "output_dt"});
    if (s.has("mode")) plan.options.mode = s["mode"].choice({"dynamic", "kinematic"}) == "dynamic" ? SimMode::Dynamic : SimMode::Kinematic;
    plan.options.servo_time_constant = positiveOr(s, "servo_time_constant", 0.02);
    plan.options.output_dt = positiveOr(s, "output_dt", 0.01);
  }
  if (top.has("integrator")) parseIntegrator(top["integrator"], plan.options.integrator);

  // global constraints
  double max_att = std::numeric_limits<double>::infinity(), max_tau = std::numeric_limits<double>::infinity();
  auto parseConstraints = [](const Field& c, double& att, double& tau) {
    c.allowOnly({"max_attitude_error_deg", "max_wheel_torque"});
    att = positiveOr(c, "max_attitude_error_deg", att);
    tau = positiveOr(c, "max_wheel_torque", tau);
  };
  if (top.has("constraints")) parseConstraints(top["constraints"], max_att, max_tau);

  // geometry for target checks
  Context cx;
  cx.model = &m;
  cx.warnings = &plan.warnings;
  {
    Data d(m);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
    q.tail(n) = plan.theta0;
    forwardKinematics(m, d, q);
    cx.joint1_0 = d.origin.col(frameABody(m));
    cx.reach = 0;
    std::vector<int> chain;
    for (int b = m.ee_body; b > 0; b = m.bodies[b].parent)
      if (m.bodies[b].joint != JointType::Fixed) chain.insert(chain.begin(), b);
    for (size_t k = 0; k < chain.size(); ++k) {
      const Eigen::Vector2d to = k + 1 < chain.size() ? Eigen::Vector2d(d.origin.col(chain[k + 1])) : Eigen::Vector2d(d.ee);
      cx.reach += (to - d.origin.col(chain[k])).norm();
    }
    try {
      cx.area = accessibleArea(m);
      cx.have_area = cx.area.valid;
    } catch (const ModelError&) {
      cx.have_area = false;
    }
  }

  // phases
  const Field phs = top["phases"];
  if (!phs.node().IsSequence() || phs.size() == 0) phs.fail("expected a non-empty list of phases, got " + phs.shown());
  std::set<std::string> names;
  for (size_t i = 0; i < phs.size(); ++i) {
    const Field f = phs.at(i);
    f.requireMap();
    Phase ph;
    ph.name = f.has("name") ? f["name"].text() : "phase" + std::to_string(i + 1);
    if (!names.insert(ph.name).second) f["name"].fail("duplicate phase name '" + ph.name + "'");
    ph.duration = f["duration"].positive();
    const std::string controller = f["controller"].choice(kControllers);
    if (controller == "torque" && plan.options.mode == SimMode::Kinematic)
      f["controller"].fail("'torque' (open-loop joint torques) needs simulation.mode: dynamic");
    int attitude_joint = -1;
    ph.law = parsePhaseLaw(f, ph, controller, cx, attitude_joint);
    if (f.has("payload")) {
      const Field p = f["payload"];
      p.allowOnly({"mass"});
      ph.payload_mass = p["mass"].number();
      if (ph.payload_mass == 0) p["mass"].fail("must be nonzero (omit the payload key for none)");
    }
    if (f.has("wheel")) {
      const Field w = f["wheel"];
      w.allowOnly({"enabled", "kp", "kd", "tau_max"});
      ph.wheel = w.has("enabled") ? w["enabled"].boolean() : true;
      ph.wheel_params.kp = nonNegativeOr(w, "kp", ph.wheel_params.kp);
      ph.wheel_params.kd = nonNegativeOr(w, "kd", ph.wheel_params.kd);
      ph.wheel_params.tau_max = positiveOr(w, "tau_max", ph.wheel_params.tau_max);
    }
    double att = max_att, tau = max_tau;
    if (f.has("constraints")) parseConstraints(f["constraints"], att, tau);
    ph.max_attitude_deg = att;
    ph.max_wheel_torque = tau;
    // start-posture checks for the first phase (later ones start wherever the last ended)
    if (i == 0 && ph.law) {
      Data d(m);
      LawInput<double> li;
      li.theta = plan.theta0;
      prepareLaw(m, d, li);
      try {
        const Eigen::Matrix<double, 2, Eigen::Dynamic> J = ph.law->taskJacobian(m, d);
        const double s = smallestSingularValue(J);
        const bool ptp = controller == "split_ptp" || controller == "far_transpose" || controller == "rns_pinv";
        if (ptp && s < 1e-9)
          top["initial"]["joints_deg"].fail("the start posture is singular for '" + controller +
                                            "' (smallest singular value " + fmt(s) + " m); move theta away from it");
        if (ptp && s < 0.05)
          plan.warnings.push_back("initial.joints_deg: the start posture is near-singular for '" + controller +
                                  "' (smallest singular value " + fmt(s) + " m)");
      } catch (const ControlError& e) {
        top["initial"]["joints_deg"].fail(std::string("the start posture is singular: ") + e.what());
      }
    }
    plan.phases.push_back(std::move(ph));
  }
  return plan;
}

Plan loadPlan(const std::string& path) { return loadPlanString(readTextFile(path, "plan"), path); }

}  // namespace rnsim
