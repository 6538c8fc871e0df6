// Controller `far_transpose`: transposed-FAR PTP, eq. (6), for both backends (a pose law
// when a spatial goal gives an orientation).
#include "target_law.hpp"

namespace rnsim::controllers_ {

namespace {

template <int D, typename AnyModel>
BuiltControllerTpl<D> make(const ControllerParams& p, const AnyModel& m) {
  FarTransposeLawTpl<D> law;
  law.K_v = p.gain<D>("kv");
  law.ramp_time = p.number("ramp_time");
  if (p.has("kw") && !p.target.has_orientation)
    throw ParamError("kw", "kw is the orientation gain of a goal with an orientation");
  return targetLaw(p, law, m.nj(), false, [&p](const auto& l, auto& pose) {
    pose.K_v.setZero();
    pose.K_v.template topLeftCorner<3, 3>() = l.K_v;
    pose.K_v.template bottomRightCorner<3, 3>() =
        p.has("kw") ? p.gain<3>("kw") : Eigen::Matrix3d(Eigen::Matrix3d::Identity() * l.K_v.diagonal().mean());
    pose.ramp_time = l.ramp_time;
  });
}

}  // namespace

ControllerSpec spec_far_transpose() {
  ControllerSpec c;
  c.name = FarTransposeLaw::kKind;
  c.summary = "Transposed-FAR PTP, eq. (6): dtheta = alpha(t) J_FAR^T K_v dx_e.";
  c.params = {
      {"kv", ParamType::Gain, 10.0, "m^-2 s^-1", "K_v (scalar, or the diagonal: [kx, ky] planar, [kx, ky, kz] spatial)"},
      {"kw", ParamType::Gain, std::numeric_limits<double>::quiet_NaN(), "s^-1",
       "orientation gain of a pose goal (scalar or [kx, ky, kz]; default: the mean of kv)", kSpatialOnly, "", true},
      {"ramp_time", ParamType::NonNegative, 0.0, "s", "quintic alpha ramp from 0 to 1 (0: none)"},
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
