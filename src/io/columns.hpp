// Internal (src/ only): a trajectory column set declared once. A backend writes one
// function template `declare(Sink& c, ...)` that names every column with its unit and
// its value on one line each, in CSV order:
//   c.add("t_s", [](const Sample& s) { return s.t; });
//   c.perJoint(m, "", "_deg", "_m", [&](const Sample& s, int k) { return s.theta(k) * scale[k]; });
//   c.perItem(nf, frameName, {"_x_m", "_y_m", "_z_m"}, [](const Sample& s, int f, int a) { return s.frames(a, f); });
// and runs it with the sinks below: Names (the header, which columns are blank when NaN),
// Count (csvColumnCount and the output estimates) and Values (each sample's row; the name
// arguments are never formed there, and the value lambdas inline).
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "rnsim/joint.hpp"

namespace rnsim::columns {

/// Whether a column's NaN is written as an empty CSV field (a value that does not apply).
enum class Nan { Number, Blank };

/// Collects the names (and the blank-when-NaN flags) of a column set.
struct Names {
  std::vector<std::string> names;
  std::vector<unsigned char> blank_if_nan;

  template <typename F>
  void add(const char* name, F&&, Nan nan = Nan::Number) {
    push(name, nan);
  }
  /// One column per joint: prefix + joint name + the revolute or the prismatic suffix.
  template <typename AnyModel, typename F>
  void perJoint(const AnyModel& m, const char* prefix, const char* revolute, const char* prismatic, F&&) {
    for (int k = 0; k < m.nj(); ++k)
      push(prefix + m.jointName(k) + (m.bodies[m.dof_body[k]].joint == JointType::Prismatic ? prismatic : revolute),
           Nan::Number);
  }
  /// One column per suffix: prefix + suffix, the entries of one vector value.
  template <typename F>
  void perAxis(const char* prefix, std::initializer_list<const char*> suffixes, F&&) {
    for (const char* suffix : suffixes) push(std::string(prefix) + suffix, Nan::Number);
  }
  /// For each of @p count items (joints, frames, wheels), one column per suffix:
  /// name(i) + suffix (item-major: x, y of item 0, then of item 1, ...).
  template <typename NameOf, typename F>
  void perItem(int count, NameOf&& name, std::initializer_list<const char*> suffixes, F&&) {
    for (int i = 0; i < count; ++i)
      for (const char* suffix : suffixes) push(name(i) + suffix, Nan::Number);
  }

 private:
  void push(std::string name, Nan nan) {
    names.push_back(std::move(name));
    blank_if_nan.push_back(nan == Nan::Blank);
  }
};

/// Counts the columns of a column set (no names formed).
struct Count {
  int n = 0;
  template <typename F>
  void add(const char*, F&&, Nan = Nan::Number) {
    ++n;
  }
  template <typename AnyModel, typename F>
  void perJoint(const AnyModel& m, const char*, const char*, const char*, F&&) {
    n += m.nj();
  }
  template <typename F>
  void perAxis(const char*, std::initializer_list<const char*> suffixes, F&&) {
    n += static_cast<int>(suffixes.size());
  }
  template <typename NameOf, typename F>
  void perItem(int count, NameOf&&, std::initializer_list<const char*> suffixes, F&&) {
    n += count * static_cast<int>(suffixes.size());
  }
};

/// Writes one sample's values, in column order, to @p out.
template <typename Sample>
struct Values {
  const Sample& s;
  double* out;

  template <typename F>
  void add(const char*, F&& value, Nan = Nan::Number) {
    *out++ = value(s);
  }
  template <typename AnyModel, typename F>
  void perJoint(const AnyModel& m, const char*, const char*, const char*, F&& value) {
    for (int k = 0; k < m.nj(); ++k) *out++ = value(s, k);
  }
  template <typename F>
  void perAxis(const char*, std::initializer_list<const char*> suffixes, F&& value) {
    const auto v = value(s).eval();  // evaluated once for all its columns (never an expression over a temporary)
    for (int a = 0; a < static_cast<int>(suffixes.size()); ++a) *out++ = v(a);
  }
  template <typename NameOf, typename F>
  void perItem(int count, NameOf&&, std::initializer_list<const char*> suffixes, F&& value) {
    const int axes = static_cast<int>(suffixes.size());
    for (int i = 0; i < count; ++i)
      for (int a = 0; a < axes; ++a) *out++ = value(s, i, a);
  }
};

}  // namespace rnsim::columns
