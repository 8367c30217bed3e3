// Polynomials in s, coefficients in descending powers.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "vsim/lti/state_space.hpp"

namespace vsim::lti {

using Polynomial = std::vector<double>;

Polynomial poly_multiply(const Polynomial& a, const Polynomial& b);
/// Coefficients of prod(s - r_i) (real parts: real for roots in conjugate pairs).
Polynomial poly_from_roots(const Eigen::VectorXcd& roots);
Polynomial poly_from_roots(const std::vector<std::complex<double>>& roots);
/// The roots of p, as the eigenvalues of its companion matrix (leading zero coefficients
/// dropped); none for a constant.
Eigen::VectorXcd poly_roots(const Polynomial& p);
/// p(s) by Horner's rule.
std::complex<double> poly_value(const Polynomial& p, std::complex<double> s);

/// A SISO system as num/den polynomials: den = det(sI - A) and, by
/// det(sI - A + B C) = det(sI - A) (1 + C (sI - A)^-1 B), num = det(sI - A + B C) - det(sI - A)
/// + D det(sI - A). For printing and for tf blocks.
struct Polynomials {
  Polynomial num, den;
};
Polynomials to_polynomials(const StateSpace& siso);

}  // namespace vsim::lti
