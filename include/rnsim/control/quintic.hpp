/// @file
/// Fifth-order interpolation (PAPER.md eq. 11, and the alpha(t) ramp of eq. 8).
#pragma once

#include <Eigen/Core>

namespace rnsim {

/// s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its first two derivatives w.r.t. tau,
/// clamped: s = 0 for tau <= 0, s = 1 for tau >= 1. s(0)=0, s(1)=1, s'=s''=0 at both ends.
template <typename Scalar>
void quinticBlend(const Scalar& tau, Scalar& s, Scalar& ds, Scalar& dds) {
  if (tau <= Scalar(0)) {
    s = Scalar(0); ds = Scalar(0); dds = Scalar(0);
  } else if (tau >= Scalar(1)) {
    s = Scalar(1); ds = Scalar(0); dds = Scalar(0);
  } else {
    const Scalar t2 = tau * tau, t3 = t2 * tau;
    s = t3 * (Scalar(10) - Scalar(15) * tau + Scalar(6) * t2);
    ds = t2 * (Scalar(30) - Scalar(60) * tau + Scalar(30) * t2);
    dds = tau * (Scalar(60) - Scalar(180) * tau + Scalar(120) * t2);
  }
}

/// The interpolation alpha(t) of eq. (8): a quintic ramp from 0 at t = 0 to 1 at
/// t = @p ramp_time, then 1. ramp_time <= 0 means no ramp (alpha = 1).
template <typename Scalar>
Scalar quinticRamp(const Scalar& t, double ramp_time) {
  if (ramp_time <= 0) return Scalar(1);
  Scalar s, ds, dds;
  quinticBlend(Scalar(t / Scalar(ramp_time)), s, ds, dds);
  return s;
}

/// Quintic interpolation from @p x0 to @p x1 over @p duration [s] at time @p t (Scalar, so
/// t may be a Dual): position p, velocity v and acceleration a, zero velocity and
/// acceleration at both ends; holds x1 after the end. Allocation-free.
template <typename S, typename D0, typename D1, typename DP, typename DV, typename DA>
void quinticTrajectory(const Eigen::MatrixBase<D0>& x0, const Eigen::MatrixBase<D1>& x1, double duration, const S& t,
                       const Eigen::MatrixBase<DP>& p_, const Eigen::MatrixBase<DV>& v_,
                       const Eigen::MatrixBase<DA>& a_) {
  auto& p = const_cast<Eigen::MatrixBase<DP>&>(p_);
  auto& v = const_cast<Eigen::MatrixBase<DV>&>(v_);
  auto& a = const_cast<Eigen::MatrixBase<DA>&>(a_);
  S s, ds, dds;
  quinticBlend(S(t / S(duration)), s, ds, dds);
  for (Eigen::Index i = 0; i < x0.size(); ++i) {
    const double d = static_cast<double>(x1(i) - x0(i));
    p(i) = S(static_cast<double>(x0(i))) + s * S(d);
    v(i) = ds * S(d / duration);
    a(i) = dds * S(d / (duration * duration));
  }
}

/// Quintic joint (or Cartesian) trajectory from @p x0 to @p x1 over @p duration [s].
struct Quintic {
  Eigen::VectorXd x0, x1;
  double duration = 1;

  Quintic() = default;
  Quintic(Eigen::VectorXd from, Eigen::VectorXd to, double T)
      : x0(std::move(from)), x1(std::move(to)), duration(T) {}

  /// Position, velocity and acceleration at time @p t (quinticTrajectory).
  template <typename S, typename DP, typename DV, typename DA>
  void evaluate(const S& t, const Eigen::MatrixBase<DP>& p, const Eigen::MatrixBase<DV>& v,
                const Eigen::MatrixBase<DA>& a) const {
    quinticTrajectory(x0, x1, duration, t, p, v, a);
  }
};

}  // namespace rnsim
