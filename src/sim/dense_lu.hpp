// rnsim's dense direct linear solver for CVODE's Newton iteration (internal: only src/
// includes SUNDIALS headers).
//
// Debian's SUNDIALS is compiled without optimisation, and its dense LU (SUNLinSol_Dense)
// is most of what a Newton step costs there beyond the vector operations. This solver
// does the same LU factorisation with partial pivoting and the same triangular solves --
// the same operations in the same order, so the results are bit-identical
// (test_integration.cpp) -- compiled with the project's flags, on the same SUNDenseMatrix.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace rnsim {
namespace detail {

/// A direct SUNLinearSolver for an @p n x @p n SUNDenseMatrix (pivots preallocated; setup
/// and solve allocate nothing); nullptr if SUNDIALS cannot allocate it. A zero pivot in
/// setup is the recoverable SUNLS_LUFACT_FAIL, as in SUNLinSol_Dense. Free with
/// SUNLinSolFree.
SUNLinearSolver newDenseLuSolver(sunindextype n, SUNContext ctx);

/// Replaces the operations CVODE applies to the SUNDenseMatrix @p A per Jacobian and per
/// setup (zero, copy, A = c A + I) by rnsim's, element for element the same arithmetic.
void useDenseMatrixOps(SUNMatrix A);

}  // namespace detail
}  // namespace rnsim
