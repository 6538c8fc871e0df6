// Controller `rw_attitude`: the joint law of eq. (11) with the reaction wheel(s) holding
// the base attitude (the paper's Phase II), for both backends.
#include "joint_law.hpp"

namespace rnsim::controllers_ {

ControllerSpec spec_rw_attitude() {
  ControllerSpec c;
  c.name = RwAttitudeLaw::kKind;
  c.summary = "Joint PD on a quintic (every listed joint moves) while the reaction wheel(s) hold the base attitude "
              "(Phase II).";
  c.params = jointParams(false);
  c.goal = GoalKind::Joints;
  c.uses_wheel = true;
  c.make = makeJointLaw<RwAttitudeLawTpl, 2, Model>;
  c.make_spatial = makeJointLaw<RwAttitudeLawTpl, 3, spatial::Model>;
  return c;
}

}  // namespace rnsim::controllers_
