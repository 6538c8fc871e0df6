// rnsim's vector operations for CVODE (internal: only src/ includes SUNDIALS headers).
//
// Debian's libsundials-cvode6 is compiled without optimisation, so each serial vector
// operation on rnsim's small states (3-60 entries) costs hundreds of instructions of loop
// and call overhead. newSmallVector() returns an N_Vector whose content is SUNDIALS' serial
// layout (so SUNDIALS' dense matrix and linear solver, which read the data through the
// serial accessors, accept it) and whose every arithmetic operation -- the standard, the
// fused and the vector-array ones -- is rnsim's, compiled with the project's flags. Clones
// (N_VClone) copy the operation table, so every vector CVODE allocates uses them too.
//
// The operations reproduce the serial module's arithmetic exactly (same special cases of
// a x + b y, same order of every sum), so results are bit-for-bit those of N_VNew_Serial;
// tests/unit/sim/test_small_vector.cpp checks each operation against the serial module.
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

namespace rnsim {
namespace detail {

/// A serial-layout N_Vector of length @p n with rnsim's operations and fused/array
/// operations enabled; nullptr if SUNDIALS cannot allocate it. Free with N_VDestroy.
N_Vector newSmallVector(sunindextype n, SUNContext ctx);

/// Replaces the arithmetic operations of the serial vector @p v by rnsim's (the
/// constructors, destructor and accessors stay the serial module's).
void useSmallVectorOps(N_Vector v);

}  // namespace detail
}  // namespace rnsim
