// The SUNDIALS parts vsim compiles itself (core/src: its N_Vector operations, dense matrix
// zeroing and Eigen dense LU), as SolverParts for the hand-coded baselines' "+" variants:
// Debian's SUNDIALS is built without optimisation (docs/performance.md, "The baselines").
// Needs core/src on the include path and vsim::core linked.
#pragma once

#include "eigen_linear_solver.hpp"
#include "handcoded_full_car.hpp"  // SolverParts
#include "serial_vector_ops.hpp"

namespace vsim::bench {

inline SolverParts compiled_solver_parts() {
  SolverParts parts;
  parts.vector_ops = core::detail::use_compiled_vector_ops;
  parts.matrix_zero = core::detail::use_compiled_matrix_zero;
  parts.dense_solver = core::detail::make_eigen_dense_solver;
  return parts;
}

}  // namespace vsim::bench
