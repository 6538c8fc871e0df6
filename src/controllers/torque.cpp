// Controller `torque`: open-loop joint torques (dynamic mode only).
#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

ControllerSpec spec_torque() {
  ControllerSpec c;
  c.name = "torque";
  c.summary = "Open-loop constant joint torques on eq. (1); no joint-rate law.";
  c.params = {{"torques", ParamType::JointVector, std::numeric_limits<double>::quiet_NaN(), "N m or N",
               "one torque (revolute) or force (prismatic) per joint (required)"}};
  c.needs_dynamic = true;
  c.open_loop_torque = true;
  c.make = [](const ControllerParams& p, const Model&) -> BuiltController {
    if (!p.vectors.count("torques")) throw ParamError("torques", "missing required key 'torques'");
    return {};
  };
  return c;
}

}  // namespace rnsim::controllers_
