// Internal: the keys and factory shared by joint_pd_quintic.cpp and rw_attitude.cpp, for
// both backends (task dimension D).
#pragma once

#include <algorithm>
#include <limits>

#include "attitude.hpp"

namespace rnsim::controllers_ {

inline std::vector<ParamSpec> jointParams(bool attitude_joints) {
  std::vector<ParamSpec> p = {
      {"gain", ParamType::Positive, 3.0, "1/s", "K_ptheta of eq. (11)"},
      {"joints", ParamType::JointList, std::numeric_limits<double>::quiet_NaN(), "",
       attitude_joints ? "controlled joints (default: all, or all but the attitude joints); others hold"
                       : "controlled joints (default: all); others hold"},
  };
  if (attitude_joints)
    p.push_back({"attitude_joints", ParamType::AttitudeJoints, std::numeric_limits<double>::quiet_NaN(), "",
                 "joints that take the reactionless rates of eq. (7) (default: none)", kBothBackends,
                 "attitude_joint"});
  return p;
}

/// The joint law @p Law (JointQuinticLawTpl or RwAttitudeLawTpl) of task dimension D.
template <template <int> class Law, int D, typename AnyModel>
BuiltControllerTpl<D> makeJointLaw(const ControllerParams& p, const AnyModel& m) {
  Law<D> law;
  BuiltControllerTpl<D> b;
  law.gain = p.number("gain");
  if (p.has("attitude_joints"))
    law.attitude_joints = attitudeJoints<D>(p, m, "attitude_joints", law.attitude_joints, b.notes);
  const auto& a = law.attitude_joints;
  if (p.joint_lists.count("joints")) law.joints = p.joint_lists.at("joints");
  for (const int k : law.joints)
    if (std::find(a.begin(), a.end(), k) != a.end())
      throw ParamError("attitude_joints", "an attitude joint cannot also be in 'joints'");
  if (law.joints.empty())
    for (int k = 0; k < m.nj(); ++k)
      if (std::find(a.begin(), a.end(), k) == a.end()) law.joints.push_back(k);
  law.goal = p.goalJointsSI(law.joints, m);
  law.duration = p.phase_duration;
  b.joint_goal = Eigen::VectorXd::Constant(m.nj(), std::numeric_limits<double>::quiet_NaN());
  for (size_t i = 0; i < law.joints.size(); ++i) b.joint_goal(law.joints[i]) = law.goal(static_cast<Eigen::Index>(i));
  b.law = makeLaw(law);
  return b;
}

}  // namespace rnsim::controllers_
