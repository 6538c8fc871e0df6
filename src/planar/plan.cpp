// Phase-plan YAML parsing. Only this file includes yaml-cpp.
#include "rnsim/io/plan.hpp"

#include <yaml-cpp/yaml.h>

#include "io/controller_params.hpp"
#include "io/model_keys.hpp"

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

// Keys every phase may have besides its controller's own.
const std::vector<std::string> kPhaseKeys = {"name", "duration", "controller", "payload", "constraints", "wheel"};

// The phase's controller keys and goal, through the registry. @p theta_start: the posture
// at the phase start if known (the first phase), else empty.
void parsePhaseController(const Field& f, const ControllerSpec& spec, const Model& m,
                          const Eigen::VectorXd& theta_start, Phase& ph, Plan& plan) {
  GoalTolerance tol;
  const ControllerParams params = readPhaseController(f, spec, m, kPhaseKeys, ph.duration, theta_start, tol);
  if (spec.goal == GoalKind::EndEffector) {
    ph.goal.kind = PhaseGoal::Kind::EndEffector;
    ph.goal.target = params.target.as<2>();
    ph.goal.tolerance = tol.position;
  } else if (spec.goal == GoalKind::Joints) {
    ph.goal.kind = PhaseGoal::Kind::Joints;
    ph.goal.tolerance = tol.joints;
  }
  const BuiltController built = buildController(f, spec, params, m);
  ph.law = built.law;
  if (spec.goal == GoalKind::Joints) ph.goal.joints = built.joint_goal;
  if (spec.drive == Drive::OpenLoopTorque) ph.torque = built.torque;
  ph.wheel = spec.uses_wheel;
  plan.warnings.insert(plan.warnings.end(), params.warnings.begin(), params.warnings.end());
  for (const std::string& n : built.notes) plan.notes.push_back("phase '" + ph.name + "': " + n);
}

}  // namespace

std::string Plan::defaultCsvPath() const {
  fs::path p(path);
  p.replace_extension(".csv");
  return p.string();
}

namespace {

// initial: {joints_deg, rates_deg_s} (metres and m/s for prismatic joints)
void parseInitial(const Field& in, Plan& plan) {
  const Model& m = plan.model;
  const int n = m.nj();
  in.allowOnly({"joints_deg", "rates_deg_s"});
  plan.theta0 = in["joints_deg"].vector(n);
  plan.dtheta0 = in.has("rates_deg_s") ? in["rates_deg_s"].vector(n) : Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    plan.theta0(k) *= planUnitToSI(m, k);
    plan.dtheta0(k) *= planUnitToSI(m, k);
  }
  plan.initial_where = in["joints_deg"].where();
}

// simulation: {mode, servo_time_constant, output_dt}; defaults are SimOptions'
void parseSimulation(const Field& s, SimOptions& o) {
  s.allowOnly({"mode", "servo_time_constant", "output_dt", "momentum_drift_tolerance", "max_output_gb"});
  if (s.has("mode")) o.mode = s["mode"].choice({"dynamic", "kinematic"}) == "dynamic" ? SimMode::Dynamic : SimMode::Kinematic;
  o.servo_time_constant = positiveOr(s, "servo_time_constant", o.servo_time_constant);
  o.output_dt = positiveOr(s, "output_dt", o.output_dt);
  o.momentum_drift_tolerance = positiveOr(s, "momentum_drift_tolerance", o.momentum_drift_tolerance);
  o.max_output_gb = positiveOr(s, "max_output_gb", o.max_output_gb);
}

// One phase: name, duration, controller (through the registry), payload, wheel, constraints.
Phase parsePhase(const Field& f, size_t i, Plan& plan, const TaskConstraints& constraints) {
  f.requireMap();
  Phase ph;
  ph.name = f.has("name") ? f["name"].text() : "phase" + std::to_string(i + 1);
  ph.duration = f["duration"].positive();
  const ControllerSpec& spec = phaseController(f, Backend::Planar);
  if (spec.needsDynamic() && plan.options.mode == SimMode::Kinematic)
    f["controller"].fail("'" + spec.name + "' needs simulation.mode: dynamic");
  parsePhaseController(f, spec, plan.model, i == 0 ? plan.theta0 : Eigen::VectorXd(), ph, plan);
  plan.goal_where.push_back(spec.goal == GoalKind::EndEffector ? f["goal"]["ee"].where() : std::string());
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
  static_cast<TaskConstraints&>(ph) = constraints;
  if (f.has("constraints")) parseConstraints(f["constraints"], ph);
  return ph;
}

}  // namespace

namespace {

Plan parsePlan(const std::string& yaml, const std::string& path, const Model* given) {
  const YAML::Node root = parseYaml(yaml, path);
  const Field top(path, root, "", root.Mark());
  if (!root.IsMap()) top.fail("a plan must be a mapping with keys model, initial, phases, ...");
  top.allowOnly({"name", "model", "initial", "simulation", "integrator", "constraints", "joint_limits", "phases"});
  Plan plan;
  plan.path = path;
  plan.name = top.has("name") ? top["name"].text() : fs::path(path).stem().string();
  if (given) {
    if (top.has("model")) top["model"].fail("the model is given as an argument: leave 'model' out of the plan");
    plan.model = *given;
    if (plan.model.nj() < 1) top.fail("the robot has no moving joint");
  } else {
    const Field mf = top["model"];
    plan.model = parseModel(mf, path, plan.urdf_path);
    if (plan.model.nj() < 1) mf["urdf"].fail("the robot has no moving joint");
  }
  if (top.has("joint_limits")) parseJointLimits(top["joint_limits"], plan.model);
  parseInitial(top["initial"], plan);
  if (top.has("simulation")) {
    parseSimulation(top["simulation"], plan.options);
    plan.output_where = top["simulation"].has("output_dt") ? top["simulation"]["output_dt"].where() : "";
  }
  if (top.has("integrator")) parseIntegrator(top["integrator"], plan.options.integrator);
  TaskConstraints constraints;
  if (top.has("constraints")) parseConstraints(top["constraints"], constraints);
  const Field phs = top["phases"];
  if (!phs.node().IsSequence() || phs.size() == 0) phs.fail("expected a non-empty list of phases, got " + phs.shown());
  std::set<std::string> names;
  for (size_t i = 0; i < phs.size(); ++i) {
    Phase ph = parsePhase(phs.at(i), i, plan, constraints);
    if (!names.insert(ph.name).second) phs.at(i)["name"].fail("duplicate phase name '" + ph.name + "'");
    plan.phases.push_back(std::move(ph));
  }
  const std::vector<std::string> w = validatePlan(plan);
  plan.warnings.insert(plan.warnings.end(), w.begin(), w.end());
  return plan;
}

}  // namespace

Plan loadPlanString(const std::string& yaml, const std::string& path) { return parsePlan(yaml, path, nullptr); }

Plan loadPlanString(const std::string& yaml, const std::string& path, const Model& model) {
  return parsePlan(yaml, path, &model);
}

Phase loadPhaseString(const std::string& yaml, const std::string& path, const Model& model) {
  const YAML::Node root = parseYaml(yaml, path);
  const Field f(path, root, "", root.Mark());
  if (!root.IsMap()) f.fail("a phase must be a mapping with keys name, controller, duration, ...");
  Plan plan;
  plan.path = path;
  plan.model = model;
  return parsePhase(f, 0, plan, TaskConstraints());
}

Plan loadPlan(const std::string& path) { return loadPlanString(readTextFile(path, "plan"), path); }

void overrideSimMode(Plan& plan, SimMode mode, const std::string& option) {
  for (const Phase& p : plan.phases)
    if (!p.law && mode == SimMode::Kinematic)
      throw PlanError(plan.path + ": phase '" + p.name + "': controller 'torque' is torque-driven: it needs " +
                      modeOverrideText(option, SimMode::Dynamic));
  plan.options.mode = mode;
}

}  // namespace rnsim
