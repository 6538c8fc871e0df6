// Controller `joint_pd`: joint PD on a quintic reference, tau = kp (ref - theta) +
// kd (ref_dot - theta_dot) (dynamic mode only). Spatial only: the planar simulator has
// no torque-driven PD phase (joint_pd_quintic is its rate-level PD).
#include <limits>

#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

namespace {

BuiltControllerTpl<3> make(const ControllerParams& p, const spatial::Model& m) {
  std::vector<int> all(static_cast<size_t>(m.nj()));
  for (int k = 0; k < m.nj(); ++k) all[static_cast<size_t>(k)] = k;
  if (p.goal_joints.size() != m.nj())
    throw ParamError("goal.joints_deg", "expected " + std::to_string(m.nj()) + " values (one per joint: joint_pd drives "
                                        "them all), got " + std::to_string(p.goal_joints.size()));
  BuiltControllerTpl<3> b;
  b.joint_goal = p.goalJointsSI(all, m);
  b.kp = p.jointGains("kp", m.nj());
  b.kd = p.jointGains("kd", m.nj());
  b.ramp_time = p.number("ramp_time");
  return b;
}

}  // namespace

ControllerSpec spec_joint_pd() {
  ControllerSpec c;
  c.name = "joint_pd";
  c.summary = "Joint PD on a quintic reference from the phase-start posture: tau = kp (ref - theta) + "
              "kd (ref_dot - theta_dot); every joint.";
  c.params = {
      {"kp", ParamType::JointGains, std::numeric_limits<double>::quiet_NaN(), "N m/rad or N/m",
       "stiffness, one for all joints or one per joint (required)"},
      {"kd", ParamType::JointGains, std::numeric_limits<double>::quiet_NaN(), "N m s/rad or N s/m",
       "damping, one for all joints or one per joint (required)"},
      {"ramp_time", ParamType::NonNegative, 0.0, "s", "quintic reference from the phase-start posture (0: a step)"},
  };
  c.goal = GoalKind::Joints;
  c.drive = Drive::JointPd;
  c.make_spatial = make;
  return c;
}

}  // namespace rnsim::controllers_
