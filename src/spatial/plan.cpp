// Spatial phase plans (include/rnsim/io/spatial_plan.hpp). yaml-cpp here and in the
// planar parsers only.
#include "rnsim/io/spatial_plan.hpp"

#include <filesystem>
#include <set>

#include "io/controller_params.hpp"
#include "rnsim/control/wheel.hpp"
#include "rnsim/io/spatial_output.hpp"
#include "rnsim/io/urdf.hpp"
#include "rnsim/spatial/terms.hpp"
#include "rnsim/spatial/rotation.hpp"
#include "io/model_keys.hpp"
#include "spatial/model_io.hpp"

namespace fs = std::filesystem;

namespace rnsim {

namespace {
using namespace yamlio;
}  // namespace

Backend planBackend(const std::string& path) { return planBackendString(readTextFile(path, "plan"), path); }

Backend planBackendString(const std::string& yaml, const std::string& path) {
  const YAML::Node root = parseYaml(yaml, path);
  const Field top(path, root, "", root.Mark());
  if (!root.IsMap() || !top.has("model") || !top["model"].node().IsMap()) return Backend::Planar;  // the parser explains
  return modelBackend(top["model"], path);
}

Backend modelBackend(const Field& mf, const std::string& path) {
  const std::string b = mf.has("backend") ? mf["backend"].choice({"auto", "planar", "spatial"}) : "auto";
  if (b != "auto") return b == "spatial" ? Backend::Spatial : Backend::Planar;
  if (!mf.has("urdf")) return Backend::Planar;
  const std::string urdf = resolveUrdfPath(mf, path);
  return loadModelAt(mf, [&] { return urdfIsPlanar(urdf); }) ? Backend::Planar : Backend::Spatial;
}

}  // namespace rnsim

namespace rnsim::spatial {

namespace {

using namespace yamlio;

// One wheel mapping {name, axis, inertia, max_torque, max_momentum}.
Wheel parseWheel(const Field& f, size_t i) {
  f.requireMap();
  f.allowOnly({"name", "axis", "inertia", "max_torque", "max_momentum"});
  Wheel w;
  w.name = f.has("name") ? f["name"].text() : "rw" + std::to_string(i + 1);
  w.axis = f["axis"].vector(3);
  if (!(w.axis.norm() > 1e-12)) f["axis"].fail("must be a nonzero vector (the spin axis in the base frame)");
  w.inertia = f["inertia"].positive();
  if (f.has("max_torque")) w.max_torque = f["max_torque"].positiveOrInfinity();
  if (f.has("max_momentum")) w.max_momentum = f["max_momentum"].positiveOrInfinity();
  return w;
}

// model.wheels: a list, or the path of a sidecar YAML file {wheels: [...]}.
std::vector<Wheel> parseWheels(const Field& f, const std::string& plan_path, std::string& sidecar) {
  Field list = f;
  YAML::Node side;
  if (f.node().IsScalar()) {
    fs::path p = f.text();
    if (p.is_relative()) p = fs::path(plan_path).parent_path() / p;
    sidecar = p.lexically_normal().string();
    try {
      side = parseYaml(readTextFile(sidecar, "wheels"), sidecar);
    } catch (const PlanError& e) {
      f.fail(e.what());
    }
    const Field top(sidecar, side, "", side.Mark());
    if (!side.IsMap()) top.fail("a wheel file must be a mapping with the key wheels");
    top.allowOnly({"wheels"});
    list = top["wheels"];
  }
  if (!list.node().IsSequence()) list.fail("expected a list of wheels (or a wheel file's path), got " + list.shown());
  if (list.size() > 64) list.fail("at most 64 wheels, got " + std::to_string(list.size()));
  std::vector<Wheel> w;
  for (size_t i = 0; i < list.size(); ++i) w.push_back(parseWheel(list.at(i), i));
  return w;
}

}  // namespace

Model parseSpatialModel(const Field& mf, const std::string& source_path, std::string& urdf_path,
                        std::string& wheels_path) {
  mf.allowOnly({"urdf", "backend", "end_effector", "wheels"});
  if (mf.has("backend")) mf["backend"].choice({"auto", "planar", "spatial"});
  urdf_path = resolveUrdfPath(mf, source_path);
  UrdfOptions uo;
  readEndEffector(mf, uo);
  Model m = loadModelAt(mf, [&] { return loadUrdf(urdf_path, uo); });
  if (m.nj() < 1) mf["urdf"].fail("the robot has no moving joint");
  if (!mf.has("wheels")) return m;
  const Field wf = mf["wheels"];
  const std::vector<Wheel> wheels = parseWheels(wf, source_path, wheels_path);
  try {
    return withWheels(m, wheels);
  } catch (const ModelError& e) {
    wf.fail(e.what());
  }
}

namespace {

// A joint vector in plan units (degrees or metres) to SI.
Eigen::VectorXd jointVector(const Field& f, const Model& m, double deg_scale = kDeg) {
  Eigen::VectorXd v = f.vector(m.nj());
  for (int k = 0; k < m.nj(); ++k)
    if (m.bodies[m.dof_body[k]].joint == JointType::Revolute) v(k) *= deg_scale;
  return v;
}

void parseInitial(const Field& in, Plan& plan) {
  const Model& m = plan.model;
  in.allowOnly({"joints_deg", "rates_deg_s", "base_rate_deg_s", "base_rpy_deg", "wheel_momentum_Nms"});
  plan.initial.theta = jointVector(in["joints_deg"], m);
  plan.initial.dtheta = in.has("rates_deg_s") ? jointVector(in["rates_deg_s"], m) : Eigen::VectorXd::Zero(m.nj());
  if (in.has("base_rate_deg_s")) plan.initial.w_b = in["base_rate_deg_s"].vector(3) * kDeg;
  if (in.has("base_rpy_deg")) {
    const Eigen::Vector3d r = in["base_rpy_deg"].vector(3) * kDeg;
    plan.initial.quaternion = matrixToQuaternion<double>(rpyToMatrix<double>(r(0), r(1), r(2)));
  }
  plan.initial.h = in.has("wheel_momentum_Nms") ? in["wheel_momentum_Nms"].vector(m.nw()) : Eigen::VectorXd::Zero(m.nw());
}

void parseSimulation(const Field& s, Plan& plan) {
  s.allowOnly({"mode", "formulation", "output_dt", "quaternion_gain", "servo_time_constant", "momentum_drift_tolerance",
               "max_output_gb"});
  SimOptions& o = plan.options;
  if (s.has("formulation")) o.formulation = s["formulation"].choice({"reduced", "full"}) == "full" ? Formulation::Full : Formulation::Reduced;
  o.output_dt = positiveOr(s, "output_dt", o.output_dt);
  o.quaternion_gain = nonNegativeOr(s, "quaternion_gain", o.quaternion_gain);
  o.servo_time_constant = positiveOr(s, "servo_time_constant", o.servo_time_constant);
  if (s.has("mode")) o.mode = s["mode"].choice({"dynamic", "kinematic"}) == "kinematic" ? SimMode::Kinematic : SimMode::Dynamic;
  if (o.mode == SimMode::Kinematic && o.formulation == Formulation::Full)
    s["mode"].fail("the kinematic mode runs in the reduced formulation only (formulation: reduced)");
  o.max_output_gb = positiveOr(s, "max_output_gb", o.max_output_gb);
  o.momentum_drift_tolerance = positiveOr(s, "momentum_drift_tolerance", o.momentum_drift_tolerance);
}

// payload: {mass, frame, com, inertia: [ixx, iyy, izz, ixy, ixz, iyz]}
Payload parsePayload(const Field& f, const Model& m) {
  f.allowOnly({"mass", "frame", "com", "inertia"});
  Payload p;
  p.mass = f["mass"].positive();
  const std::string frame = f.has("frame") ? f["frame"].text() : m.endEffector().name;
  try {
    p.frame = m.frameIndex(frame);
  } catch (const ModelError& e) {
    f["frame"].fail(e.what());
  }
  if (f.has("com")) p.com = f["com"].vector(3);
  if (f.has("inertia")) {
    const Eigen::VectorXd i = f["inertia"].vector(6);
    p.inertia << i(0), i(3), i(4), i(3), i(1), i(5), i(4), i(5), i(2);
    const std::string problem = inertiaProblem(p.inertia);
    if (!problem.empty()) f["inertia"].fail("[ixx, iyy, izz, ixy, ixz, iyz] " + problem);
  }
  return p;
}

// A frame-{A} target farther from joint 1 than the arm's full reach (chainReach: no
// posture gets there) is refused at goal.ee.
void checkReach(const Field& goal, const GoalTarget& t, const Model& m) {
  if (t.frame != TaskFrame::A) return;
  double reach = 0;
  try {
    reach = chainReach(m);
  } catch (const ModelError& e) {
    goal["frame"].fail(e.what());
  }
  const Eigen::VectorXd& x = t.position;
  if (x.norm() > reach)
    goal["ee"].fail("target [" + fmt(x(0)) + ", " + fmt(x(1)) + ", " + fmt(x(2)) + "] m of {A} is " + fmt(x.norm()) +
                    " m from joint 1, beyond the arm's reach of " + fmt(reach) + " m");
}

// The wheels hold the attitude (uses_wheel): wheel: {kp, kd}; the model's wheel axes must
// span 3-D space.
void wheelAttitude(const Field& f, const Model& m, TorquePhase& ph) {
  ph.wheel_attitude = true;
  if (f.has("wheel")) {
    const Field w = f["wheel"];
    w.allowOnly({"kp", "kd"});
    ph.wheel_gains.kp = positiveOr(w, "kp", ph.wheel_gains.kp);
    ph.wheel_gains.kd = positiveOr(w, "kd", ph.wheel_gains.kd);
  }
  const std::string name = f["controller"].text();
  if (f.has("wheel_torques_Nm")) f["wheel_torques_Nm"].fail(name + " sets the wheel torques itself");
  Eigen::Matrix3Xd A(3, m.nw());
  for (int k = 0; k < m.nw(); ++k) A.col(k) = m.wheels[k].axis;
  try {
    if (m.nw() < 3) throw ControlError("");
    Eigen::VectorXd tau(m.nw());
    allocateWheelTorques(A, Eigen::Vector3d::Zero(), tau);
  } catch (const ControlError&) {
    f["controller"].fail(name + " needs reaction wheels whose axes span 3-D space (model.wheels; this robot has " +
                         std::to_string(m.nw()) + (m.nw() == 1 ? " wheel)" : " wheels)"));
  }
}

// What a plan's parser tells the user: warnings (to fix) and notes (what it chose).
struct Messages {
  std::vector<std::string> warnings, notes;
};

// The phase's controller through the registry into @p ph.
void parseController(const Field& f, const ControllerSpec& spec, const Model& m, const Eigen::VectorXd& theta_start,
                     TorquePhase& ph, Messages& out) {
  std::vector<std::string> common = {"name", "duration", "controller", "wheel_torques_Nm", "payload", "constraints"};
  if (spec.uses_wheel) common.push_back("wheel");
  GoalTolerance tol;
  const ControllerParams p = readPhaseController(f, spec, m, common, ph.duration, theta_start, tol);
  if (spec.goal == GoalKind::EndEffector) checkReach(f["goal"], p.target, m);
  if (spec.uses_wheel) wheelAttitude(f, m, ph);
  const BuiltControllerTpl<3> b = buildController(f, spec, p, m);
  out.warnings.insert(out.warnings.end(), p.warnings.begin(), p.warnings.end());
  for (const std::string& n : b.notes) out.notes.push_back("phase '" + ph.name + "': " + n);
  ph.goal = b.joint_goal;
  ph.joint_tolerance = tol.joints;
  if (spec.drive == Drive::OpenLoopTorque) {
    ph.torque = b.torque;
  } else if (spec.drive == Drive::JointPd) {
    ph.law = TorquePhase::Law::JointPd;
    ph.kp = b.kp;
    ph.kd = b.kd;
    ph.ramp_time = b.ramp_time;
  } else {
    ph.law = TorquePhase::Law::Rate;
    ph.rate_law = b.law;
    ph.pose_law = b.pose_law;
    if (spec.goal == GoalKind::EndEffector) ph.goal_tolerance = tol.position;
    if (p.target.has_orientation) ph.orientation_tolerance = tol.orientation;
  }
}

// @p theta_start: the posture at the phase start if known (the first phase), else empty;
// @p constraints: the plan's (a phase's `constraints` adds to them).
TorquePhase parsePhase(const Field& f, size_t i, const Model& m, const Eigen::VectorXd& theta_start,
                       const TaskConstraints& constraints, Messages& out) {
  f.requireMap();
  TorquePhase ph;
  static_cast<TaskConstraints&>(ph) = constraints;
  ph.name = f.has("name") ? f["name"].text() : "phase" + std::to_string(i + 1);
  ph.duration = f["duration"].positive();
  parseController(f, phaseController(f, Backend::Spatial), m, theta_start, ph, out);
  if (f.has("wheel_torques_Nm")) ph.wheel_torque = f["wheel_torques_Nm"].vector(m.nw());
  if (f.has("payload")) ph.payload = parsePayload(f["payload"], m);
  if (f.has("constraints")) parseConstraints(f["constraints"], ph);
  return ph;
}

}  // namespace

std::vector<std::string> controllerNames() { return rnsim::controllerNames(Backend::Spatial); }

std::string Plan::defaultCsvPath() const {
  fs::path p(path);
  p.replace_extension(".csv");
  return p.string();
}

Plan loadPlanString(const std::string& yaml, const std::string& path) {
  const YAML::Node root = parseYaml(yaml, path);
  const Field top(path, root, "", root.Mark());
  if (!root.IsMap()) top.fail("a plan must be a mapping with keys model, initial, phases, ...");
  top.allowOnly({"name", "model", "initial", "simulation", "integrator", "constraints", "joint_limits", "phases"});
  Plan plan;
  plan.path = path;
  plan.name = top.has("name") ? top["name"].text() : fs::path(path).stem().string();
  plan.model = parseSpatialModel(top["model"], plan.path, plan.urdf_path, plan.wheels_path);
  if (top.has("joint_limits")) parseJointLimits(top["joint_limits"], plan.model);
  parseInitial(top["initial"], plan);
  if (top.has("simulation")) parseSimulation(top["simulation"], plan);
  if (top.has("integrator")) parseIntegrator(top["integrator"], plan.options.integrator);
  const Field phs = top["phases"];
  if (!phs.node().IsSequence() || phs.size() == 0) phs.fail("expected a non-empty list of phases, got " + phs.shown());
  double total = 0;
  std::set<std::string> names;
  Messages messages;
  TaskConstraints constraints;
  if (top.has("constraints")) parseConstraints(top["constraints"], constraints);
  for (size_t i = 0; i < phs.size(); ++i) {
    plan.phases.push_back(parsePhase(phs.at(i), i, plan.model, i == 0 ? plan.initial.theta : Eigen::VectorXd(),
                                     constraints, messages));
    if (plan.phases.back().law != TorquePhase::Law::Rate && plan.options.mode == SimMode::Kinematic)
      phs.at(i)["controller"].fail("'" + plan.phases.back().controllerName() +
                                   "' is torque-driven: it needs simulation.mode: dynamic (the kinematic mode takes rate laws only)");
    if (plan.phases.back().law == TorquePhase::Law::Rate && plan.options.formulation == Formulation::Full)
      phs.at(i)["controller"].fail("the rate law '" + plan.phases.back().controllerName() +
                                   "' runs in the reduced formulation only (simulation.formulation: reduced)");
    if (!names.insert(plan.phases.back().name).second)
      phs.at(i)["name"].fail("duplicate phase name '" + plan.phases.back().name + "'");
    total += plan.phases.back().duration;
  }
  plan.warnings = std::move(messages.warnings);
  plan.notes = std::move(messages.notes);
  // 20 bytes per value is generous for "%.10g," fields
  const double cols = csvColumnCount(plan.model);
  const double gb = (total / plan.options.output_dt + 2.0 * phs.size()) * cols * 20 / 1e9;
  if (gb > plan.options.max_output_gb)
    (top.has("simulation") && top["simulation"].has("output_dt") ? top["simulation"]["output_dt"] : phs)
        .fail("the trajectory CSV would be about " + fmt(gb) + " GB (more than simulation.max_output_gb = " +
              fmt(plan.options.max_output_gb) + "): raise output_dt or shorten the phases");
  return plan;
}

Plan loadPlan(const std::string& path) { return loadPlanString(readTextFile(path, "plan"), path); }

void overrideSimMode(Plan& plan, SimMode mode, const std::string& option) {
  if (mode == SimMode::Kinematic && plan.options.formulation == Formulation::Full)
    throw PlanError(plan.path + ": simulation.formulation: full: " + modeOverrideText(option, mode) +
                    " needs the reduced formulation");
  for (const TorquePhase& p : plan.phases)
    if (p.law != TorquePhase::Law::Rate && mode == SimMode::Kinematic)
      throw PlanError(plan.path + ": phase '" + p.name + "': controller '" + p.controllerName() +
                      "' is torque-driven: it needs " + modeOverrideText(option, SimMode::Dynamic));
  plan.options.mode = mode;
}

TorquePhase loadPhaseString(const std::string& yaml, const std::string& path, const Model& model,
                            const Eigen::VectorXd& theta_start) {
  const YAML::Node root = parseYaml(yaml, path);
  const Field f(path, root, "", root.Mark());
  if (!root.IsMap()) f.fail("a phase must be a mapping with keys name, controller, duration, ...");
  if (theta_start.size() != 0 && theta_start.size() != model.nj())
    f.fail("the start posture has " + std::to_string(theta_start.size()) + " values, the robot " +
           std::to_string(model.nj()) + " joints");
  Messages messages;
  return parsePhase(f, 0, model, theta_start, TaskConstraints(), messages);
}

}  // namespace rnsim::spatial
