// Controller `split_ptp`: split-joint PTP, eqs. (7)-(8), for both backends (one attitude
// joint planar, three spatial; a pose law when a spatial goal gives an orientation).
#include "attitude.hpp"
#include "target_law.hpp"

namespace rnsim::controllers_ {

namespace {

template <int D, typename AnyModel>
BuiltControllerTpl<D> make(const ControllerParams& p, const AnyModel& m) {
  SplitPtpLawTpl<D> law;
  law.K_p = p.number("kp");
  law.ramp_time = p.number("ramp_time");
  std::vector<std::string> notes;
  law.attitude_joints = attitudeJoints<D>(p, m, "attitude_joints", SplitPtpLawTpl<D>::firstJoints(), notes);
  BuiltControllerTpl<D> b = targetLaw(p, law, m.nj(), false, [](const auto& l, auto& pose) {
    pose.attitude_joints = l.attitude_joints;
    pose.K_p = l.K_p;
    pose.ramp_time = l.ramp_time;
  });
  b.notes.insert(b.notes.end(), notes.begin(), notes.end());
  return b;
}

}  // namespace

ControllerSpec spec_split_ptp() {
  ControllerSpec c;
  c.name = SplitPtpLaw::kKind;
  c.summary = "Split-joint PTP, eq. (8): the free joints follow alpha(t) K_p J^^T dx_e, the attitude joints keep "
              "the base still by eq. (7).";
  c.params = {
      {"kp", ParamType::Positive, 10.0, "m^-2 s^-1", "K_p of eq. (8)"},
      {"ramp_time", ParamType::NonNegative, 2.0, "s", "quintic alpha ramp from 0 to 1 (0: none)"},
      {"attitude_joints", ParamType::AttitudeJoints, std::numeric_limits<double>::quiet_NaN(), "",
       "joints that absorb the reaction (default: joint 1 planar, joints 1, 2, 3 spatial; auto: the "
       "best-conditioned at the start posture)",
       kBothBackends, "attitude_joint"},
  };
  c.goal = GoalKind::EndEffector;
  c.goal_frame_A = true;
  c.goal_orientation = true;
  c.transposed_ptp = true;
  c.ptp = true;
  c.make = make<2, Model>;
  c.make_spatial = make<3, spatial::Model>;
  return c;
}

}  // namespace rnsim::controllers_
