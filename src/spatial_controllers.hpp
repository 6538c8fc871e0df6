// Internal: the reactionless rate laws in spatial plans (src/spatial_plan.cpp): one
// function per controller, reading its keys from a phase mapping into a TorquePhase of kind
// Rate. The controllers are the registry's (control/registry.hpp: name, summary,
// defaults); their spatial keys differ where the dimension does: goals `ee: [x, y, z]`, a
// gain `kv` of 1 or 3 numbers, three `attitude_joints`.
#pragma once

#include <string>
#include <vector>

#include "rnsim/sim/spatial_simulator.hpp"
#include "yaml_field.hpp"

namespace rnsim::spatial {

/// The rate-law controllers a spatial plan takes.
const std::vector<std::string>& rateControllerNames();

/// The phase keys controller @p name takes besides the common ones.
std::vector<std::string> rateControllerKeys(const std::string& name);

/// Builds phase @p ph's rate law of controller @p name from the phase mapping @p f (the
/// caller has checked the keys) for model @p m, whose posture at the phase start is
/// @p theta_start if known (the plan's first phase: the attitude-joint block is checked
/// there), else empty. Fails on @p f's keys as the plan parser does.
void parseRatePhase(const yamlio::Field& f, const std::string& name, const Model& m, const Eigen::VectorXd& theta_start,
                    TorquePhase& ph);

}  // namespace rnsim::spatial
