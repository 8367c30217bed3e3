// Internal to core: IDA's serial vector operations compiled with the project's optimisation.
//
// Debian's SUNDIALS 6.4.1 packages (libsundials-dev, shared and static) are built without
// optimisation: N_VLinearCombination_Serial keeps every index and pointer on the stack. On the
// double-wishbone full car those operations were a quarter of all instructions of a run
// (docs/performance.md, "IDA's vector operations"). use_compiled_vector_ops() replaces the
// serial vector's operation table with the same operations compiled here, following the serial
// module's documented special cases one by one, so that every result is the same bit for bit
// (tests/core/test_serial_vector_ops.cpp compares them with SUNDIALS' own on random vectors).
#pragma once

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace vsim::core::detail {

/// Enables the fused and vector-array operations of serial vector v and points its operation
/// table at this file's compiled versions. Vectors cloned from v (all of IDA's work vectors)
/// inherit the table.
void use_compiled_vector_ops(N_Vector v);

/// The same for the one dense-matrix operation IDA calls on every Newton matrix (SUNMatZero,
/// before the Jacobian function fills it).
void use_compiled_matrix_zero(SUNMatrix A);

}  // namespace vsim::core::detail
