// Transfer functions and their state-space realisation: the one realisation of vsim, used by
// controller files (tf, zpk blocks) and by the design tools' weights alike.
#pragma once

#include <complex>
#include <vector>

#include "vsim/lti/polynomial.hpp"
#include "vsim/lti/state_space.hpp"

namespace vsim::lti {

/// A SISO transfer function num(s)/den(s).
struct TransferFunction {
  Polynomial num, den;
};

/// num(s)/den(s) of a zero-pole-gain form k prod(s - z_i) / prod(s - p_i). Complex roots must
/// come in conjugate pairs (checked to 1e-9 relative); throws Error otherwise.
TransferFunction zpk_to_tf(const std::vector<std::complex<double>>& zeros,
                           const std::vector<std::complex<double>>& poles, double gain);

/// Controllable canonical realisation of a proper SISO transfer function (leading zero
/// coefficients dropped; den normalised to monic), diagonally scaled for conditioning. It has
/// deg(den) states, which is minimal when num and den have no common root (no cancellation is
/// attempted). Throws Error for an improper, non-finite or zero-denominator function.
StateSpace realise(const TransferFunction& tf);

/// A matrix of SISO transfer functions (entries[i][j]: input j -> output i), each entry
/// realised on its own (realise()) and the realisations combined block-diagonally, row by row.
StateSpace realise(const std::vector<std::vector<TransferFunction>>& entries);

}  // namespace vsim::lti
