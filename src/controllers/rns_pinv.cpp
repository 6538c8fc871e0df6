// Controller `rns_pinv`: reactionless resolved rates along a straight path, eq. (4), for
// both backends (a pose law, the orientation along a slerp, when a spatial goal gives one).
#include <cmath>

#include "target_law.hpp"

namespace rnsim::controllers_ {

namespace {

template <int D, typename AnyModel>
BuiltControllerTpl<D> make(const ControllerParams& p, const AnyModel& m) {
  RnsPinvLawTpl<D> law;
  law.gain = p.number("gain");
  law.path_time = p.has("path_time") ? p.number("path_time") : p.phase_duration;
  law.damping = p.number("damping");
  law.posture_gain = p.number("posture_gain");
  if (p.vectors.count("posture_deg")) {
    law.posture = p.vectors.at("posture_deg");
    for (int k = 0; k < m.nj(); ++k) law.posture(k) *= planUnitToSI(m, k);
  }
  return targetLaw(p, law, m.nj(), !(law.damping > 0), [](const auto& l, auto& pose) {
    pose.path_time = l.path_time;
    pose.gain = l.gain;
    pose.damping = l.damping;
    pose.posture = l.posture;
    pose.posture_gain = l.posture_gain;
  });
}

}  // namespace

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
  c.goal_orientation = true;
  c.ptp = true;
  c.make = make<2, Model>;
  c.make_spatial = make<3, spatial::Model>;
  return c;
}

}  // namespace rnsim::controllers_
