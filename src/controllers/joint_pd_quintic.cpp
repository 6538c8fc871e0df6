// Controller `joint_pd_quintic`: eq. (11), optionally with the split joints of eq. (7),
// for both backends.
#include "joint_law.hpp"

namespace rnsim::controllers_ {

ControllerSpec spec_joint_pd_quintic() {
  ControllerSpec c;
  c.name = JointQuinticLaw::kKind;
  c.summary = "Joint PD on a quintic from the phase-start posture to the goal, eq. (11); with attitude_joints, "
              "those joints keep the base still by eq. (7).";
  c.params = jointParams(true);
  c.goal = GoalKind::Joints;
  c.make = makeJointLaw<JointQuinticLawTpl, 2, Model>;
  c.make_spatial = makeJointLaw<JointQuinticLawTpl, 3, spatial::Model>;
  return c;
}

}  // namespace rnsim::controllers_
