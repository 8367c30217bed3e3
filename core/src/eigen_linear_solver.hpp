// A SUNDIALS direct linear solver on a dense SUNMatrix that factors with Eigen's blocked,
// vectorised partial-pivoting LU (Golub & Van Loan, 4th ed., Alg. 3.4.1 in blocked form)
// instead of SUNDIALS' own unblocked dense GETRF. The Newton matrices of vsim's DAEs are small
// (20-80 wide) and refactored often; see docs/performance.md for the measured difference.
// Internal to core (not a public header).
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace vsim::core::detail {

/// A new solver for n x n dense matrices, or nullptr when out of memory. Setup returns a
/// positive (recoverable) flag for an exactly singular matrix, so IDA retries with a smaller step.
SUNLinearSolver make_eigen_dense_solver(long n, SUNContext ctx);

}  // namespace vsim::core::detail
