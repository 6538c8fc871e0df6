// Spatial trajectory CSV, per-phase report and `rnsim model` text
// (include/rnsim/io/spatial_output.hpp).
#include "rnsim/io/spatial_output.hpp"

#include <Eigen/SVD>
#include <cstdio>
#include <sstream>

#include "io/columns.hpp"
#include "rnsim/io/format.hpp"
#include "rnsim/io/output.hpp"
#include "rnsim/spatial.hpp"
#include "rnsim/version.hpp"

namespace rnsim::spatial {

namespace {

constexpr double kRad2Deg = 180.0 / M_PI;

std::string num(double v, int digits = 6) { return formatNumber(v, digits); }

bool prismatic(const Model& m, int k) { return m.bodies[m.dof_body[k]].joint == JointType::Prismatic; }

// The trajectory CSV's columns, each declared once, on one line: its name (with its unit)
// and its value (columns.hpp). @p scale: 1 for prismatic joints, 180/pi for revolute ones;
// @p P0, @p L0: the first sample's momenta. The last six are blank outside rate-law phases
// with an end-effector target (the target inertial).
template <typename Sink>
void declareColumns(Sink& c, const Model& m, const std::vector<double>& scale, const Eigen::Vector3d& P0,
                    const Eigen::Vector3d& L0) {
  using columns::Nan;
  const auto frame = [&m](int f) { return m.frames[static_cast<size_t>(f)].name; };
  c.add("t_s", [](const Sample& s) { return s.t; });
  c.add("phase", [](const Sample& s) { return static_cast<double>(s.phase); });  // its index; the CSV its name
  c.perAxis("base", {"_x_m", "_y_m", "_z_m"}, [](const Sample& s) { return s.base_position; });
  c.perAxis("base", {"_qx", "_qy", "_qz", "_qw"}, [](const Sample& s) { return s.quaternion; });
  c.perAxis("base", {"_roll_deg", "_pitch_deg", "_yaw_deg"}, [](const Sample& s) {
    return Eigen::Vector3d(matrixToRpy<double>(quaternionToMatrix<double>(s.quaternion)) * kRad2Deg);
  });
  c.perAxis("base", {"_wx_deg_s", "_wy_deg_s", "_wz_deg_s"}, [](const Sample& s) { return Eigen::Vector3d(s.w_b * kRad2Deg); });
  c.perJoint(m, "", "_deg", "_m", [&](const Sample& s, int k) { return s.theta(k) * scale[k]; });
  c.perJoint(m, "", "_rate_deg_s", "_rate_m_s", [&](const Sample& s, int k) { return s.dtheta(k) * scale[k]; });
  c.perJoint(m, "tau_", "_Nm", "_N", [](const Sample& s, int k) { return s.tau(k); });
  c.perItem(static_cast<int>(m.frames.size()), frame, {"_x_m", "_y_m", "_z_m"}, [](const Sample& s, int f, int i) { return s.frames(i, f); });
  c.perItem(m.nw(), [&m](int k) { return "h_" + m.wheels[k].name; }, {"_Nms"}, [](const Sample& s, int k, int) { return s.h(k); });
  c.perItem(m.nw(), [&m](int k) { return "tau_" + m.wheels[k].name; }, {"_Nm"}, [](const Sample& s, int k, int) { return s.tau_w(k); });
  c.perAxis("com", {"_x_m", "_y_m", "_z_m"}, [](const Sample& s) { return s.com; });
  c.perAxis("P", {"_x_Ns", "_y_Ns", "_z_Ns"}, [](const Sample& s) { return s.P; });
  c.perAxis("L", {"_x_Nms", "_y_Nms", "_z_Nms"}, [](const Sample& s) { return s.L; });
  c.add("P_drift_Ns", [&P0](const Sample& s) { return (s.P - P0).norm(); });
  c.add("L_drift_Nms", [&L0](const Sample& s) { return (s.L - L0).norm(); });
  c.add("energy_J", [](const Sample& s) { return s.energy; });
  c.add("quat_norm_error", [](const Sample& s) { return s.quaternion_norm - 1; });
  c.add("ee_error_m", [](const Sample& s) { return s.ee_error; }, Nan::Blank);
  c.add("sigma_min_m", [](const Sample& s) { return s.sigma_min; }, Nan::Blank);
  c.add("ee_orientation_error_deg", [](const Sample& s) { return s.ee_orientation_error * kRad2Deg; }, Nan::Blank);
  c.add("target_x_m", [](const Sample& s) { return s.target(0); }, Nan::Blank);
  c.add("target_y_m", [](const Sample& s) { return s.target(1); }, Nan::Blank);
  c.add("target_z_m", [](const Sample& s) { return s.target(2); }, Nan::Blank);
}

std::vector<double> jointScale(const Model& m) {
  std::vector<double> scale;
  for (int k = 0; k < m.nj(); ++k) scale.push_back(prismatic(m, k) ? 1.0 : kRad2Deg);
  return scale;
}

}  // namespace

int csvColumnCount(const Model& model) {
  columns::Count c;
  declareColumns(c, model, {}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  return c.n;
}

TrajectoryColumns::TrajectoryColumns(const Model& m, const std::vector<TorquePhase>& phases)
    : model_(m), joint_scale_(jointScale(m)) {
  columns::Names c;
  declareColumns(c, m, joint_scale_, P0_, L0_);
  names_ = std::move(c.names);
  empty_if_nan_ = std::move(c.blank_if_nan);
  for (const TorquePhase& p : phases) phase_fields_.push_back(csvField(p.name));
}

std::string TrajectoryColumns::header() const { return csvHeaderLine(names_); }

void TrajectoryColumns::values(const Sample& s, double* o) {
  if (first_) {
    P0_ = s.P;
    L0_ = s.L;
    first_ = false;
  }
  columns::Values<Sample> c{s, o};
  declareColumns(c, model_, joint_scale_, P0_, L0_);
}

void TrajectoryColumns::formatRow(const double* v, std::string& o) const {
  formatCsvRow(v, size(), phase_fields_, empty_if_nan_.data(), o);
}

CsvWriter::CsvWriter(AtomicFile& file, const Model& model, const std::vector<TorquePhase>& phases)
    : file_(file), columns_(model, phases), values_(static_cast<size_t>(columns_.size())) {
  file_.write(columns_.header());
}

void CsvWriter::write(const Sample& s) {
  columns_.values(s, values_.data());
  columns_.formatRow(values_.data(), line_);
  file_.write(line_);
  ++rows_;
}

std::string formatReport(const Plan& plan, const SimResult& r) {
  std::ostringstream o;
  const auto& io = plan.options.integrator;
  o << "rnsim " << RNSIM_VERSION_STRING << ": plan '" << plan.name << "' (" << plan.model.name << ", spatial, "
    << formulationName(plan.options.formulation) << " formulation, " << simModeName(plan.options.mode) << " mode, "
    << integratorName(io) << " rtol " << num(io.rtol)
    << " atol " << num(io.atol) << ")\n";
  int wn = 8, wc = 10;
  for (const PhaseReport& p : r.phases) {
    wn = std::max(wn, static_cast<int>(p.name.size()));
    wc = std::max(wc, static_cast<int>(p.controller.size()));
  }
  char line[1024];
  std::snprintf(line, sizeof line, "%-*s %-*s %-11s %10s %10s %10s %10s %10s %10s %10s %-7s %10s %8s %8s\n", wn, "phase",
                wc, "controller", "t [s]", "max turn", "P drift", "L drift", "L scale", "E drift", "joint err", "ee err",
                "goal", "peak|tRW|", "steps", "wall");
  o << line;
  std::snprintf(line, sizeof line, "%-*s %-*s %-11s %10s %10s %10s %10s %10s %10s %10s %-7s %10s %8s %8s\n", wn, "", wc, "",
                "", "[deg]", "[N s]", "[N m s]", "[N m s]", "[J]", "[rad|m]", "[m]", "", "[N m]", "", "[ms]");
  o << line;
  auto opt = [](double v) { return std::isnan(v) ? std::string("-") : num(v, 3); };
  for (const PhaseReport& p : r.phases) {
    const char* goal = !p.hasGoal() ? "-" : p.goal_met ? "met" : p.stalled ? "STALLED" : "MISSED";  // as planar
    std::snprintf(line, sizeof line, "%-*s %-*s %-11s %10.4g %10.3g %10.3g %10.4g %10s %10s %10s %-7s %10.4g %8ld %8.2f\n",
                  wn, p.name.c_str(), wc, p.controller.c_str(), (num(p.t_start, 4) + "-" + num(p.t_end, 4)).c_str(),
                  p.max_attitude_change_deg, p.max_P_drift, p.max_L_drift, p.momentum_scale, opt(p.max_energy_drift).c_str(),
                  opt(p.final_joint_error).c_str(), opt(p.final_ee_error).c_str(), goal, p.peak_wheel_torque, p.steps,
                  p.wall_time * 1e3);
    o << line;
  }
  for (const PhaseReport& p : r.phases) {
    if (!p.goal_met && std::isnan(p.final_ee_error))
      o << "goal: phase '" << p.name << "' ended " << num(p.final_joint_error, 4)
        << " rad (m for a prismatic joint) from its joint goal, beyond goal.tolerance_deg\n";
    else if (!p.goal_met)
      o << "goal: phase '" << p.name << "' ended " << num(p.final_ee_error, 4) << " m"
        << (std::isnan(p.final_orientation_error) ? "" : " and " + num(p.final_orientation_error * kRad2Deg, 4) + " deg")
        << " from its end-effector target"
        << (p.stalled ? " (stalled: the law's drive |J^T dx| = " + num(p.final_drive, 3) +
                            " m^2 has vanished there; J has lost rank, sigma_min " + num(p.min_sigma, 3) + " m)"
                      : "")
        << "\n";
    if (!std::isnan(p.min_sigma))
      o << "task: phase '" << p.name << "': smallest singular value of the law's Jacobian " << num(p.min_sigma, 3)
        << " m, manipulability " << num(p.min_manipulability, 3) << " (minima), peak joint rate "
        << num(p.peak_joint_rate * 180 / M_PI, 3) << " deg/s\n";
  }
  for (const PhaseReport& p : r.phases) o << constraintLine(p.name, p);
  std::snprintf(line, sizeof line, "total: %ld steps, %ld rhs evaluations, %ld error-test failures, wall %.2f ms\n",
                r.stats.steps, r.stats.rhs_evals, r.stats.error_test_failures, r.wall_time * 1e3);
  o << line;
  return o.str();
}

std::string reportJson(const Plan& plan, const SimResult& r, const std::string& csv_path) {
  auto q = [](const std::string& s) { return jsonStr(s); };
  auto n = [](double v) { return jsonNum(v); };
  std::ostringstream o;
  o << "{\n  \"rnsim_version\": " << q(RNSIM_VERSION_STRING) << ",\n  \"plan\": " << q(plan.name) << ",\n  \"backend\": \"spatial\""
    << ",\n  \"end_effector\": " << q(plan.model.frames[static_cast<size_t>(plan.model.ee_frame)].name)
    << ",\n  \"formulation\": " << q(formulationName(plan.options.formulation)) << ",\n  \"mode\": "
    << q(simModeName(plan.options.mode)) << ",\n  \"csv\": " << (csv_path.empty() ? "null" : q(csv_path))
    << ",\n  \"phases\": [";
  for (size_t i = 0; i < r.phases.size(); ++i) {
    const PhaseReport& p = r.phases[i];
    o << (i ? "," : "") << "\n    {\"name\": " << q(p.name) << ", \"controller\": " << q(p.controller) << ", \"t_start_s\": "
      << n(p.t_start) << ", \"t_end_s\": " << n(p.t_end) << ", \"max_attitude_change_deg\": " << n(p.max_attitude_change_deg)
      << ", \"max_P_drift_Ns\": " << n(p.max_P_drift) << ", \"max_L_drift_Nms\": " << n(p.max_L_drift)
      << ", \"momentum_scale_Nms\": " << n(p.momentum_scale) << ", \"max_com_drift_m\": " << n(p.max_com_drift)
      << ", \"max_energy_drift_J\": " << n(p.max_energy_drift) << ", \"max_quaternion_norm_error\": "
      << n(p.max_quaternion_norm_error) << ", \"final_joint_error\": " << n(p.final_joint_error)
      << ", \"final_ee_error_m\": " << n(p.final_ee_error)
      << ", \"final_orientation_error_deg\": " << n(p.final_orientation_error * kRad2Deg) << ", \"has_goal\": " << (p.hasGoal() ? "true" : "false") << ", \"goal_met\": " << (p.goal_met ? "true" : "false")
      << ", \"goal_reached\": " << (p.goal_met ? "true" : "false")  // deprecated spelling of goal_met
      << ", \"stalled\": " << (p.stalled ? "true" : "false") << ", \"final_drive_m2\": " << n(p.final_drive)
      << ", \"min_sigma_m\": " << n(p.min_sigma) << ", \"min_manipulability\": " << n(p.min_manipulability)
      << ", \"peak_joint_rate_deg_s\": " << n(p.peak_joint_rate * 180 / M_PI)
      << ", \"peak_wheel_torque_Nm\": " << n(p.peak_wheel_torque) << ", \"peak_wheel_momentum_Nms\": " << n(p.peak_wheel_momentum)
      << ", \"wheel_momentum_exceeded\": " << (p.wheel_momentum_exceeded ? "true" : "false")
      << ", \"wheel_saturation_time_s\": " << n(p.wheel_saturation_time) << ", \"max_attitude_deg\": "
      << n(p.max_attitude_deg) << ", \"steps\": " << p.steps << ", \"rhs_evals\": " << p.rhs_evals
      << ", \"wall_time_s\": " << n(p.wall_time) << phaseChecksJson(p) << "}";
  }
  o << "\n  ],\n  \"constraints_ok\": " << (r.constraints_ok() ? "true" : "false") << ",\n  \"steps\": " << r.stats.steps << ",\n  \"rhs_evals\": " << r.stats.rhs_evals << ",\n  \"wall_time_s\": "
    << n(r.wall_time) << "\n}\n";
  return o.str();
}

namespace {
std::string vec3(const Eigen::Vector3d& v) { return "(" + num(v.x(), 5) + ", " + num(v.y(), 5) + ", " + num(v.z(), 5) + ")"; }
}  // namespace

struct NullSpace {
  int rank = 0;
  Eigen::Vector3d Hw_diagonal;
};

// Rank of H~_wm with every revolute joint at @p angle rad (prismatic at angle / 10 m).
NullSpace reactionNullSpace(const Model& m, double angle) {
  Data d(m);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(4 + m.nj());
  s(3) = 1;
  for (int k = 0; k < m.nj(); ++k) s(4 + k) = prismatic(m, k) ? angle / 10 : angle;
  reducedDynamics(m, d, s, Eigen::VectorXd::Zero(m.nr()), Eigen::Vector3d::Zero());
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(d.Ht.topRightCorner(3, m.nj())).singularValues();
  NullSpace ns;
  for (int i = 0; i < sv.size(); ++i) ns.rank += sv(i) > 1e-9 * std::max(1.0, sv(0));
  ns.Hw_diagonal = d.Ht.topLeftCorner(3, 3).diagonal();
  return ns;
}

std::string describeModel(const Model& m) {
  std::ostringstream o;
  o << "robot '" << m.name << "' (spatial): " << m.nb() << " bodies, " << m.nj() << " moving joints, " << m.nw()
    << " reaction wheels, total mass " << num(m.totalMass()) << " kg\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-3s %-14s %-10s %-14s %-22s %-24s %10s %-24s %s\n", "#", "body", "joint", "joint name",
                "axis", "origin [m]", "mass [kg]", "CoM [m]", "principal inertias [kg m2]");
  o << line;
  for (int i = 0; i < m.nb(); ++i) {
    const Body& b = m.bodies[i];
    const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(b.inertia).eigenvalues();
    std::snprintf(line, sizeof line, "%-3d %-14s %-10s %-14s %-22s %-24s %10.6g %-24s %s\n", i, b.name.c_str(),
                  i == 0 ? "floating" : jointTypeName(b.joint), i == 0 ? "-" : b.joint_name.c_str(),
                  b.joint == JointType::Fixed ? "-" : vec3(b.axis).c_str(), i == 0 ? "-" : vec3(b.joint_origin).c_str(), b.mass,
                  vec3(b.com).c_str(), vec3(e).c_str());
    o << line;
  }
  for (const Frame& f : m.frames)
    o << "frame '" << f.name << "': " << vec3(f.origin) << " m in body '" << m.bodies[f.body].name << "'"
      << (f.name == m.endEffector().name ? " (end-effector)" : "") << "\n";
  for (const Wheel& w : m.wheels)
    o << "wheel '" << w.name << "': axis " << vec3(w.axis) << ", J " << num(w.inertia) << " kg m^2, |tau| <= "
      << num(w.max_torque) << " N m, |h| <= " << num(w.max_momentum) << " N m s\n";
  // the reaction null space: dim = n - rank(H~_wm), at zero angles and at a generic posture
  for (const double angle : {0.0, 0.5}) {
    const NullSpace ns = reactionNullSpace(m, angle);
    o << "reaction null space at " << (angle == 0 ? "zero joint angles" : "every joint at 0.5 rad (0.05 m prismatic)")
      << ": dimension " << m.nj() - ns.rank << " (n = " << m.nj() << ", rank H~_wm = " << ns.rank << "); H~_w diagonal "
      << vec3(ns.Hw_diagonal) << " kg m^2\n";
  }
  return o.str();
}

}  // namespace rnsim::spatial
