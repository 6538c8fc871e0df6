// Controller `split_ptp`: split-joint PTP, eqs. (7)-(8).
#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

ControllerSpec spec_split_ptp() {
  ControllerSpec c;
  c.name = SplitPtpLaw::kKind;
  c.summary = "Split-joint PTP, eq. (8): the free joints follow alpha(t) K_p J^^T dx_e, the attitude joint keeps "
              "the base still by eq. (7).";
  c.params = {
      {"kp", ParamType::Positive, 10.0, "m^-2 s^-1", "K_p of eq. (8)"},
      {"ramp_time", ParamType::NonNegative, 2.0, "s", "quintic alpha ramp from 0 to 1 (0: none)"},
      {"attitude_joint", ParamType::Joint, 1.0, "", "joint that absorbs the reaction (default: joint 1)"},
  };
  c.goal = GoalKind::EndEffector;
  c.goal_frame_A = true;
  c.transposed_ptp = true;
  c.ptp = true;
  c.make = [](const ControllerParams& p, const Model&) {
    SplitPtpLaw law;
    law.target = p.target;
    law.K_p = p.number("kp");
    law.ramp_time = p.number("ramp_time");
    law.attitude_joints = {p.joint("attitude_joint", 0)};
    return BuiltController{makeLaw(law), {}};
  };
  return c;
}

}  // namespace rnsim::controllers_
