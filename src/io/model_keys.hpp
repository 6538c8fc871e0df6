// Internal (src/ only): the input keys the plan and sweep parsers share: the `model`
// mapping's URDF (its path, loading it with errors at the key) and the `integrator`
// mapping. The YAML access itself is io/yaml_field.hpp.
#pragma once

#include <filesystem>
#include <string>

#include "io/yaml_field.hpp"
#include "rnsim/io/urdf.hpp"
#include "rnsim/planar/model.hpp"
#include "rnsim/sim/integrator.hpp"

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

}  // namespace yamlio
}  // namespace rnsim
