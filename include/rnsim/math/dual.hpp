/// @file
/// A forward-mode dual number a + b eps (eps^2 = 0) usable as an Eigen scalar.
///
/// rnsim evaluates its Scalar-templated controllers with Dual<double> to get the
/// exact time derivative of a command along the motion (CONVENTIONS.md, "joint
/// servo"): seed each position's derivative with its velocity and d(t)/dt = 1, then
/// the derivative part of the result is d/dt of the command. No finite differences.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <ostream>

namespace rnsim {

/// Dual number: value v and derivative d along one direction.
template <typename T>
struct Dual {
  T v{0};  ///< value
  T d{0};  ///< directional derivative

  constexpr Dual() = default;
  constexpr Dual(T value) : v(value), d(0) {}  // NOLINT: implicit by design (Scalar(1.0))
  constexpr Dual(T value, T deriv) : v(value), d(deriv) {}
  /// Conversion from any arithmetic type (Eigen writes Scalar(0), Scalar(1), ...).
  template <typename U, typename = std::enable_if_t<std::is_arithmetic<U>::value>>
  constexpr Dual(U value) : v(static_cast<T>(value)), d(0) {}  // NOLINT

  Dual& operator+=(const Dual& o) { v += o.v; d += o.d; return *this; }
  Dual& operator-=(const Dual& o) { v -= o.v; d -= o.d; return *this; }
  Dual& operator*=(const Dual& o) { d = d * o.v + v * o.d; v *= o.v; return *this; }
  Dual& operator/=(const Dual& o) {
    d = (d * o.v - v * o.d) / (o.v * o.v);
    v /= o.v;
    return *this;
  }
};

template <typename T> inline Dual<T> operator-(const Dual<T>& a) { return {-a.v, -a.d}; }
template <typename T> inline Dual<T> operator+(const Dual<T>& a) { return a; }
template <typename T> inline Dual<T> operator+(Dual<T> a, const Dual<T>& b) { return a += b; }
template <typename T> inline Dual<T> operator-(Dual<T> a, const Dual<T>& b) { return a -= b; }
template <typename T> inline Dual<T> operator*(Dual<T> a, const Dual<T>& b) { return a *= b; }
template <typename T> inline Dual<T> operator/(Dual<T> a, const Dual<T>& b) { return a /= b; }
template <typename T> inline Dual<T> operator+(Dual<T> a, T b) { a.v += b; return a; }
template <typename T> inline Dual<T> operator+(T b, Dual<T> a) { a.v += b; return a; }
template <typename T> inline Dual<T> operator-(Dual<T> a, T b) { a.v -= b; return a; }
template <typename T> inline Dual<T> operator-(T b, const Dual<T>& a) { return {b - a.v, -a.d}; }
template <typename T> inline Dual<T> operator*(Dual<T> a, T b) { return {a.v * b, a.d * b}; }
template <typename T> inline Dual<T> operator*(T b, Dual<T> a) { return {a.v * b, a.d * b}; }
template <typename T> inline Dual<T> operator/(Dual<T> a, T b) { return {a.v / b, a.d / b}; }
template <typename T> inline Dual<T> operator/(T b, const Dual<T>& a) {
  return {b / a.v, -b * a.d / (a.v * a.v)};
}

// Comparisons look at the value only (branches follow the primal computation).
template <typename T> inline bool operator<(const Dual<T>& a, const Dual<T>& b) { return a.v < b.v; }
template <typename T> inline bool operator>(const Dual<T>& a, const Dual<T>& b) { return a.v > b.v; }
template <typename T> inline bool operator<=(const Dual<T>& a, const Dual<T>& b) { return a.v <= b.v; }
template <typename T> inline bool operator>=(const Dual<T>& a, const Dual<T>& b) { return a.v >= b.v; }
template <typename T> inline bool operator==(const Dual<T>& a, const Dual<T>& b) { return a.v == b.v; }
template <typename T> inline bool operator!=(const Dual<T>& a, const Dual<T>& b) { return a.v != b.v; }

template <typename T> inline Dual<T> sin(const Dual<T>& a) { using std::cos; using std::sin; return {sin(a.v), cos(a.v) * a.d}; }
template <typename T> inline Dual<T> cos(const Dual<T>& a) { using std::cos; using std::sin; return {cos(a.v), -sin(a.v) * a.d}; }
template <typename T> inline Dual<T> sqrt(const Dual<T>& a) {
  using std::sqrt;
  const T s = sqrt(a.v);
  return {s, s > T(0) ? a.d / (T(2) * s) : T(0)};
}
template <typename T> inline Dual<T> abs(const Dual<T>& a) { return a.v < T(0) ? -a : a; }
template <typename T> inline Dual<T> atan2(const Dual<T>& y, const Dual<T>& x) {
  using std::atan2;
  const T r2 = x.v * x.v + y.v * y.v;
  return {atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / r2};
}
template <typename T> inline bool isfinite(const Dual<T>& a) { using std::isfinite; return isfinite(a.v) && isfinite(a.d); }
template <typename T> inline Dual<T> abs2(const Dual<T>& a) { return a * a; }

/// The value part of a Scalar (identity for plain arithmetic types).
template <typename T> inline T value(const Dual<T>& a) { return a.v; }
inline double value(double a) { return a; }
inline float value(float a) { return a; }
inline long double value(long double a) { return a; }

template <typename T> std::ostream& operator<<(std::ostream& os, const Dual<T>& a) {
  return os << a.v << "+" << a.d << "eps";
}

}  // namespace rnsim

namespace Eigen {
template <typename T>
struct NumTraits<rnsim::Dual<T>> : NumTraits<T> {
  using Real = rnsim::Dual<T>;
  using NonInteger = rnsim::Dual<T>;
  using Nested = rnsim::Dual<T>;
  using Literal = rnsim::Dual<T>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1,
         ReadCost = 2, AddCost = 2, MulCost = 3 };
  static inline Real epsilon() { return Real(NumTraits<T>::epsilon()); }
  static inline Real dummy_precision() { return Real(NumTraits<T>::dummy_precision()); }
  static inline Real highest() { return Real(NumTraits<T>::highest()); }
  static inline Real lowest() { return Real(NumTraits<T>::lowest()); }
  static inline int digits10() { return NumTraits<T>::digits10(); }
};
template <typename T, typename BinaryOp>
struct ScalarBinaryOpTraits<rnsim::Dual<T>, T, BinaryOp> { using ReturnType = rnsim::Dual<T>; };
template <typename T, typename BinaryOp>
struct ScalarBinaryOpTraits<T, rnsim::Dual<T>, BinaryOp> { using ReturnType = rnsim::Dual<T>; };
}  // namespace Eigen
