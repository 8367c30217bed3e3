// Hand-coded IDA baseline: the linear full car of spec M5 (7.1)-(7.9) with Sharp actuators,
// written directly as an implicit residual with an analytic dense Jacobian. Independent of the
// vsim engine; used as a speed and accuracy baseline.
#pragma once

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace vsim::bench {

// Piecewise-linear table (time, value). Rows must have non-decreasing times; a repeated time is a
// step. The value is right-continuous (at a jump time it takes the later row) and holds the first
// / last value outside the table. An empty table is zero.
struct Table {
  std::vector<std::pair<double, double>> rows;
  double at(double t) const;
  double left_limit(double t) const;  // value just before t
};

// Keys among Fs, Ttheta, Tphi, zr1..zr4, u1..u4; a missing key is a zero input.
struct HandcodedInputs {
  std::map<std::string, Table> tables;
};

struct HandcodedResult {
  long steps = 0, residual_evals = 0, jac_evals = 0;     // summed over all segments
  long nonlinear_failures = 0, error_test_failures = 0;  // convergence / error-test failures
  double final_zs = 0, final_ztheta = 0, final_zphi = 0;
  std::vector<double> times;                          // 0, dt_out, 2 dt_out, ... <= t_end
  std::vector<std::array<double, 3>> zs_ztheta_zphi;  // at `times`
};

// Integrates from zero state at t = 0 to t_end. params: keys of vsim::reference::full_car (ms,
// Itheta, Iphi, mf, mr, kf, kr, cf, cr, ktf, ktr, lf, lr, tf, tr, wn, delta). Integration is split
// at every table row time; at each one IDA is re-initialised with a consistent y'. Throws
// std::invalid_argument on bad arguments and std::runtime_error on a SUNDIALS failure.
/// Replacements for SUNDIALS parts, to measure what Debian's build of them costs (its
/// libraries are compiled without optimisation: docs/performance.md, "The baselines"). Each
/// null member keeps the stock part: N_Vector serial operations, SUNDenseMatrix zeroing,
/// SUNLinSol_Dense.
struct SolverParts {
  void (*vector_ops)(N_Vector) = nullptr;
  void (*matrix_zero)(SUNMatrix) = nullptr;
  SUNLinearSolver (*dense_solver)(long n, SUNContext ctx) = nullptr;
};

HandcodedResult run_handcoded_full_car(const std::map<std::string, double>& params,
                                       const HandcodedInputs& in, double t_end, double rtol,
                                       double atol, double dt_out, int max_order = 5,
                                       const SolverParts& parts = {});

}  // namespace vsim::bench
