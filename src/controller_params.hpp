// Internal (src/ only): reads a controller's keys from a YAML mapping by the types its
// registry entry declares (control/registry.hpp), shared by the plan and sweep parsers.
#pragma once

#include <algorithm>

#include "rnsim/control/registry.hpp"
#include "yaml_field.hpp"

namespace rnsim {
namespace yamlio {

/// The `goal` of an end-effector controller: {ee: [x, y], frame, tolerance}.
inline EndEffectorTarget readEndEffectorGoal(const Field& goal, const ControllerSpec& spec, double& tolerance) {
  goal.allowOnly({"ee", "frame", "tolerance"});
  EndEffectorTarget t;
  t.position = goal["ee"].vector(2);
  if (goal.has("frame")) {
    t.frame = goal["frame"].choice({"inertial", "A"}) == "A" ? TaskFrame::A : TaskFrame::Inertial;
    if (t.frame == TaskFrame::A && !spec.goal_frame_A)
      goal["frame"].fail("controller '" + spec.name + "' takes inertial targets only");
  }
  tolerance = positiveOr(goal, "tolerance", kDefaultEndEffectorTolerance);
  return t;
}

/// Reads the keys @p spec declares from @p f (which may hold other keys too: the caller
/// checks the allowed set). Joint keys are 1-based numbers or names in the file and
/// 0-based in the result.
inline ControllerParams readControllerParams(const Field& f, const ControllerSpec& spec, const Model& m) {
  ControllerParams p;
  p.spec = &spec;
  for (const ParamSpec& ps : spec.params) {
    if (!f.has(ps.key)) continue;
    const Field v = f[ps.key];
    switch (ps.type) {
      case ParamType::Positive: p.numbers[ps.key] = v.positive(); break;
      case ParamType::NonNegative: p.numbers[ps.key] = v.nonNegative(); break;
      case ParamType::GainMatrix2:
        if (v.node().IsSequence()) {
          const Eigen::Vector2d d = v.vector(2);
          if ((d.array() <= 0).any()) v.fail("gains must be > 0");
          p.gains[ps.key] = d.asDiagonal();
        } else {
          p.gains[ps.key] = Eigen::Matrix2d::Identity() * v.positive();
        }
        break;
      case ParamType::Joint: p.joints[ps.key] = jointRef(v, m); break;
      case ParamType::JointList: {
        if (!v.node().IsSequence() || v.size() == 0) v.fail("expected a non-empty list of joints, got " + v.shown());
        std::vector<int>& js = p.joint_lists[ps.key];
        for (size_t i = 0; i < v.size(); ++i) {
          const int k = jointRef(v.at(i), m);
          if (std::find(js.begin(), js.end(), k) != js.end()) v.at(i).fail("joint listed twice");
          js.push_back(k);
        }
        break;
      }
      case ParamType::JointVector: p.vectors[ps.key] = v.vector(m.nj()); break;
    }
  }
  return p;
}

/// Fails at the key @p path ("goal.joints_deg") below @p f, or at the deepest part of it
/// that exists.
[[noreturn]] inline void failAtPath(const Field& f, const std::string& path, const std::string& what) {
  const size_t dot = path.find('.');
  const std::string k = path.substr(0, dot);
  if (k.empty() || !f.has(k)) f.fail(what);
  if (dot == std::string::npos) f[k].fail(what);
  failAtPath(f[k], path.substr(dot + 1), what);
}

/// Builds the controller, turning a factory's ParamError into a file:line error at the
/// key it names (relative to @p f).
inline BuiltController buildController(const Field& f, const ControllerSpec& spec, const ControllerParams& p,
                                       const Model& m) {
  try {
    return spec.make(p, m);
  } catch (const ParamError& e) {
    failAtPath(f, e.key, e.what());
  }
}

}  // namespace yamlio
}  // namespace rnsim
