// A SUNDIALS direct linear solver on a dense SUNMatrix that factors with Eigen's blocked,
// vectorised partial-pivoting LU (Golub & Van Loan, 4th ed., Alg. 3.4.1 in blocked form)
// instead of SUNDIALS' own unblocked dense GETRF. The Newton matrices of vsim's DAEs are small
// (20-80 wide) and refactored often; see docs/performance.md for the measured difference.
// Internal to core (not a public header).
#pragma once

#include <utility>

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace vsim::core::detail {

/// A new solver for n x n dense matrices, or nullptr when out of memory. Setup returns a
/// positive (recoverable) flag for an exactly singular matrix, so IDA retries with a smaller step.
SUNLinearSolver make_eigen_dense_solver(long n, SUNContext ctx);

/// The layout of the GGL DAE's y (dae.hpp): q, v (nv each), element states (nx), lambda, mu
/// (ng each), lambda_A (na), then the controller states (nc).
struct BlockLayout {
  int nv = 0, nx = 0, ng = 0, na = 0, nc = 0;
  int size() const { return 2 * nv + nx + 2 * ng + na + nc; }
};

/// A solver that exploits the block structure of the analytic GGL Newton matrix
/// (MultibodyDae::jacobian): the coordinate rows [cj I, -I, G^T] and the constraint rows
/// [G 0], [0 G], [0 A] are eliminated (mu from G G^T, q from the coordinate rows), the element
/// and controller states through their own block, leaving a system in (v, lambda, lambda_A) of
/// size nv + ng + na. Every setup checks the structure exactly and falls back to the dense LU
/// for a matrix that does not have it (the difference Newton matrix). See docs/performance.md.
SUNLinearSolver make_eigen_block_solver(const BlockLayout& layout, SUNContext ctx);

/// How many setups of a block solver took the block path and how many the dense fallback.
std::pair<long, long> block_solver_setups(SUNLinearSolver S);

}  // namespace vsim::core::detail
