// Internal (src/ only): the `model` mapping of spatial plans and sweeps, and which backend
// reads an input (src/spatial/plan.cpp).
#pragma once

#include <string>

#include "rnsim/backend.hpp"
#include "rnsim/spatial/model.hpp"
#include "io/yaml_field.hpp"

namespace rnsim::spatial {

/// The `model` mapping {urdf, backend, end_effector: {link, offset}, wheels} of a spatial
/// plan or sweep read from @p source_path: the robot with its wheels. Sets @p urdf_out and
/// @p wheels_out (the wheel sidecar file, empty if none).
Model parseSpatialModel(const yamlio::Field& mf, const std::string& source_path, std::string& urdf_out,
                        std::string& wheels_out);

}  // namespace rnsim::spatial

namespace rnsim {
/// The backend that reads an input whose `model` mapping is @p mf (model.backend, else
/// whether the URDF is planar).
Backend modelBackend(const yamlio::Field& mf, const std::string& source_path);
}  // namespace rnsim
