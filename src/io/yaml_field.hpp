// Internal (src/ only): strict YAML field access with file:line:col messages, shared by
// the plan and sweep parsers of both backends (the keys they share: io/model_keys.hpp).
// Includes yaml-cpp, so it must never be installed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rnsim/errors.hpp"
#include "rnsim/io/format.hpp"

namespace rnsim {
namespace yamlio {

constexpr double kDeg = M_PI / 180.0;

inline std::string fmt(double v) { return formatNumber(v, 10); }

inline std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

/// Levenshtein distance (for "did you mean" suggestions).
inline size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// The candidate closest to @p key within edit distance 2 (or a third of its length),
/// or "" if none is that close.
inline std::string closestKey(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::max<size_t>(2, key.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const size_t d = editDistance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

/// A YAML node with the dotted key path that leads to it, for messages.
class Field {
 public:
  Field(const std::string& file, YAML::Node node, std::string key, YAML::Mark mark)
      : file_(file), node_(std::move(node)), key_(std::move(key)), mark_(mark) {}

  [[noreturn]] void fail(const std::string& what) const { throw PlanError(where() + ": " + what); }
  /// "FILE:LINE:COL: KEY" of this field, the prefix of its messages.
  std::string where() const {
    std::ostringstream os;
    os << file_ << ":" << mark_.line + 1 << ":" << mark_.column + 1 << ": " << (key_.empty() ? "(top level)" : key_);
    return os.str();
  }
  std::string shown() const {
    if (!node_ || node_.IsNull()) return "nothing";
    if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
    if (node_.IsSequence()) return "a list";
    return "a mapping";
  }
  const std::string& key() const { return key_; }
  const YAML::Node& node() const { return node_; }

  bool has(const std::string& k) const { return node_.IsMap() && node_[k]; }

  /// Child k of a mapping (must exist). A missing key that a present, misspelt key
  /// resembles is reported as that unknown key first.
  Field operator[](const std::string& k) const {
    requireMap();
    const YAML::Node c = node_[k];
    if (!c) {
      for (auto it = node_.begin(); it != node_.end(); ++it) {
        const std::string present = it->first.Scalar();
        if (present != k && closestKey(present, {k}) == k)
          child(it->first, present).fail("unknown key '" + present + "' (did you mean '" + k + "'?)");
      }
      fail("missing required key '" + k + "'");
    }
    return Field(file_, c, key_.empty() ? k : key_ + "." + k, c.Mark());
  }
  /// Child i of a sequence.
  Field at(size_t i) const {
    return Field(file_, node_[i], key_ + "[" + std::to_string(i) + "]", node_[i].Mark());
  }
  size_t size() const { return node_.size(); }

  void requireMap() const {
    if (!node_.IsMap()) fail("expected a mapping of keys, got " + shown());
  }
  /// A mapping whose keys are plain names, each once (yaml-cpp keeps both of a repeated
  /// key and reads the first: a repeat is an error naming both places). allowOnly calls it.
  void requireUniqueKeys() const {
    requireMap();
    std::vector<std::pair<std::string, YAML::Mark>> seen;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (!it->first.IsScalar()) Field(file_, it->first, key_, it->first.Mark()).fail("a key must be a plain name");
      const std::string k = it->first.Scalar();
      for (const auto& [name, mark] : seen)
        if (name == k)
          child(it->first, k).fail("duplicate key '" + k + "' (first given at " + std::to_string(mark.line + 1) + ":" +
                                   std::to_string(mark.column + 1) + ")");
      seen.emplace_back(k, it->first.Mark());
    }
  }
  /// Every key must be one of @p allowed (catches typos, with the closest valid key).
  void allowOnly(const std::vector<std::string>& allowed) const {
    requireUniqueKeys();
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        const std::string near = closestKey(k, allowed);
        child(it->first, k).fail("unknown key '" + k + "' (" + (near.empty() ? "" : "did you mean '" + near + "'? ") +
                                 "allowed here: " + join(allowed) + ")");
      }
    }
  }
  double number() const {
    const double v = numberOrInfinity();
    if (!std::isfinite(v)) fail("expected a finite number, got " + shown());
    return v;
  }
  /// A number that may also be .inf or -.inf (a limit that is absent); never NaN.
  double numberOrInfinity() const {
    if (!node_.IsScalar()) fail("expected a number, got " + shown());
    double v;
    try {
      v = node_.as<double>();
    } catch (const YAML::Exception&) {
      fail("expected a number, got " + shown());
    }
    if (std::isnan(v)) fail("expected a finite number, got " + shown());
    return v;
  }
  /// A number > 0, or .inf.
  double positiveOrInfinity() const {
    const double v = numberOrInfinity();
    if (!(v > 0)) fail("must be > 0, got " + shown());
    return v;
  }
  const std::string& file() const { return file_; }
  double positive() const {
    const double v = number();
    if (!(v > 0)) fail("must be > 0, got " + shown());
    return v;
  }
  double nonNegative() const {
    const double v = number();
    if (v < 0) fail("must be >= 0, got " + shown());
    return v;
  }
  /// A whole number in [lo, hi], checked before any conversion to an integer type (a float
  /// cast outside the integer's range is undefined behaviour).
  long wholeNumber(long lo, long hi) const {
    const double v = number();
    if (v != std::floor(v)) fail("must be a whole number, got " + shown());
    if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)))
      fail("must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + shown());
    return static_cast<long>(v);
  }
  std::string text() const {
    if (!node_.IsScalar()) fail("expected a string, got " + shown());
    return node_.Scalar();
  }
  bool boolean() const {
    if (!node_.IsScalar()) fail("expected true or false, got " + shown());
    try {
      return node_.as<bool>();
    } catch (const YAML::Exception&) {
      fail("expected true or false, got " + shown());
    }
  }
  Eigen::VectorXd vector(int n = -1) const {
    if (!node_.IsSequence()) fail("expected a list of numbers, got " + shown());
    if (n >= 0 && static_cast<int>(node_.size()) != n)
      fail("expected " + std::to_string(n) + " numbers, got " + std::to_string(node_.size()));
    Eigen::VectorXd v(node_.size());
    for (size_t i = 0; i < node_.size(); ++i) v(i) = at(i).number();
    return v;
  }
  std::string choice(const std::vector<std::string>& options) const {
    const std::string s = text();
    if (std::find(options.begin(), options.end(), s) == options.end())
      fail("unknown value " + shown() + " (expected one of: " + join(options) + ")");
    return s;
  }

 private:
  Field child(const YAML::Node& key_node, const std::string& k) const {
    return Field(file_, key_node, key_.empty() ? k : key_ + "." + k, key_node.Mark());
  }
  std::string file_;
  YAML::Node node_;
  std::string key_;
  YAML::Mark mark_;
};

inline double numberOr(const Field& f, const std::string& k, double def) { return f.has(k) ? f[k].number() : def; }
inline double positiveOr(const Field& f, const std::string& k, double def) { return f.has(k) ? f[k].positive() : def; }
inline double nonNegativeOr(const Field& f, const std::string& k, double def) { return f.has(k) ? f[k].nonNegative() : def; }

/// A joint reference: 1-based number or joint name. Returns the 0-based index.
template <typename AnyModel>  // planar or spatial: nj() and jointName(k)
int jointRef(const Field& f, const AnyModel& m) {
  const YAML::Node& n = f.node();
  if (!n.IsScalar()) f.fail("expected a joint number (1.." + std::to_string(m.nj()) + ") or name, got " + f.shown());
  int idx = -1;
  try {
    idx = n.as<int>();
  } catch (const YAML::Exception&) {
    for (int k = 0; k < m.nj(); ++k)
      if (m.jointName(k) == n.Scalar()) return k;
    std::vector<std::string> names;
    for (int k = 0; k < m.nj(); ++k) names.push_back(m.jointName(k));
    f.fail("unknown joint " + f.shown() + " (joints: " + join(names) + ", or 1.." + std::to_string(m.nj()) + ")");
  }
  if (idx < 1 || idx > m.nj()) f.fail("joint number must be in 1.." + std::to_string(m.nj()) + ", got " + f.shown());
  return idx - 1;
}


/// Parses YAML text, turning syntax errors into PlanError "FILE:LINE:COL: YAML syntax error: ...".
inline YAML::Node parseYaml(const std::string& text, const std::string& path) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    std::ostringstream os;
    os << path << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": YAML syntax error: " << e.msg;
    throw PlanError(os.str());
  }
}

/// Largest plan, sweep or URDF file rnsim reads [bytes]: far above any real one, and a
/// bound against /dev/zero or a mistaken multi-gigabyte file.
constexpr std::uintmax_t kMaxInputBytes = 64u << 20;

/// The whole of a text file; PlanError "PATH: cannot open WHAT file" if it cannot be read,
/// is not a regular file or is larger than kMaxInputBytes.
inline std::string readTextFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw PlanError(path + ": cannot open " + what + " file (does it exist?)");
  if (!std::filesystem::is_regular_file(st)) throw PlanError(path + ": the " + what + " file is not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxInputBytes)
    throw PlanError(path + ": the " + what + " file is larger than " + std::to_string(kMaxInputBytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PlanError(path + ": cannot open " + what + " file (does it exist?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace yamlio
}  // namespace rnsim
