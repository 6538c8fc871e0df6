// Controller `hold`: the arm holds its posture (zero joint rates).
#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

ControllerSpec spec_hold() {
  ControllerSpec c;
  c.name = HoldLaw::kKind;
  c.summary = "Zero joint rates: the arm holds its posture.";
  c.make = [](const ControllerParams&, const Model&) { return BuiltController{makeLaw(HoldLaw{}), {}}; };
  return c;
}

}  // namespace rnsim::controllers_
