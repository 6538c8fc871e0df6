// rnsim's vector operations for CVODE (internal: only src/ includes SUNDIALS headers).
//
// Debian's libsundials-cvode6 is compiled without optimisation, so each serial vector
// operation on rnsim's small states (3-60 entries) costs hundreds of instructions of loop
// and call overhead. useSmallVectorOps() turns a serial N_Vector into one whose content
// stays SUNDIALS' serial layout (so SUNDIALS' dense matrix and linear solver, which read
// the data through the serial accessors, accept it) and whose every arithmetic operation
// -- the standard, the fused and the vector-array ones -- is rnsim's, compiled with the project's flags. Clones
// (N_VClone) copy the operation table, so every vector CVODE allocates uses them too.
//
// The operations reproduce the serial module's arithmetic exactly (same special cases of
// a x + b y, same order of every sum), so results are bit-for-bit those of N_VNew_Serial;
// test_integration (RnsimKernelsAreBitIdenticalToSundials) checks whole integrations with
// either implementation for equality.
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

namespace rnsim {
namespace detail {

/// Replaces the arithmetic operations of the serial vector @p v by rnsim's (the
/// constructors, destructor and accessors stay the serial module's).
void useSmallVectorOps(N_Vector v);

}  // namespace detail
}  // namespace rnsim
