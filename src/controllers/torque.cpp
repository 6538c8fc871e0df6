// Controller `torque`: open-loop joint torques (dynamic mode only), for both backends.
#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

namespace {

template <int D, typename AnyModel>
BuiltControllerTpl<D> make(const ControllerParams& p, const AnyModel&) {
  if (!p.vectors.count("torques")) throw ParamError("torques", "missing required key 'torques'");
  BuiltControllerTpl<D> b;
  b.torque = p.vectors.at("torques");
  return b;
}

}  // namespace

ControllerSpec spec_torque() {
  ControllerSpec c;
  c.name = "torque";
  c.summary = "Open-loop constant joint torques on the equations of motion; no joint-rate law.";
  c.params = {{"torques", ParamType::JointVector, std::numeric_limits<double>::quiet_NaN(), "N m or N",
               "one torque (revolute) or force (prismatic) per joint (required)"}};
  c.drive = Drive::OpenLoopTorque;
  c.make = make<2, Model>;
  c.make_spatial = make<3, spatial::Model>;
  return c;
}

}  // namespace rnsim::controllers_
