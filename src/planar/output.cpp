// CSV, text and JSON output, written atomically.
#include "rnsim/io/format.hpp"
#include "rnsim/io/output.hpp"

#include <unistd.h>

#include <charconv>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "io/columns.hpp"
#include "rnsim/version.hpp"

namespace rnsim {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;

std::string num(double v, int prec = 6) { return formatNumber(v, prec); }
}  // namespace

std::string jsonNum(double v) { return std::isfinite(v) ? formatNumber(v, 12) : "null"; }

std::string phaseChecksJson(const PhaseChecks& p) {
  std::string o = ", \"constraint_violated\": " + std::string(p.constraint_violated ? "true" : "false") +
                  ", \"constraint_message\": " + jsonStr(p.constraint_message) + ", \"limit_violations\": [";
  for (size_t j = 0; j < p.limit_violations.size(); ++j) {
    const LimitViolation& v = p.limit_violations[j];
    o += (j ? ", " : "") + std::string("{\"joint\": ") + jsonStr(v.joint_name) + ", \"kind\": " + jsonStr(v.kind) +
         ", \"first_time_s\": " + jsonNum(v.first_time) + ", \"worst_si\": " + jsonNum(v.worst) +
         ", \"limit_si\": " + jsonNum(v.limit) + "}";
  }
  return o + "], \"stopped_stalled\": " + (p.stopped_stalled ? "true" : "false");
}

std::string jsonStr(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
      continue;
    }
    o += c;
  }
  return o + "\"";
}

std::string csvField(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string q = "\"";
  for (char c : field) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

namespace {

// The trajectory CSV's columns, each declared once, on one line: its name (with its unit)
// and its value (columns.hpp). @p scale: 1 for prismatic joints, 180/pi for revolute ones;
// @p L0: the first sample's L_total.
template <typename Sink>
void declareColumns(Sink& c, const Model& m, const std::vector<double>& scale, double L0) {
  using columns::Nan;
  const auto joint = [&m](int k) { return m.jointName(k); };
  c.add("t_s", [](const Sample& s) { return s.t; });
  c.add("phase", [](const Sample& s) { return static_cast<double>(s.phase); });  // its index; the CSV its name
  c.add("base_x_m", [](const Sample& s) { return s.base(0); });
  c.add("base_y_m", [](const Sample& s) { return s.base(1); });
  c.add("base_phi_deg", [](const Sample& s) { return s.phi_b * kRadToDeg; });
  c.add("base_w_deg_s", [](const Sample& s) { return s.w_b * kRadToDeg; });
  c.perJoint(m, "", "_deg", "_m", [&](const Sample& s, int k) { return s.theta(k) * scale[k]; });
  c.perJoint(m, "", "_rate_deg_s", "_rate_m_s", [&](const Sample& s, int k) { return s.dtheta(k) * scale[k]; });
  c.add("ee_x_m", [](const Sample& s) { return s.ee(0); });
  c.add("ee_y_m", [](const Sample& s) { return s.ee(1); });
  c.add("ee_A_x_m", [](const Sample& s) { return s.ee_A(0); });
  c.add("ee_A_y_m", [](const Sample& s) { return s.ee_A(1); });
  c.add("ee_error_m", [](const Sample& s) { return s.ee_error; }, Nan::Blank);
  c.perJoint(m, "tau_", "_Nm", "_N", [](const Sample& s, int k) { return s.tau(k); });
  c.add("tau_rw_Nm", [](const Sample& s) { return s.tau_rw; });
  c.add("rw_saturated", [](const Sample& s) { return s.saturated ? 1.0 : 0.0; });
  c.add("h_w_Nms", [](const Sample& s) { return s.h_w; });
  c.add("L_total_Nms", [](const Sample& s) { return s.L_total; });
  c.add("L_drift_Nms", [L0](const Sample& s) { return s.L_total - L0; });
  c.add("sigma_min_m", [](const Sample& s) { return s.sigma_min; });
  c.add("target_x_m", [](const Sample& s) { return s.target(0); }, Nan::Blank);
  c.add("target_y_m", [](const Sample& s) { return s.target(1); }, Nan::Blank);
  c.perItem(m.nj(), joint, {"_x_m", "_y_m"}, [](const Sample& s, int k, int a) { return s.joint_positions(a, k); });
}

std::vector<double> jointScale(const Model& m) {
  std::vector<double> scale;
  for (int k = 0; k < m.nj(); ++k) scale.push_back(m.bodies[m.dof_body[k]].joint == JointType::Prismatic ? 1.0 : kRadToDeg);
  return scale;
}

}  // namespace

int csvColumnCount(const Model& model) {
  columns::Count c;
  declareColumns(c, model, {}, 0);
  return c.n;
}

TrajectoryColumns::TrajectoryColumns(const Model& model, const std::vector<Phase>& phases)
    : model_(model), scale_(jointScale(model)) {
  for (const Phase& p : phases) phase_fields_.push_back(csvField(p.name));  // RFC 4180 quoting
  columns::Names c;
  declareColumns(c, model, scale_, 0);
  names_ = std::move(c.names);
  empty_if_nan_ = std::move(c.blank_if_nan);
}

std::string csvHeaderLine(const std::vector<std::string>& names) {
  std::string h;
  for (size_t i = 0; i < names.size(); ++i) h += (i ? "," : "") + csvField(names[i]);
  return h + "\n";
}

void formatCsvRow(const double* v, int n, const std::vector<std::string>& phase_fields, const unsigned char* empty_if_nan,
                  std::string& o) {
  const std::string& phase = phase_fields[static_cast<size_t>(v[1])];
  // one resize to the longest possible row, the numbers written straight into it
  o.resize(static_cast<size_t>(n) * (kMaxNumberChars + 1) + phase.size() + 1);
  char* const begin = &o[0];
  char* p = writeNumber(begin, v[0]);
  *p++ = ',';
  p = std::copy(phase.begin(), phase.end(), p);
  for (int i = 2; i < n; ++i) {
    *p++ = ',';
    if (!(empty_if_nan && empty_if_nan[i] && std::isnan(v[i]))) p = writeNumber(p, v[i]);
  }
  *p++ = '\n';
  o.resize(static_cast<size_t>(p - begin));
}

std::string TrajectoryColumns::header() const { return csvHeaderLine(names_); }

void TrajectoryColumns::values(const Sample& s, double* o) {
  if (first_) {
    L0_ = s.L_total;
    first_ = false;
  }
  columns::Values<Sample> c{s, o};
  declareColumns(c, model_, scale_, L0_);
}

void TrajectoryColumns::formatRow(const double* v, std::string& o) const {
  formatCsvRow(v, size(), phase_fields_, empty_if_nan_.data(), o);
}

CsvWriter::CsvWriter(AtomicFile& file, const Model& model, const std::vector<Phase>& phases)
    : file_(file), columns_(model, phases), values_(static_cast<size_t>(columns_.size())) {
  file_.write(columns_.header());
}

void CsvWriter::write(const Sample& s) {
  columns_.values(s, values_.data());
  writeValues(values_.data());
}

void CsvWriter::writeValues(const double* v) {
  columns_.formatRow(v, line_);
  file_.write(line_);  // throws at the first failed write: the run stops, nothing is renamed
  ++rows_;
}

namespace {

// 10^k in long double (64-bit mantissa) for k in [-350, 350].
struct PowersOfTen {
  long double p[701];
  PowersOfTen() {
    p[350] = 1.0L;
    for (int k = 1; k <= 350; ++k) {
      p[350 + k] = p[349 + k] * 10.0L;
      p[350 - k] = p[351 - k] / 10.0L;
    }
  }
  long double operator()(int k) const { return p[350 + k]; }
};
const PowersOfTen kPow10;

char* writeToChars(char* p, double v) {
  return std::to_chars(p, p + kMaxNumberChars, v, std::chars_format::general, 10).ptr;
}

// 10^k for k = 0..22 (exact: 10^22 < 2^74).
struct ExactPowersOfTen {
  unsigned __int128 p[23];
  ExactPowersOfTen() {
    p[0] = 1;
    for (int k = 1; k < 23; ++k) p[k] = p[k - 1] * 10;
  }
};
const ExactPowersOfTen kExactPow10;

// The 10 significant digits of a = M 2^q (M the 53-bit significand, q < 0) for a decimal
// exponent e with 9 - e in [0, 22]: m = round(M 10^(9-e) 2^q), computed exactly in 128-bit
// integers (M 10^22 < 2^127). Adjusts e when the estimate was one off. Returns false on
// an exact tie of the 11th digit (printf rounds it to even; left to std::to_chars) or when
// e leaves the exact range.
bool exactDigits(std::uint64_t M, int q, int& e, std::uint64_t& m) {
  for (int tries = 0; tries < 3; ++tries) {
    const int k = 9 - e;
    if (k < 0 || k > 22 || q >= 0 || q < -127) return false;
    const unsigned __int128 P = static_cast<unsigned __int128>(M) * kExactPow10.p[k];
    const int s = -q;
    const unsigned __int128 floor_v = P >> s;
    if (floor_v >= 10000000000ULL) {  // e estimated one too small
      ++e;
      continue;
    }
    if (floor_v < 1000000000ULL) {  // one too large
      --e;
      continue;
    }
    const unsigned __int128 rem = P - (floor_v << s), half = static_cast<unsigned __int128>(1) << (s - 1);
    if (rem == half) return false;
    m = static_cast<std::uint64_t>(floor_v) + (rem > half ? 1 : 0);
    return true;
  }
  return false;
}

// The long-double path (exponents outside the exact range): round(|v| 10^(9-e)) with a
// relative error ~1e-19, so the integer is right unless the fraction is within 1e-8 of
// one half (then false: std::to_chars decides).
bool longDoubleDigits(double a, int& e, std::uint64_t& m) {
  const long double al = a;
  if (al >= kPow10(e + 1)) ++e;
  if (al < kPow10(e)) --e;
  const long double x = al * kPow10(9 - e);  // in [1e9, 1e10)
  const auto ip = static_cast<std::uint64_t>(x);
  const long double frac = x - static_cast<long double>(ip);
  if (frac > 0.5L - 1e-8L && frac < 0.5L + 1e-8L) return false;  // near a tie: exact algorithm
  m = ip + (frac > 0.5L ? 1 : 0);
  return true;
}

// "00" .. "99": two digits per table lookup.
struct DigitPairs {
  char c[200];
  DigitPairs() {
    for (int i = 0; i < 100; ++i) {
      c[2 * i] = static_cast<char>('0' + i / 10);
      c[2 * i + 1] = static_cast<char>('0' + i % 10);
    }
  }
};
const DigitPairs kPairs;

// The five decimal digits of x < 100000 at d.
inline void fiveDigits(std::uint32_t x, char* d) {
  const std::uint32_t top = x / 10000, r = x % 10000;
  d[0] = static_cast<char>('0' + top);
  std::memcpy(d + 1, kPairs.c + 2 * (r / 100), 2);
  std::memcpy(d + 3, kPairs.c + 2 * (r % 100), 2);
}

// The text of %g for the 10 digits of m (1e9 <= m <= 1e10) and exponent e. The digits
// are moved in fixed 16-byte blocks (one SIMD move each, no memcpy call) that may write
// past the text's end; the caller's buffer has room (kMaxNumberChars).
char* writeDigits(char* p, bool negative, std::uint64_t m, int e) {
  if (m >= 10000000000ULL) {  // rounded up to 10^10
    m /= 10;
    ++e;
  }
  char d[32] = {};
  fiveDigits(static_cast<std::uint32_t>(m / 100000), d);
  fiveDigits(static_cast<std::uint32_t>(m % 100000), d + 5);
  int nd = 10;  // significant digits without trailing zeros
  while (nd > 1 && d[nd - 1] == '0') --nd;
  if (negative) *p++ = '-';
  if (e < -4 || e >= 10) {  // d.ddde+XX
    p[0] = d[0];
    p[1] = '.';
    std::memcpy(p + 2, d + 1, 16);
    p += nd > 1 ? nd + 1 : 1;
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    const int ae = e < 0 ? -e : e;
    if (ae >= 100) *p++ = static_cast<char>('0' + ae / 100);
    std::memcpy(p, kPairs.c + 2 * (ae % 100), 2);
    return p + 2;
  }
  if (e >= 0) {  // ddd.ddd (e + 1 <= 10 integer digits)
    std::memcpy(p, d, 16);
    p[e + 1] = '.';
    std::memcpy(p + e + 2, d + e + 1, 16);
    return p + (nd > e + 1 ? nd + 1 : e + 1);
  }
  std::memcpy(p, "0.0000", 6);  // 0.000ddd (e = -1 .. -4)
  p += 1 - e;
  std::memcpy(p, d, 16);
  return p + nd;
}

}  // namespace

// The 10 significant digits exactly in 128-bit integers for 1e-13 <= |v| < 1e10 (the
// values of a trajectory), else in long double with a tie guard; exact ties of the 11th
// digit, 0, non-finite values and extreme exponents go to std::to_chars. The text follows
// %g: trailing zeros dropped, exponent form for e < -4 or e >= 10. tests/unit/io checks it
// against printf on millions of values.
char* writeNumber(char* p, double v) {
  const double a = std::fabs(v);
  if (a == 0) {  // "0" or "-0"
    if (std::signbit(v)) *p++ = '-';
    *p++ = '0';
    return p;
  }
  if (!(a >= 1e-300 && a <= 1e300)) return writeToChars(p, v);  // subnormal, huge, nan, inf
  std::uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  const int e2 = static_cast<int>((bits >> 52) & 0x7ff) - 1023;  // a in [2^e2, 2^(e2+1))
  int e = (e2 * 78913) >> 18;  // floor(e2 log10 2) (as in Ryu): the decimal exponent, +-1
  std::uint64_t m = 0;
  const std::uint64_t M = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
  int ee = e;
  if (exactDigits(M, e2 - 52, ee, m)) return writeDigits(p, v < 0, m, ee);
  if (!longDoubleDigits(a, e, m) || m < 1000000000ULL) return writeToChars(p, v);
  return writeDigits(p, v < 0, m, e);
}

void appendNumber(std::string& out, double v) {
  char buf[kMaxNumberChars];
  out.append(buf, writeNumber(buf, v));
}



std::string formatReport(const Plan& plan, const SimResult& r) {
  std::ostringstream o;
  const auto& io = plan.options.integrator;
  o << "rnsim " << RNSIM_VERSION_STRING << ": plan '" << plan.name << "' (" << plan.model.name << ", "
    << simModeName(plan.options.mode) << " mode, " << integratorName(io) << " rtol " << num(io.rtol) << " atol "
    << num(io.atol) << ")\n";
  // name and controller columns as wide as their longest entry (at least 8 and 16)
  int wn = 8, wc = 16;
  for (const PhaseReport& p : r.phases) {
    wn = std::max(wn, static_cast<int>(p.name.size()));
    wc = std::max(wc, static_cast<int>(p.controller.size()));
  }
  char line[1024];
  std::snprintf(line, sizeof line, "%-*s %-*s %-11s %12s %10s %7s %-16s %-7s %11s %10s %7s %7s %8s\n", wn, "phase", wc,
                "controller", "t [s]", "max|phi_b|", "peak|tRW|", "sat", "final error", "goal", "min|th_n|",
                "L drift", "steps", "rhs", "wall");
  o << line;
  std::snprintf(line, sizeof line, "%-*s %-*s %-11s %12s %10s %7s %-16s %-7s %11s %10s %7s %7s %8s\n", wn, "", wc, "",
                "", "[deg]", "[N m]", "[s]", "", "", "[deg]", "[N m s]", "", "", "[ms]");
  o << line;
  for (const PhaseReport& p : r.phases) {
    const std::string span = num(p.t_start, 4) + "-" + num(p.t_end, 4);
    const std::string err = p.has_goal ? num(p.final_error, 3) + " " + p.error_unit : "-";
    const std::string goal = !p.has_goal ? "-" : p.goal_met ? "met" : p.stalled ? "STALLED" : "MISSED";
    std::snprintf(line, sizeof line, "%-*s %-*s %-11s %12.3g %10.4f %7.2f %-16s %-7s %11.2f %10.2g %7ld %7ld %8.2f\n",
                  wn, p.name.c_str(), wc, p.controller.c_str(), span.c_str(), p.max_attitude_deg, p.peak_wheel_torque,
                  p.time_saturated, err.c_str(), goal.c_str(), p.min_abs_last_joint_deg, p.momentum_drift, p.steps,
                  p.rhs_evals, p.wall_time * 1e3);
    o << line;
  }
  for (const PhaseReport& p : r.phases) {
    if (p.stalled)
      o << "stall: phase '" << p.name << "' came to rest " << num(p.final_error, 4)
        << " m short of its target with |J^T dx_e| = " << num(p.final_drive, 3)
        << " (the error lies in the null space of J^T: an equilibrium of the law, not the goal)\n";
    o << constraintLine(p.name, p);
  }
  std::snprintf(line, sizeof line, "total: %ld steps, %ld rhs evaluations, %ld error-test failures, wall %.2f ms\n",
                r.stats.steps, r.stats.rhs_evals, r.stats.error_test_failures, r.wall_time * 1e3);
  o << line;
  return o.str();
}

std::string reportJson(const Plan& plan, const SimResult& r, const std::string& csv_path) {
  std::ostringstream o;
  o << "{\n  \"rnsim_version\": " << jsonStr(RNSIM_VERSION_STRING) << ",\n  \"plan\": " << jsonStr(plan.path)
    << ",\n  \"name\": " << jsonStr(plan.name) << ",\n  \"model\": " << jsonStr(plan.model.name)
    << ",\n  \"mode\": " << jsonStr(simModeName(plan.options.mode)) << ",\n  \"csv\": " << jsonStr(csv_path)
    << ",\n  \"constraints_ok\": " << (r.constraints_ok() ? "true" : "false") << ",\n  \"phases\": [";
  for (size_t i = 0; i < r.phases.size(); ++i) {
    const PhaseReport& p = r.phases[i];
    o << (i ? "," : "") << "\n    {\"name\": " << jsonStr(p.name) << ", \"controller\": " << jsonStr(p.controller)
      << ", \"t_start_s\": " << jsonNum(p.t_start) << ", \"t_end_s\": " << jsonNum(p.t_end)
      << ", \"max_attitude_deg\": " << jsonNum(p.max_attitude_deg)
      << ", \"max_attitude_change_deg\": " << jsonNum(p.max_attitude_change_deg)
      << ", \"peak_wheel_torque_Nm\": " << jsonNum(p.peak_wheel_torque)
      << ", \"time_saturated_s\": " << jsonNum(p.time_saturated) << ", \"final_error\": " << jsonNum(p.final_error)
      << ", \"final_error_unit\": " << jsonStr(p.error_unit) << ", \"has_goal\": " << (p.has_goal ? "true" : "false")
      << ", \"goal_met\": " << (p.goal_met ? "true" : "false") << ", \"stalled\": " << (p.stalled ? "true" : "false")
      << ", \"final_drive\": " << jsonNum(p.final_drive)
      << ", \"min_abs_last_joint_deg\": " << jsonNum(p.min_abs_last_joint_deg)
      << ", \"min_sigma_m\": " << jsonNum(p.min_sigma) << ", \"momentum_drift_Nms\": " << jsonNum(p.momentum_drift)
      << ", \"momentum_scale_Nms\": " << jsonNum(p.momentum_scale)
      << ", \"steps\": " << p.steps << ", \"rhs_evals\": " << p.rhs_evals << ", \"wall_time_s\": " << jsonNum(p.wall_time)
      << phaseChecksJson(p) << "}";
  }
  o << "\n  ],\n  \"steps\": " << r.stats.steps << ",\n  \"rhs_evals\": " << r.stats.rhs_evals
    << ",\n  \"wall_time_s\": " << jsonNum(r.wall_time) << "\n}\n";
  return o.str();
}

}  // namespace rnsim
