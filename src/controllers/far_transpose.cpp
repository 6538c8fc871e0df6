// Controller `far_transpose`: transposed-FAR PTP, eq. (6).
#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

ControllerSpec spec_far_transpose() {
  ControllerSpec c;
  c.name = FarTransposeLaw::kKind;
  c.summary = "Transposed-FAR PTP, eq. (6): dtheta = alpha(t) J_FAR^T K_v dx_e.";
  c.params = {
      {"kv", ParamType::GainMatrix2, 10.0, "m^-2 s^-1", "K_v (scalar, or the diagonal [kx, ky])"},
      {"ramp_time", ParamType::NonNegative, 0.0, "s", "quintic alpha ramp from 0 to 1 (0: none)"},
  };
  c.goal = GoalKind::EndEffector;
  c.goal_frame_A = true;
  c.transposed_ptp = true;
  c.ptp = true;
  c.make = [](const ControllerParams& p, const Model&) {
    FarTransposeLaw law;
    law.target = p.target;
    law.K_v = p.gain2("kv");
    law.ramp_time = p.number("ramp_time");
    return BuiltController{makeLaw(law), {}};
  };
  return c;
}

}  // namespace rnsim::controllers_
