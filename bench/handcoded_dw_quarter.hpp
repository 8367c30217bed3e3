// Hand-coded IDA baseline: the double-wishbone quarter car of bench/double_wishbone_quarter.urdf
// (one side of spec M8 on a vertical slide), written directly in relative coordinates
// q = [zs, a, b, c] (body heave; upper-wishbone, lower-wishbone and upright-on-upper pin angles,
// rotations about +X) with the stabilised index-2 (GGL) formulation:
//   y = [q (4), v (4), lambda (2), mu (2)],
//   F = [q' - v + G^T mu;  M(q) v' + c(q, v) - Q(q, v, w) + G^T lambda;  g(q);  G(q) v],
// g = D_lower - D_upright (world Y, Z), lambda and mu algebraic (IDASetId, suppressed from the
// error test). The Jacobian dF/dy + cj dF/dy' is exact (forward-mode dual numbers through the
// same kinematics for the q and v columns, closed form for the rest). Independent of the vsim
// engine; used as a speed and accuracy baseline.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "handcoded_full_car.hpp"  // Table, HandcodedInputs

namespace vsim::bench {

struct DwQuarterResult {
  long steps = 0, residual_evals = 0, jac_evals = 0, nonlinear_iterations = 0;  // all segments
  long nonlinear_failures = 0, error_test_failures = 0;  // convergence / error-test failures
  std::vector<double> times;                   // 0, dt_out, 2 dt_out, ... <= t_end
  std::vector<std::array<double, 3>> zs_zu_D;  // at `times`: heave, wheel-centre Z, strut
                                               // deflection (extension +), all from nominal
  std::array<double, 3> final_values{};        // zs_zu_D.back()
  double max_g = 0.0, max_Gv = 0.0;            // largest |g| (m), |G v| (m/s) at the output times
};

// Integrates from the nominal configuration at rest at t = 0 to t_end. params: ms, mu, Iu, k, c,
// kt (the parameters of double_wishbone_quarter.urdf). inputs: keys Fs (N, up at Q) and zr (m,
// road under the tyre); a missing key is zero. Integration is split at every table row time; at
// each one IDA is re-initialised with y' and the multipliers from the constrained (KKT) system,
// mu = 0. The same tolerances as vsim's Simulator: rtol, atol on q and v; the multipliers are
// algebraic, left out of the error test. Throws std::invalid_argument on bad arguments and
// std::runtime_error on a SUNDIALS failure.
DwQuarterResult run_handcoded_dw_quarter(const std::map<std::string, double>& params,
                                         const HandcodedInputs& in, double t_end, double rtol,
                                         double atol, double dt_out, int max_order = 5);

}  // namespace vsim::bench
