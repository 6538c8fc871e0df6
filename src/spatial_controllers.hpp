// Internal: the reactionless rate laws in spatial plans (src/spatial_plan.cpp): one
// function per controller, reading its keys from a phase mapping into a TorquePhase of kind
// Rate. The controllers are the registry's (control/registry.hpp: name, summary,
// defaults); their spatial keys differ where the dimension does: goals `ee: [x, y, z]`, a
// gain `kv` of 1 or 3 numbers, three `attitude_joints`.
#pragma once

#include <string>
#include <vector>

#include "rnsim/io/spatial_plan.hpp"
#include "rnsim/sim/spatial_simulator.hpp"
#include "rnsim/sim/spatial_sweep.hpp"
#include "yaml_field.hpp"

namespace rnsim::spatial {

/// The rate-law controllers a spatial plan takes.
const std::vector<std::string>& rateControllerNames();

/// The phase keys controller @p name takes besides the common ones.
std::vector<std::string> rateControllerKeys(const std::string& name);

/// Builds phase @p ph's rate law of controller @p name from the phase mapping @p f (the
/// caller has checked the keys) for model @p m, whose posture at the phase start is
/// @p theta_start if known (the plan's first phase: the attitude-joint block is checked
/// there; `attitude_joints: auto` is resolved there, and @p notes says which joints it
/// chose), else empty. Fails on @p f's keys as the plan parser does.
void parseRatePhase(const yamlio::Field& f, const std::string& name, const Model& m, const Eigen::VectorXd& theta_start,
                    TorquePhase& ph, std::vector<std::string>& notes);

/// The controllers a spatial sweep takes: those whose goal may be a point of frame {A}.
const std::vector<std::string>& sweepControllerNames();

/// A sweep's law entry {controller, keys...} (mapping @p f, the keys checked here) for
/// model @p m: the controller's keys but its goal, which each case sets
/// (`attitude_joints: auto`: each case's best-conditioned block at its start).
SweepLaw parseSweepLaw(const yamlio::Field& f, const std::string& name, const Model& m);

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
