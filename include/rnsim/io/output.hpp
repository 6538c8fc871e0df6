/// @file
/// Output of a run: the trajectory CSV (units in every column name), the per-phase
/// report as text and JSON, all written atomically (temporary file, then rename).
#pragma once

#include <cstdio>
#include <string>

#include "rnsim/io/atomic_file.hpp"
#include "rnsim/io/plan.hpp"

namespace rnsim {

/// Streams samples as CSV rows. Columns: t_s, phase, base_x_m, base_y_m, base_phi_deg,
/// base_w_deg_s, <joint>_deg..., <joint>_rate_deg_s..., ee_x_m, ee_y_m, ee_A_x_m,
/// ee_A_y_m, ee_error_m, tau_<joint>_Nm..., tau_rw_Nm, rw_saturated, h_w_Nms,
/// L_total_Nms, L_drift_Nms, sigma_min_m, target_x_m, target_y_m, <joint>_x_m,
/// <joint>_y_m... (prismatic joints in m and m/s; target empty without one).
class CsvWriter {
 public:
  CsvWriter(AtomicFile& file, const Model& model, const std::vector<Phase>& phases);
  void write(const Sample& s);
  long rows() const { return rows_; }

 private:
  AtomicFile& file_;
  std::string line_;  // reused row buffer
  std::vector<std::string> phase_names_;
  std::vector<bool> prismatic_;
  double L0_ = 0;
  bool first_ = true;
  long rows_ = 0;
};

/// Number of columns of the trajectory CSV for @p model (19 + 5 n).
inline int csvColumnCount(const Model& model) { return 19 + 5 * model.nj(); }

/// @p field as one CSV field (RFC 4180): quoted, with quotes doubled, if it holds a comma,
/// a quote, a carriage return or a newline; unchanged otherwise.
std::string csvField(const std::string& field);

/// Appends @p v as printf's "%.10g" would write it (the same text as std::to_chars with
/// general format and precision 10, several times faster; CSV formatting is a large part
/// of a run). NaN/inf as "nan"/"inf".
void appendNumber(std::string& out, double v);

/// Human-readable per-phase report (a fixed-width table and notes).
std::string formatReport(const Plan& plan, const SimResult& result);

/// The same figures as JSON.
std::string reportJson(const Plan& plan, const SimResult& result, const std::string& csv_path);

}  // namespace rnsim
