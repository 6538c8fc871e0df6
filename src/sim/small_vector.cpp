// rnsim's N_Vector operations (see small_vector.hpp): plain loops over the serial content,
// compiled with the project's flags. Each reproduces the arithmetic of the serial module
// (bit-for-bit; test_integration compares whole integrations), so switching vectors
// changes no result.
#include "sim/small_vector.hpp"

#include <Eigen/Core>
#include <cmath>

namespace rnsim {
namespace detail {

namespace {

using Real = realtype;
using Index = sunindextype;

inline Real* data(N_Vector v) { return NV_DATA_S(v); }
inline Index length(N_Vector v) { return NV_LENGTH_S(v); }
inline Real sqrtOrZero(Real s) { return s <= 0 ? Real(0) : std::sqrt(s); }  // SUNRsqrt

// z = a x + b y with the serial module's rounding: a == b is formed as a (x + y) and
// a == -b as a (x - y) (every other special case there is exact, e.g. 1 * x == x).
// Element-wise operations go through Eigen maps (SIMD packets; each element's arithmetic
// is unchanged, and no FMA contraction happens without -mfma). Reductions stay scalar loops
// in index order: a SIMD sum would change their rounding.
using Vec = Eigen::Map<Eigen::VectorXd>;
using ConstVec = Eigen::Map<const Eigen::VectorXd>;

inline void axpby(Real a, const Real* x, Real b, const Real* y, Real* z, Index n) {
  const ConstVec xv(x, n), yv(y, n);
  Vec zv(z, n);
  if (a == b)
    zv = a * (xv + yv);
  else if (a == -b)
    zv = a * (xv - yv);
  else
    zv = a * xv + b * yv;
}

inline void scaleInto(Real c, const Real* x, Real* z, Index n) { Vec(z, n) = c * ConstVec(x, n); }

// z += c x
inline void addScaled(Real c, const Real* x, Real* z, Index n) { Vec(z, n) += c * ConstVec(x, n); }

// z = sum_k c[k] x_k, x_k = xs(k): one term is a scaling, two a linear sum (its rounding),
// more are summed term by term in k order (z may be x_0).
template <class Xs>
inline void combine(int nsum, const Real* c, Xs xs, Real* z, Index n) {
  if (nsum == 1) return scaleInto(c[0], xs(0), z, n);
  if (nsum == 2) return axpby(c[0], xs(0), c[1], xs(1), z, n);
  scaleInto(c[0], xs(0), z, n);
  for (int k = 1; k < nsum; ++k) addScaled(c[k], xs(k), z, n);
}

inline Real wsqrSum(const Real* x, const Real* w, Index n) {
  Real s = 0;
  for (Index i = 0; i < n; ++i) {
    const Real p = x[i] * w[i];
    s += p * p;
  }
  return s;
}

inline Real wsqrSumMask(const Real* x, const Real* w, const Real* id, Index n) {
  Real s = 0;
  for (Index i = 0; i < n; ++i) {
    if (id[i] > 0) {
      const Real p = x[i] * w[i];
      s += p * p;
    }
  }
  return s;
}

inline Real dot(const Real* x, const Real* y, Index n) {
  Real s = 0;
  for (Index i = 0; i < n; ++i) s += x[i] * y[i];
  return s;
}

// --- standard operations ---
void linearSum(Real a, N_Vector x, Real b, N_Vector y, N_Vector z) {
  axpby(a, data(x), b, data(y), data(z), length(x));
}
void constant(Real c, N_Vector z) {
  Real* zd = data(z);
  for (Index i = 0, n = length(z); i < n; ++i) zd[i] = c;
}
void prod(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = data(x), *yd = data(y);
  Real* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}
void div(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = data(x), *yd = data(y);
  Real* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}
void scale(Real c, N_Vector x, N_Vector z) { scaleInto(c, data(x), data(z), length(x)); }
void absolute(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = std::abs(xd[i]);
}
void inverse(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = Real(1) / xd[i];
}
void addConst(N_Vector x, Real b, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] + b;
}
Real dotProd(N_Vector x, N_Vector y) { return dot(data(x), data(y), length(x)); }
Real maxNorm(N_Vector x) {
  const Real* xd = data(x);
  Real m = 0;
  for (Index i = 0, n = length(x); i < n; ++i)
    if (std::abs(xd[i]) > m) m = std::abs(xd[i]);
  return m;
}
Real wsqrSumLocal(N_Vector x, N_Vector w) { return wsqrSum(data(x), data(w), length(x)); }
Real wsqrSumMaskLocal(N_Vector x, N_Vector w, N_Vector id) {
  return wsqrSumMask(data(x), data(w), data(id), length(x));
}
Real wrmsNorm(N_Vector x, N_Vector w) { return sqrtOrZero(wsqrSumLocal(x, w) / length(x)); }
Real wrmsNormMask(N_Vector x, N_Vector w, N_Vector id) {
  return sqrtOrZero(wsqrSumMaskLocal(x, w, id) / length(x));
}
Real minimum(N_Vector x) {
  const Real* xd = data(x);
  Real m = xd[0];
  for (Index i = 1, n = length(x); i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}
Real wl2Norm(N_Vector x, N_Vector w) { return sqrtOrZero(wsqrSumLocal(x, w)); }
Real l1Norm(N_Vector x) {
  const Real* xd = data(x);
  Real s = 0;
  for (Index i = 0, n = length(x); i < n; ++i) s += std::abs(xd[i]);
  return s;
}
void compare(Real c, N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  for (Index i = 0, n = length(x); i < n; ++i) zd[i] = std::abs(xd[i]) >= c ? Real(1) : Real(0);
}
booleantype invTest(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  booleantype no_zero = SUNTRUE;
  for (Index i = 0, n = length(x); i < n; ++i) {
    if (xd[i] == 0)
      no_zero = SUNFALSE;
    else
      zd[i] = Real(1) / xd[i];
  }
  return no_zero;
}
// m_i = 1 where x_i violates constraint c_i (+-1: >= 0 / <= 0; +-2: > 0 / < 0), else 0.
booleantype constrMask(N_Vector c, N_Vector x, N_Vector m) {
  const Real *cd = data(c), *xd = data(x);
  Real* md = data(m);
  bool ok = true;
  for (Index i = 0, n = length(x); i < n; ++i) {
    md[i] = 0;
    if (cd[i] == 0) continue;
    const Real p = xd[i] * cd[i];
    if ((std::abs(cd[i]) > 1.5 && p <= 0) || (std::abs(cd[i]) > 0.5 && p < 0)) {
      md[i] = 1;
      ok = false;
    }
  }
  return ok ? SUNTRUE : SUNFALSE;
}
Real minQuotient(N_Vector num, N_Vector denom) {
  const Real *nd = data(num), *dd = data(denom);
  bool first = true;
  Real m = SUN_BIG_REAL;
  for (Index i = 0, n = length(num); i < n; ++i) {
    if (dd[i] == 0) continue;
    const Real q = nd[i] / dd[i];
    if (first) {
      m = q;
      first = false;
    } else if (q < m) {
      m = q;
    }
  }
  return m;
}

// --- fused operations ---
int linearCombination(int nvec, Real* c, N_Vector* X, N_Vector z) {
  combine(nvec, c, [X](int k) { return static_cast<const Real*>(data(X[k])); }, data(z), length(z));
  return 0;
}
int scaleAddMulti(int nvec, Real* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const ConstVec xv(data(x), length(x));
  for (int k = 0; k < nvec; ++k) Vec(data(Z[k]), xv.size()) = a[k] * xv + ConstVec(data(Y[k]), xv.size());
  return 0;
}
int dotProdMulti(int nvec, N_Vector x, N_Vector* Y, Real* dots) {
  for (int k = 0; k < nvec; ++k) dots[k] = dot(data(x), data(Y[k]), length(x));
  return 0;
}

// --- vector-array operations ---
int linearSumArray(int nvec, Real a, N_Vector* X, Real b, N_Vector* Y, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k) axpby(a, data(X[k]), b, data(Y[k]), data(Z[k]), length(Z[k]));
  return 0;
}
int scaleArray(int nvec, Real* c, N_Vector* X, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k) scaleInto(c[k], data(X[k]), data(Z[k]), length(Z[k]));
  return 0;
}
int constArray(int nvec, Real c, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k) constant(c, Z[k]);
  return 0;
}
int wrmsNormArray(int nvec, N_Vector* X, N_Vector* W, Real* norms) {
  for (int k = 0; k < nvec; ++k) norms[k] = wrmsNorm(X[k], W[k]);
  return 0;
}
int wrmsNormMaskArray(int nvec, N_Vector* X, N_Vector* W, N_Vector id, Real* norms) {
  for (int k = 0; k < nvec; ++k) norms[k] = wrmsNormMask(X[k], W[k], id);
  return 0;
}
// Z[j][k] = a[j] X[k] + Y[j][k]
int scaleAddMultiArray(int nvec, int nsum, Real* a, N_Vector* X, N_Vector** Y, N_Vector** Z) {
  for (int k = 0; k < nvec; ++k) {
    const ConstVec xv(data(X[k]), length(X[k]));
    for (int j = 0; j < nsum; ++j) Vec(data(Z[j][k]), xv.size()) = a[j] * xv + ConstVec(data(Y[j][k]), xv.size());
  }
  return 0;
}
// Z[k] = sum_j c[j] X[j][k]
int linearCombinationArray(int nvec, int nsum, Real* c, N_Vector** X, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k)
    combine(nsum, c, [X, k](int j) { return static_cast<const Real*>(data(X[j][k])); }, data(Z[k]),
            length(Z[k]));
  return 0;
}

}  // namespace

void useSmallVectorOps(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linearSum;
  o->nvconst = constant;
  o->nvprod = prod;
  o->nvdiv = div;
  o->nvscale = scale;
  o->nvabs = absolute;
  o->nvinv = inverse;
  o->nvaddconst = addConst;
  o->nvdotprod = dotProd;
  o->nvmaxnorm = maxNorm;
  o->nvwrmsnorm = wrmsNorm;
  o->nvwrmsnormmask = wrmsNormMask;
  o->nvmin = minimum;
  o->nvwl2norm = wl2Norm;
  o->nvl1norm = l1Norm;
  o->nvcompare = compare;
  o->nvinvtest = invTest;
  o->nvconstrmask = constrMask;
  o->nvminquotient = minQuotient;
  o->nvlinearcombination = linearCombination;
  o->nvscaleaddmulti = scaleAddMulti;
  o->nvdotprodmulti = dotProdMulti;
  o->nvlinearsumvectorarray = linearSumArray;
  o->nvscalevectorarray = scaleArray;
  o->nvconstvectorarray = constArray;
  o->nvwrmsnormvectorarray = wrmsNormArray;
  o->nvwrmsnormmaskvectorarray = wrmsNormMaskArray;
  o->nvscaleaddmultivectorarray = scaleAddMultiArray;
  o->nvlinearcombinationvectorarray = linearCombinationArray;
  // the local reductions equal the global ones on one process
  o->nvdotprodlocal = dotProd;
  o->nvmaxnormlocal = maxNorm;
  o->nvminlocal = minimum;
  o->nvl1normlocal = l1Norm;
  o->nvinvtestlocal = invTest;
  o->nvconstrmasklocal = constrMask;
  o->nvminquotientlocal = minQuotient;
  o->nvwsqrsumlocal = wsqrSumLocal;
  o->nvwsqrsummasklocal = wsqrSumMaskLocal;
  o->nvdotprodmultilocal = dotProdMulti;
}

}  // namespace detail
}  // namespace rnsim
