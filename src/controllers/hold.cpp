// Controller `hold`: the arm holds its posture (zero joint rates), for both backends.
#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

namespace {

template <int D, typename AnyModel>
BuiltControllerTpl<D> make(const ControllerParams&, const AnyModel&) {
  BuiltControllerTpl<D> b;
  b.law = makeLaw(HoldLawTpl<D>{});
  return b;
}

}  // namespace

ControllerSpec spec_hold() {
  ControllerSpec c;
  c.name = HoldLaw::kKind;
  c.summary = "Zero joint rates: the arm holds its posture.";
  c.make = make<2, Model>;
  c.make_spatial = make<3, spatial::Model>;
  return c;
}

}  // namespace rnsim::controllers_
