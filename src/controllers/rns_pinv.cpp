// Controller `rns_pinv`: reactionless resolved rates along a straight path, eq. (4).
#include <cmath>

#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

ControllerSpec spec_rns_pinv() {
  ControllerSpec c;
  c.name = RnsPinvLaw::kKind;
  c.summary = "Reactionless resolved rates, eq. (4): the end-effector follows a straight line (quintic timing) "
              "with dtheta = pinv(J_FAR) v.";
  c.params = {
      {"gain", ParamType::NonNegative, 5.0, "1/s", "position feedback along the path"},
      {"path_time", ParamType::Positive, std::numeric_limits<double>::quiet_NaN(), "s",
       "time to traverse the path (default: the phase duration)"},
      {"damping", ParamType::NonNegative, 0.0, "m", "damped least-squares lambda (0: plain pseudo-inverse)"},
      {"posture_gain", ParamType::NonNegative, 0.0, "1/s",
       "secondary task: drive the joints towards posture_deg in the RNS part the path leaves free (0: off)"},
      {"posture_deg", ParamType::JointVector, std::numeric_limits<double>::quiet_NaN(), "deg or m",
       "the secondary task's posture, one value per joint (default: the phase-start posture)"},
  };
  c.goal = GoalKind::EndEffector;
  c.ptp = true;
  c.make = [](const ControllerParams& p, const Model& m) {
    RnsPinvLaw law;
    law.target = p.target;
    law.gain = p.number("gain");
    law.path_time = p.has("path_time") ? p.number("path_time") : p.phase_duration;
    law.damping = p.number("damping");
    law.posture_gain = p.number("posture_gain");
    if (p.vectors.count("posture_deg")) {
      law.posture = p.vectors.at("posture_deg");
      for (int k = 0; k < m.nj(); ++k) law.posture(k) *= planUnitToSI(m, k);
    }
    return BuiltController{makeLaw(law), {}};
  };
  return c;
}

}  // namespace rnsim::controllers_
