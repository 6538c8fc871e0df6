// Internal (src/ only): the input keys the plan and sweep parsers share: the `model`
// mapping's URDF (its path, loading it with errors at the key), the `integrator`
// mapping, and the plans' `joint_limits` and `constraints` (both backends). The YAML access itself is io/yaml_field.hpp.
#pragma once

#include <filesystem>
#include <string>

#include "io/yaml_field.hpp"
#include "rnsim/io/urdf.hpp"
#include "rnsim/planar/model.hpp"
#include "rnsim/sim/integrator.hpp"
#include "rnsim/sim/report.hpp"

namespace rnsim {
namespace yamlio {

/// The URDF path of a `model` mapping (relative to the directory of @p source_path),
/// checked to be an existing regular file (PlanError at model.urdf otherwise).
inline std::string resolveUrdfPath(const Field& mf, const std::string& source_path) {
  std::filesystem::path urdf = mf["urdf"].text();
  if (urdf.is_relative()) urdf = std::filesystem::path(source_path).parent_path() / urdf;
  const std::string out = urdf.lexically_normal().string();
  std::error_code ec;
  const auto st = std::filesystem::status(urdf, ec);  // no exception for an over-long name
  if (ec && ec != std::errc::no_such_file_or_directory) mf["urdf"].fail("URDF file '" + out + "': " + ec.message());
  if (!std::filesystem::exists(st)) mf["urdf"].fail("URDF file '" + out + "' does not exist");
  if (!std::filesystem::is_regular_file(st)) mf["urdf"].fail("URDF file '" + out + "' is not a regular file");
  return out;
}

/// Runs @p load (a URDF loader), turning its ModelError into a PlanError at model.urdf (or
/// at model.end_effector.link when the message is about the end-effector link).
template <typename Load>
auto loadModelAt(const Field& mf, Load&& load) -> decltype(load()) {
  try {
    return load();
  } catch (const ModelError& e) {
    const std::string what = e.what();
    if (what.find("end-effector link") != std::string::npos && mf.has("end_effector")) mf["end_effector"]["link"].fail(what);
    mf["urdf"].fail(what);
  }
}

/// `model.end_effector: {link, offset}` into @p uo, the planar or the spatial UrdfOptions
/// (the offset has the coordinates of its own type: 2 or 3).
template <typename Options>
void readEndEffector(const Field& mf, Options& uo) {
  if (!mf.has("end_effector")) return;
  const Field ee = mf["end_effector"];
  ee.allowOnly({"link", "offset"});
  uo.end_effector_link = ee["link"].text();
  if (ee.has("offset")) uo.end_effector_offset = ee["offset"].vector(static_cast<int>(uo.end_effector_offset.size()));
}

/// The `model` mapping {urdf, backend, end_effector: {link, offset}} of a planar plan or
/// sweep: loads the URDF. Sets @p urdf_out to its path.
inline Model parseModel(const Field& mf, const std::string& source_path, std::string& urdf_out) {
  mf.allowOnly({"urdf", "backend", "end_effector", "wheels"});
  if (mf.has("backend") && mf["backend"].choice({"auto", "planar", "spatial"}) == "spatial")
    mf["backend"].fail("this input is read by the planar backend; spatial robots run plans only (docs/spatial.md)");
  if (mf.has("wheels")) mf["wheels"].fail("reaction-wheel arrays are for spatial robots (model.backend: spatial)");
  urdf_out = resolveUrdfPath(mf, source_path);
  UrdfOptions uo;
  readEndEffector(mf, uo);
  return loadModelAt(mf, [&] { return loadUrdf(urdf_out, uo); });
}

/// The `integrator` mapping {method, nonlinear_solver, rtol, atol, max_step, max_num_steps} into @p o
/// (keys not given keep o's values).
inline void parseIntegrator(const Field& s, IntegratorOptions& o) {
  s.allowOnly({"method", "nonlinear_solver", "rtol", "atol", "max_step", "max_num_steps"});
  if (s.has("method")) o.method = s["method"].choice({"adams", "bdf"}) == "adams" ? Method::Adams : Method::Bdf;
  if (s.has("nonlinear_solver"))
    o.nonlinear_solver = s["nonlinear_solver"].choice({"newton", "fixed_point"}) == "newton" ? NonlinearSolver::Newton
                                                                                           : NonlinearSolver::FixedPoint;
  o.rtol = positiveOr(s, "rtol", o.rtol);
  if (s.has("rtol") && o.rtol >= 1) s["rtol"].fail("must be < 1, got " + s["rtol"].shown());
  o.atol = positiveOr(s, "atol", o.atol);
  o.max_step = nonNegativeOr(s, "max_step", o.max_step);
  if (s.has("max_num_steps")) o.max_num_steps = s["max_num_steps"].wholeNumber(1, 1000000000L);
}

/// `joint_limits: {JOINT: {position_deg: [lo, hi], velocity_deg_s: v, effort: e}}` into
/// @p m (either backend's Model): overrides of the URDF's <limit> per joint (name or
/// number); *_deg keys are metres for prismatic joints, effort is N m or N. `.inf`
/// removes a limit.
template <typename AnyModel>
void parseJointLimits(const Field& f, AnyModel& m) {
  f.requireUniqueKeys();
  for (auto it = f.node().begin(); it != f.node().end(); ++it) {
    const Field key(f.file(), it->first, f.key() + "." + it->first.Scalar(), it->first.Mark());
    const int k = jointRef(key, m);
    const Field lim = f[it->first.Scalar()];
    lim.allowOnly({"position_deg", "velocity_deg_s", "effort"});
    JointLimits& l = m.bodies[m.dof_body[k]].limits;
    const double sc = planUnitToSI(m, k);
    if (lim.has("position_deg")) {
      const Field pf = lim["position_deg"];
      if (!pf.node().IsSequence() || pf.size() != 2) pf.fail("expected [lower, upper], got " + pf.shown());
      l.lower = pf.at(0).numberOrInfinity() * sc;
      l.upper = pf.at(1).numberOrInfinity() * sc;
      if (!(l.lower <= l.upper)) pf.fail("lower must be <= upper");
    }
    if (lim.has("velocity_deg_s")) l.velocity = lim["velocity_deg_s"].positiveOrInfinity() * sc;
    if (lim.has("effort")) l.effort = lim["effort"].positiveOrInfinity();
  }
}

/// `constraints: {max_attitude_error_deg, max_wheel_torque}` (a plan's or a phase's) into
/// @p c, on top of what it holds.
inline void parseConstraints(const Field& f, TaskConstraints& c) {
  f.allowOnly({"max_attitude_error_deg", "max_wheel_torque"});
  c.max_attitude_deg = positiveOr(f, "max_attitude_error_deg", c.max_attitude_deg);
  c.max_wheel_torque = positiveOr(f, "max_wheel_torque", c.max_wheel_torque);
}

}  // namespace yamlio
}  // namespace rnsim
