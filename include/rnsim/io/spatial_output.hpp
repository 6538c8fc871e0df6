/// @file
/// Output of a spatial run: the trajectory CSV (units in every column name) and the
/// per-phase report as text and JSON. Files are written through AtomicFile.
#pragma once

#include <string>
#include <vector>

#include "rnsim/io/atomic_file.hpp"
#include "rnsim/io/spatial_plan.hpp"

namespace rnsim::spatial {

/// The trajectory's columns, for the CSV and the Python arrays: t_s, phase, base_x_m,
/// base_y_m, base_z_m, base_qx, base_qy, base_qz, base_qw, base_roll_deg,
/// base_pitch_deg, base_yaw_deg, base_wx_deg_s, base_wy_deg_s, base_wz_deg_s (base frame),
/// <joint>_deg..., <joint>_rate_deg_s..., tau_<joint>_Nm... (prismatic: _m, _m_s, _N),
/// <frame>_x_m, <frame>_y_m, <frame>_z_m per frame, h_<wheel>_Nms..., tau_<wheel>_Nm...,
/// com_x_m, com_y_m, com_z_m, P_x_Ns, P_y_Ns, P_z_Ns, L_x_Nms, L_y_Nms, L_z_Nms,
/// P_drift_Ns, L_drift_Nms (|P - P0|, |L - L0| from the first sample), energy_J,
/// quat_norm_error, and for rate-law phases with an end-effector target (blank elsewhere)
/// ee_error_m, sigma_min_m, ee_orientation_error_deg, target_x_m, target_y_m, target_z_m.
/// As values, `phase` is the phase index. Declared once, in src/spatial/output.cpp.
class TrajectoryColumns {
 public:
  TrajectoryColumns(const Model& model, const std::vector<TorquePhase>& phases);
  const std::vector<std::string>& names() const { return names_; }
  int size() const { return static_cast<int>(names_.size()); }
  /// The CSV header line (with newline).
  std::string header() const;
  /// The values of sample @p s into @p out (size() of them).
  void values(const Sample& s, double* out);
  /// The CSV row (with newline) of values @p v; the phase column as the phase's name.
  void formatRow(const double* v, std::string& line) const;

 private:
  Model model_;                      // for the per-joint, per-frame and per-wheel columns
  std::vector<double> joint_scale_;  // per joint: rad -> deg, or 1 (prismatic)
  std::vector<std::string> names_, phase_fields_;
  std::vector<unsigned char> empty_if_nan_;  // per column: NaN written as an empty field
  Eigen::Vector3d P0_ = Eigen::Vector3d::Zero(), L0_ = Eigen::Vector3d::Zero();
  bool first_ = true;
};

/// Number of columns of the trajectory CSV for @p model (34 + 3 n + 3 frames + 2 wheels),
/// from the column set TrajectoryColumns writes.
int csvColumnCount(const Model& model);

/// Streams samples as CSV rows, header first.
class CsvWriter {
 public:
  CsvWriter(AtomicFile& file, const Model& model, const std::vector<TorquePhase>& phases);
  void write(const Sample& s);
  long rows() const { return rows_; }

 private:
  AtomicFile& file_;
  TrajectoryColumns columns_;
  std::string line_;
  std::vector<double> values_;
  long rows_ = 0;
};

/// Human-readable per-phase report (a table, then the run's totals).
std::string formatReport(const Plan& plan, const SimResult& result);

/// The same figures as JSON.
std::string reportJson(const Plan& plan, const SimResult& result, const std::string& csv_path);

/// `rnsim model` for a spatial robot: bodies, joints (axes, origins), inertias, frames,
/// wheels, total mass and the reaction null-space dimension at zero angles.
std::string describeModel(const Model& model);

}  // namespace rnsim::spatial
