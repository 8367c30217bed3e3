#include "vsim/lti/polynomial.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "vsim/lti/response.hpp"

namespace vsim::lti {

Polynomial poly_multiply(const Polynomial& a, const Polynomial& b) {
  if (a.empty() || b.empty()) return {};
  Polynomial r(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

Eigen::VectorXcd poly_roots(const Polynomial& p) {
  std::size_t k = 0;
  while (k < p.size() && std::abs(p[k]) < 1e-300) ++k;
  const int n = static_cast<int>(p.size() - k) - 1;
  if (n <= 0) return {};
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) C(0, j) = -p[k + 1 + static_cast<std::size_t>(j)] / p[k];
  for (int i = 1; i < n; ++i) C(i, i - 1) = 1;
  return Eigen::EigenSolver<Eigen::MatrixXd>(C, false).eigenvalues();
}

Polynomial poly_from_roots(const std::vector<std::complex<double>>& roots) {
  std::vector<std::complex<double>> c{1.0};
  for (const auto& r : roots) {
    std::vector<std::complex<double>> n(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      n[i] += c[i];
      n[i + 1] -= r * c[i];
    }
    c = std::move(n);
  }
  Polynomial p;
  for (const auto& z : c) p.push_back(z.real());
  return p;
}

Polynomial poly_from_roots(const Eigen::VectorXcd& roots) {
  return poly_from_roots(
      std::vector<std::complex<double>>(roots.data(), roots.data() + roots.size()));
}

std::complex<double> poly_value(const Polynomial& p, std::complex<double> s) {
  std::complex<double> v = 0.0;
  for (double c : p) v = v * s + c;
  return v;
}

Polynomials to_polynomials(const StateSpace& g) {
  if (g.num_inputs() != 1 || g.num_outputs() != 1)
    throw Error("to_polynomials: the system is not SISO");
  const Polynomial den = poly_from_roots(poles(g));
  StateSpace closed = g;
  closed.A = g.A - g.B * g.C;
  const Polynomial shifted = poly_from_roots(poles(closed));
  Polynomial num(den.size());
  for (std::size_t i = 0; i < den.size(); ++i) num[i] = shifted[i] - den[i] + g.D(0, 0) * den[i];
  return {num, den};
}

}  // namespace vsim::lti
