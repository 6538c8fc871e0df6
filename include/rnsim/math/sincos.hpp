/// @file
/// An inline sine and cosine of one angle for the fixed-size kernels (serial_chain.hpp).
///
/// libm's sin and cos are calls the compiler cannot overlap or inline; four of them were
/// 28 ns of the paper robot's 145 ns articulated-body evaluation. detail::sinCos reduces
/// the angle by Cody and Waite's three-part pi/2 (exact for |x| <= 1e5) and evaluates
/// fdlibm's minimax polynomials on [-pi/4, pi/4] (k_sin.c, k_cos.c; Sun Microsystems,
/// freely usable with their notice), all inline. Its results are within 2 ulp of glibc's
/// (tests/unit/planar/test_serial_chain.cpp checks 10^6 angles). Angles beyond 1e5 rad,
/// infinities and NaN go to std::sin and std::cos. Other scalars (float, Dual) always use
/// std::sin and std::cos.
#pragma once
#include <cmath>

namespace rnsim {
namespace detail {

/// s = sin(x), c = cos(x) by std::sin and std::cos (float, Dual, ...).
template <typename Scalar>
inline void sinCos(const Scalar& x, Scalar& s, Scalar& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

/// s = sin(x), c = cos(x) for a double, inline (see the file comment).
inline void sinCos(double x, double& s, double& c) {
  if (!(std::fabs(x) <= 1e5)) {  // also NaN and infinities
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // x = n pi/2 + r, |r| <= pi/4: n by rounding to nearest (the 1.5 * 2^52 shift)
  constexpr double kInvPio2 = 6.36619772367581382433e-01;
  constexpr double kShift = 6755399441055744.0;
  constexpr double kPio2a = 1.57079632673412561417e+00;   // first 33 bits of pi/2
  constexpr double kPio2b = 6.07710050630396597660e-11;   // next 33 bits
  constexpr double kPio2c = 2.02226624879595063154e-21;   // the rest
  const double fn = (x * kInvPio2 + kShift) - kShift;
  const double r = ((x - fn * kPio2a) - fn * kPio2b) - fn * kPio2c;
  const double z = r * r;
  // fdlibm __kernel_sin and __kernel_cos (no tail term: r is one double)
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double sr = r + (z * r) * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
  const double cr = 1.0 - 0.5 * z + (z * z) * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  switch (static_cast<int>(fn) & 3) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

}  // namespace detail
}  // namespace rnsim
