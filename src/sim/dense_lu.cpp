// rnsim's dense LU linear solver for CVODE (see dense_lu.hpp).
#include "sim/dense_lu.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <vector>

namespace rnsim {
namespace detail {

namespace {

struct DenseLu {
  std::vector<sunindextype> pivots;
  sunindextype last_flag = 0;
};

DenseLu& content(SUNLinearSolver S) { return *static_cast<DenseLu*>(S->content); }

// In place LU of the column-major n x n matrix a with row pivoting (pivots p): column by
// column, the largest |a_ik| (i >= k) as pivot, the multipliers a_ik / a_kk stored below the
// diagonal (formed as a_ik * (1 / a_kk)), then each later column j updated by a_ij -= a_kj a_ik
// where a_kj != 0. Returns 0, or k + 1 for a zero pivot in column k.
sunindextype factor(double* a, sunindextype n, sunindextype* p) {
  for (sunindextype k = 0; k < n; ++k) {
    double* ck = a + k * n;
    sunindextype l = k;
    for (sunindextype i = k + 1; i < n; ++i)
      if (std::abs(ck[i]) > std::abs(ck[l])) l = i;
    p[k] = l;
    if (ck[l] == 0) return k + 1;
    if (l != k)
      for (sunindextype j = 0; j < n; ++j) std::swap(a[j * n + l], a[j * n + k]);
    const double inv = 1.0 / ck[k];
    for (sunindextype i = k + 1; i < n; ++i) ck[i] *= inv;
    for (sunindextype j = k + 1; j < n; ++j) {
      double* cj = a + j * n;
      const double akj = cj[k];
      if (akj == 0) continue;
      for (sunindextype i = k + 1; i < n; ++i) cj[i] -= akj * ck[i];
    }
  }
  return 0;
}

// Solves (LU) x = P b in place in b: the row swaps of p in order, L y = b (unit diagonal,
// column-oriented), then U x = y from the last row up.
void solveFactored(const double* a, sunindextype n, const sunindextype* p, double* b) {
  for (sunindextype k = 0; k < n; ++k)
    if (p[k] != k) std::swap(b[k], b[p[k]]);
  for (sunindextype k = 0; k + 1 < n; ++k) {
    const double* ck = a + k * n;
    for (sunindextype i = k + 1; i < n; ++i) b[i] -= ck[i] * b[k];
  }
  for (sunindextype k = n - 1; k > 0; --k) {
    const double* ck = a + k * n;
    b[k] /= ck[k];
    for (sunindextype i = 0; i < k; ++i) b[i] -= ck[i] * b[k];
  }
  b[0] /= a[0];
}

SUNLinearSolver_Type getType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID getId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver S) {
  content(S).last_flag = 0;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  DenseLu& c = content(S);
  const sunindextype n = SUNDenseMatrix_Columns(A);
  if (SUNDenseMatrix_Rows(A) != n || static_cast<sunindextype>(c.pivots.size()) != n) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  c.last_flag = factor(SUNDenseMatrix_Data(A), n, c.pivots.data());
  return c.last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

int solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype) {
  DenseLu& c = content(S);
  N_VScale(1.0, b, x);
  double* xd = N_VGetArrayPointer(x);
  if (!xd) {
    c.last_flag = SUNLS_MEM_FAIL;
    return SUNLS_MEM_FAIL;
  }
  solveFactored(SUNDenseMatrix_Data(A), SUNDenseMatrix_Columns(A), c.pivots.data(), xd);
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype lastFlag(SUNLinearSolver S) { return content(S).last_flag; }

int space(SUNLinearSolver S, long* lenrw, long* leniw) {
  *lenrw = 0;
  *leniw = 2 + static_cast<long>(content(S).pivots.size());
  return SUNLS_SUCCESS;
}

int freeSolver(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  delete static_cast<DenseLu*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

// The dense matrix operations CVODE's linear-solver interface calls per Jacobian and per
// setup (zero, copy J to its saved copy, form I - gamma J), as SUNMatrix_Dense does them.
int matZero(SUNMatrix A) {
  double* a = SUNDenseMatrix_Data(A);
  std::fill(a, a + SUNDenseMatrix_LData(A), 0.0);
  return SUNMAT_SUCCESS;
}
int matCopy(SUNMatrix A, SUNMatrix B) {
  if (SUNDenseMatrix_LData(A) != SUNDenseMatrix_LData(B)) return SUNMAT_ILL_INPUT;
  const double* a = SUNDenseMatrix_Data(A);
  std::copy(a, a + SUNDenseMatrix_LData(A), SUNDenseMatrix_Data(B));
  return SUNMAT_SUCCESS;
}
// A = c A + I
int matScaleAddI(realtype c, SUNMatrix A) {
  const sunindextype m = SUNDenseMatrix_Rows(A), n = SUNDenseMatrix_Columns(A);
  double* a = SUNDenseMatrix_Data(A);
  for (sunindextype j = 0; j < n; ++j)
    for (sunindextype i = 0; i < m; ++i) {
      a[j * m + i] *= c;
      if (i == j) a[j * m + i] += 1.0;
    }
  return SUNMAT_SUCCESS;
}

SUNMatrix matClone(SUNMatrix A) {  // CVODE's saved Jacobian: a clone, with these operations too (dense_lu.hpp)
  SUNMatrix B = SUNDenseMatrix(SUNDenseMatrix_Rows(A), SUNDenseMatrix_Columns(A), A->sunctx);
  if (B) useDenseMatrixOps(B);
  return B;
}

}  // namespace

void useDenseMatrixOps(SUNMatrix A) {
  A->ops->clone = matClone;
  A->ops->zero = matZero;
  A->ops->copy = matCopy;
  A->ops->scaleaddi = matScaleAddI;
}

SUNLinearSolver newDenseLuSolver(sunindextype n, SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->content = new (std::nothrow) DenseLu;
  if (!S->content) {
    SUNLinSolFreeEmpty(S);
    return nullptr;
  }
  try {
    content(S).pivots.assign(static_cast<size_t>(n), 0);
  } catch (...) {
    freeSolver(S);
    return nullptr;
  }
  S->ops->gettype = getType;
  S->ops->getid = getId;
  S->ops->initialize = initialize;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = lastFlag;
  S->ops->space = space;
  S->ops->free = freeSolver;
  return S;
}

}  // namespace detail
}  // namespace rnsim
