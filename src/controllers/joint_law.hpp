// Internal: the keys and factory shared by joint_pd_quintic.cpp and rw_attitude.cpp.
#pragma once

#include <algorithm>
#include <limits>

#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {


inline std::vector<ParamSpec> jointParams(bool attitude_joint) {
  std::vector<ParamSpec> p = {
      {"gain", ParamType::Positive, 3.0, "1/s", "K_ptheta of eq. (11)"},
      {"joints", ParamType::JointList, std::numeric_limits<double>::quiet_NaN(), "",
       attitude_joint ? "controlled joints (default: all, or all but attitude_joint); others hold"
                      : "controlled joints (default: all); others hold"},
  };
  if (attitude_joint)
    p.push_back({"attitude_joint", ParamType::Joint, std::numeric_limits<double>::quiet_NaN(), "",
                 "joint that takes the reactionless rate of eq. (7) (default: none)"});
  return p;
}

template <typename Law>
BuiltController makeJointLaw(const ControllerParams& p, const Model& m) {
  Law law;
  law.gain = p.number("gain");
  const int attitude = p.joint("attitude_joint", -1);
  law.attitude_joints = {attitude};
  if (p.joint_lists.count("joints")) law.joints = p.joint_lists.at("joints");
  if (attitude >= 0 && std::find(law.joints.begin(), law.joints.end(), attitude) != law.joints.end())
    throw ParamError("attitude_joint", "the attitude joint cannot also be in 'joints'");
  if (law.joints.empty())
    for (int k = 0; k < m.nj(); ++k)
      if (k != attitude) law.joints.push_back(k);
  law.goal = p.goalJointsSI(law.joints, m);
  law.duration = p.phase_duration;
  BuiltController b{nullptr, Eigen::VectorXd::Constant(m.nj(), std::numeric_limits<double>::quiet_NaN())};
  for (size_t i = 0; i < law.joints.size(); ++i) b.joint_goal(law.joints[i]) = law.goal(static_cast<Eigen::Index>(i));
  b.law = makeLaw(law);
  return b;
}


}  // namespace rnsim::controllers_
