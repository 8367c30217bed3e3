// Hand-coded IDA baseline: the double-wishbone full car of
// vehicles/models/double_wishbone_full.urdf (thesis Ch. 8.2 / F.2), in the stabilised index-2 (GGL)
// form of handcoded_dw_quarter.cpp: y = [q, v, x (actuators), lambda, mu], F = [q' - v + G^T mu;
// M(q) v' + c(q, v) - Q + G^T lambda; actuator rows; g(q); G(q) v], with an exact dense Newton
// matrix. Independent of the vsim engine; used as a speed and accuracy baseline by bench_vsim.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "handcoded_full_car.hpp"  // Table, HandcodedInputs

namespace vsim::bench {

struct DwFullResult {
  long steps = 0, residual_evals = 0, jac_evals = 0;  // summed over all segments
  long nonlinear_failures = 0, error_test_failures = 0;
  std::vector<double> times;                 // 0, dt_out, ... <= t_end
  std::vector<std::vector<double>> columns;  // columns[names() index][time index]
  double max_g = 0.0;                        // largest |g| (m) at the output times
  /// The recorded signals, named as the model's outputs.
  static std::vector<std::string> names();
};

// Integrates from the nominal configuration at rest at t = 0 to t_end. params: the parameters of
// double_wishbone_full.urdf. inputs: keys Fs, Ttheta, Tphi, zr1..zr4, u1..u4 (a missing key is
// zero). Split at every table row time, re-initialised with consistent rates (KKT) there.
// Throws std::invalid_argument on bad arguments and std::runtime_error on a SUNDIALS failure.
DwFullResult run_handcoded_dw_full(const std::map<std::string, double>& params,
                                   const HandcodedInputs& in, double t_end, double rtol,
                                   double atol, double dt_out, int max_order = 5,
                                   const SolverParts& parts = {});

}  // namespace vsim::bench
