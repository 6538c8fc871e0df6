// Controller `rns_pinv_sr`: eq. (4) with singularity-robust damping (Nakamura & Hanafusa,
// "Inverse kinematic solutions with singularity robustness for robot manipulator
// control", ASME J. Dyn. Syst. Meas. Control 108(3), 1986), for both backends: the
// end-effector follows eq. (4)'s straight line, dtheta = J_FAR^T (J_FAR J_FAR^T +
// lambda^2 I)^-1 v, with the damping lambda = lambda_max (1 - w / w_0)^2 where the FAR
// manipulability w = sqrt(det(J_FAR J_FAR^T)) is below w_0, and 0 elsewhere.
//
// Away from singularities (w >= w_0) it is rns_pinv exactly; near them the damping grows
// smoothly (lambda and its derivative vanish at w = w_0, so the servo's feed-forward stays
// continuous) and the rates stay bounded where eq. (4) without damping is refused as
// singular, at the cost of a transient path error there; rns_pinv's constant `damping`
// costs that accuracy everywhere instead. Reactionless as eq. (4): the rates lie in the
// range of J_FAR^T = P_RNS J^T, the reaction null space. Position goals only (no pose law).
//
// The whole controller is this file: the law, its registry entry for both backends, and
// its factory; its test is python/tests/test_rns_pinv_sr.py.
#include <cmath>
#include <limits>

#include "rnsim/control/registry.hpp"

namespace rnsim::controllers_ {

namespace {

/// Eq. (4)'s path (RnsPinvLawTpl: begin, pathVelocity) with singularity-robust damping.
template <int D>
struct RnsPinvSrLawTpl : RnsPinvLawTpl<D> {
  static constexpr const char* kKind = "rns_pinv_sr";
  double damping_max = 0.05;        ///< lambda_max [m]
  double manipulability_min = 0.01;  ///< w_0 [m^D]: damping below it

  /// lambda(w) = lambda_max (1 - w / w_0)^2 for w < w_0, else 0 [m].
  template <typename Scalar>
  Scalar damping(const Eigen::Matrix<Scalar, D, Eigen::Dynamic>& J) const {
    using std::sqrt;
    const Eigen::Matrix<Scalar, D, D> JJt = J * J.transpose();
    const Scalar det = JJt.determinant();
    const Scalar w = value(det) > 0 ? Scalar(sqrt(det)) : Scalar(0);
    if (!(value(w) < manipulability_min)) return Scalar(0);
    const Scalar r = Scalar(1) - w / Scalar(manipulability_min);
    return Scalar(damping_max) * r * r;
  }
  template <typename Scalar>
  void rates(const TaskTermsTpl<Scalar, D>& terms, const PhaseState& start, const Scalar& t,
             TaskWorkspaceTpl<Scalar, D>& ws, Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& dtheta) const {
    const int n = terms.nj();
    if (start.size() != D + n) throw ControlError("rns_pinv_sr law evaluated without the phase state begin() returns");
    const auto& J = farTaskJacobian(terms, ws);
    dtheta.resize(n);
    rnsPinvRates(J, this->pathVelocity(terms, start, t), damping<Scalar>(J), dtheta);
  }
};

template <int D, typename AnyModel>
BuiltControllerTpl<D> make(const ControllerParams& p, const AnyModel&) {
  RnsPinvSrLawTpl<D> law;
  law.target = p.target.template as<D>();
  law.gain = p.number("gain");
  law.path_time = p.has("path_time") ? p.number("path_time") : p.phase_duration;
  law.damping_max = p.number("damping_max");
  law.manipulability_min = p.number("manipulability_min");
  BuiltControllerTpl<D> b;
  b.law = makeLaw(law);
  return b;
}

}  // namespace

ControllerSpec spec_rns_pinv_sr() {
  ControllerSpec c;
  c.name = RnsPinvSrLawTpl<2>::kKind;
  c.summary = "Eq. (4) with singularity-robust damping (Nakamura & Hanafusa 1986): the straight line of rns_pinv, "
              "dtheta = J_FAR^T (J_FAR J_FAR^T + lambda^2 I)^-1 v with lambda = damping_max (1 - w/w_0)^2 below the "
              "FAR manipulability w_0, else 0.";
  c.params = {
      {"gain", ParamType::NonNegative, 5.0, "1/s", "position feedback along the path"},
      {"path_time", ParamType::Positive, std::numeric_limits<double>::quiet_NaN(), "s",
       "time to traverse the path (default: the phase duration)"},
      {"damping_max", ParamType::Positive, 0.05, "m", "lambda_max: the damping at a singularity (w = 0)"},
      {"manipulability_min", ParamType::Positive, 0.01, "m^D",
       "w_0: sqrt(det(J_FAR J_FAR^T)) below which the damping acts (D = 2 planar, 3 spatial)"},
  };
  c.goal = GoalKind::EndEffector;  // a singular start is allowed (not ptp): the damping handles it
  c.make = make<2, Model>;
  c.make_spatial = make<3, spatial::Model>;
  return c;
}

}  // namespace rnsim::controllers_
