// Responses of a state-space system: poles and modes, the transfer matrix at a point of the
// complex plane (the frequency response on the imaginary axis), the d.c. gain, the peak gain
// over a frequency grid.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vsim/lti/state_space.hpp"

namespace vsim::lti {

/// Eigenvalues of A.
Eigen::VectorXcd poles(const StateSpace& g);
/// All poles have real part below -margin.
bool is_stable(const StateSpace& g, double margin = 0.0);

/// One eigenvalue of A with its interpretation.
struct Mode {
  std::complex<double> eigenvalue;
  double natural_frequency = 0.0;  ///< |lambda| (rad/s)
  double damping_ratio = 1.0;      ///< -Re(lambda)/|lambda|; 1 for real negative eigenvalues
  std::string dominant_state;      ///< the state that moves most ("x<k>" without names)
};

/// Eigenvalues of A, one entry per complex-conjugate pair (the one with Im >= 0) or real
/// eigenvalue, sorted by natural frequency. A state named "<q>_dot" is reported as q.
std::vector<Mode> modes(const StateSpace& g);

/// The transfer matrix C (sI - A)^-1 B + D at a complex s.
Eigen::MatrixXcd evaluate(const StateSpace& g, std::complex<double> s);
/// G(j omega).
Eigen::MatrixXcd frequency_response(const StateSpace& g, double omega);

/// D.c. gain D - C A^-1 B. Throws Error if A is singular (a free integrator). The rank test is
/// made on A equilibrated by rows and columns, so states in very different units (mm and rad,
/// N and kN) neither hide a free integrator nor invent one.
Eigen::MatrixXd dc_gain(const StateSpace& g);

/// Largest singular value of G(j omega) over the grid, and where it occurs.
struct PeakGain {
  double value = 0.0, omega = 0.0;
};
PeakGain peak_gain(const StateSpace& g, const std::vector<double>& omega);

/// n frequencies from `from` to `to`, evenly spaced in log(omega).
std::vector<double> log_grid(double from, double to, int n);

}  // namespace vsim::lti
