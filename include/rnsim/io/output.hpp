/// @file
/// Output of a run: the trajectory CSV (units in every column name), the per-phase
/// report as text and JSON, all written atomically (temporary file, then rename).
#pragma once

#include <cstdio>
#include <string>

#include "rnsim/io/atomic_file.hpp"
#include "rnsim/io/plan.hpp"

namespace rnsim {

/// The trajectory's columns, in one place for the CSV and the Python arrays: names (units
/// in every name) and each sample's values. Columns: t_s, phase, base_x_m, base_y_m,
/// base_phi_deg, base_w_deg_s, <joint>_deg..., <joint>_rate_deg_s..., ee_x_m, ee_y_m,
/// ee_A_x_m, ee_A_y_m, ee_error_m, tau_<joint>_Nm..., tau_rw_Nm, rw_saturated, h_w_Nms,
/// L_total_Nms, L_drift_Nms, sigma_min_m, target_x_m, target_y_m, <joint>_x_m,
/// <joint>_y_m... (prismatic joints in m, m/s and N). As values, `phase` is the phase
/// index and a missing ee_error or target is NaN (an empty CSV field).
class TrajectoryColumns {
 public:
  TrajectoryColumns(const Model& model, const std::vector<Phase>& phases);
  const std::vector<std::string>& names() const { return names_; }
  int size() const { return static_cast<int>(names_.size()); }
  /// The CSV header line (RFC 4180 quoting, with newline).
  std::string header() const;
  /// The values of sample @p s into @p out (size() of them). L_drift is relative to the
  /// first sample given.
  void values(const Sample& s, double* out);
  /// The CSV row (with newline) of values @p v, as the CLI writes it.
  void formatRow(const double* v, std::string& line) const;

 private:
  Model model_;                              // for the per-joint columns
  std::vector<double> scale_;                // per joint: 1 (prismatic: m) or 180/pi (revolute: deg)
  std::vector<std::string> names_, phase_fields_;
  std::vector<unsigned char> empty_if_nan_;  // per column: written as an empty field when NaN
  double L0_ = 0;
  bool first_ = true;
};

/// Streams samples as CSV rows (TrajectoryColumns), header first.
class CsvWriter {
 public:
  CsvWriter(AtomicFile& file, const Model& model, const std::vector<Phase>& phases);
  void write(const Sample& s);
  /// Writes one row of values (as TrajectoryColumns::values gives them).
  void writeValues(const double* v);
  long rows() const { return rows_; }
  const TrajectoryColumns& columns() const { return columns_; }

 private:
  AtomicFile& file_;
  TrajectoryColumns columns_;
  std::string line_;           // reused row buffer
  std::vector<double> values_;
  long rows_ = 0;
};

/// Number of columns of the trajectory CSV for @p model (19 + 5 n), from the column set
/// TrajectoryColumns writes.
int csvColumnCount(const Model& model);

/// @p field as one CSV field (RFC 4180): quoted, with quotes doubled, if it holds a comma,
/// a quote, a carriage return or a newline; unchanged otherwise.
std::string csvField(const std::string& field);

/// The CSV header line of @p names (RFC 4180 quoting, with newline).
std::string csvHeaderLine(const std::vector<std::string>& names);

/// One trajectory CSV row (with newline) of the @p n values @p v: v[0] the time, v[1] the
/// phase index (written as @p phase_fields[v[1]], already CSV-quoted), the rest numbers;
/// a NaN value is an empty field where @p empty_if_nan (may be null) is nonzero.
void formatCsvRow(const double* v, int n, const std::vector<std::string>& phase_fields, const unsigned char* empty_if_nan,
                  std::string& out);

/// Appends @p v as printf's "%.10g" would write it (the same text as std::to_chars with
/// general format and precision 10, several times faster; CSV formatting is a large part
/// of a run). NaN/inf as "nan"/"inf".
void appendNumber(std::string& out, double v);

/// The longest text appendNumber writes ("-1.234567891e-308": 17 characters), rounded up.
constexpr int kMaxNumberChars = 32;

/// appendNumber into a buffer: writes at most kMaxNumberChars characters at @p p and
/// returns the end of the text.
char* writeNumber(char* p, double v);

/// @p v as a JSON number (12 significant digits), "null" if not finite.
std::string jsonNum(double v);

/// @p s as a JSON string (quoted, escaped).
std::string jsonStr(const std::string& s);

/// What a phase's checks found (either backend's PhaseReport) as JSON fields, each
/// preceded by ", ": constraint_violated, constraint_message, limit_violations,
/// stopped_stalled.
std::string phaseChecksJson(const PhaseChecks& p);

/// The report's line for phase @p name's violated constraints ("constraint violated:
/// phase 'NAME': ...\n"; empty if none).
inline std::string constraintLine(const std::string& name, const PhaseChecks& p) {
  return p.constraint_violated ? "constraint violated: phase '" + name + "': " + p.constraint_message + "\n" : "";
}

/// Human-readable per-phase report (a fixed-width table and notes).
std::string formatReport(const Plan& plan, const SimResult& result);

/// The same figures as JSON.
std::string reportJson(const Plan& plan, const SimResult& result, const std::string& csv_path);

}  // namespace rnsim
