#include "vsim/lti/realise.hpp"

#include <algorithm>
#include <cmath>

#include "vsim/lti/algebra.hpp"

namespace vsim::lti {
namespace {

Polynomial strip_leading_zeros(Polynomial p) {
  std::size_t k = 0;
  while (k + 1 < p.size() && p[k] == 0.0) ++k;
  p.erase(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(k));
  return p;
}

void check_conjugates(const std::vector<std::complex<double>>& roots, const char* what) {
  std::vector<bool> used(roots.size(), false);
  for (std::size_t i = 0; i < roots.size(); ++i) {
    const auto& r = roots[i];
    const double scale = std::max(1.0, std::abs(r));
    if (std::fabs(r.imag()) <= 1e-12 * scale || used[i]) continue;
    bool found = false;
    for (std::size_t j = 0; j < roots.size() && !found; ++j)
      if (j != i && !used[j] && std::abs(roots[j] - std::conj(r)) <= 1e-9 * scale) {
        used[j] = used[i] = true;
        found = true;
      }
    if (!found)
      throw Error(std::string("the complex ") + what + " " + std::to_string(r.real()) +
                  (r.imag() >= 0 ? "+" : "") + std::to_string(r.imag()) +
                  "j has no conjugate partner (a real system needs both)");
  }
}

}  // namespace

TransferFunction zpk_to_tf(const std::vector<std::complex<double>>& zeros,
                           const std::vector<std::complex<double>>& poles, double gain) {
  check_conjugates(zeros, "zero");
  check_conjugates(poles, "pole");
  TransferFunction tf{poly_from_roots(zeros), poly_from_roots(poles)};
  for (double& c : tf.num) c *= gain;
  return tf;
}

StateSpace realise(const TransferFunction& tf) {
  Polynomial num = strip_leading_zeros(tf.num), den = strip_leading_zeros(tf.den);
  if (num.empty()) num = {0.0};
  if (den.empty() || den[0] == 0.0) throw Error("transfer function with a zero denominator");
  for (double c : num)
    if (!std::isfinite(c)) throw Error("transfer function numerator is not finite");
  for (double c : den)
    if (!std::isfinite(c)) throw Error("transfer function denominator is not finite");
  const int n = static_cast<int>(den.size()) - 1;
  if (static_cast<int>(num.size()) - 1 > n)
    throw Error("transfer function is improper (numerator degree " +
                std::to_string(num.size() - 1) + " > denominator degree " + std::to_string(n) +
                "); only proper systems can be realised");
  const double a0 = den[0];
  // den = s^n + a1 s^(n-1) + ... + an, num = b0 s^n + ... + bn (padded), both divided by a0.
  std::vector<double> a(static_cast<std::size_t>(n) + 1), b(static_cast<std::size_t>(n) + 1, 0.0);
  for (int i = 0; i <= n; ++i)
    a[static_cast<std::size_t>(i)] = den[static_cast<std::size_t>(i)] / a0;
  const std::size_t pad = static_cast<std::size_t>(n) + 1 - num.size();
  for (std::size_t i = 0; i < num.size(); ++i) b[pad + i] = num[i] / a0;
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(n, n);
  ss.B = Eigen::MatrixXd::Zero(n, 1);
  ss.C = Eigen::MatrixXd::Zero(1, n);
  ss.D = Eigen::MatrixXd::Constant(1, 1, b[0]);
  // Controllable canonical form (e.g. Kailath, Linear Systems, 1980, sec. 2.1): the first state
  // is the highest derivative of the partial state.
  for (int i = 0; i < n; ++i) {
    ss.A(0, i) = -a[static_cast<std::size_t>(i) + 1];
    if (i + 1 < n) ss.A(i + 1, i) = 1.0;
    ss.C(0, i) = b[static_cast<std::size_t>(i) + 1] - a[static_cast<std::size_t>(i) + 1] * b[0];
  }
  if (n > 0) ss.B(0, 0) = 1.0;
  // Scaling (a diagonal similarity x = T z, T = diag(w^(n-1), ..., w, 1) with w = |an|^(1/n),
  // the geometric mean of the root magnitudes): the companion form's entries a_i grow like w^i,
  // its scaled entries stay near w. Same transfer function, far better conditioned (the
  // closed-loop A of the thesis controllers would otherwise have condition numbers ~1e15).
  const double an = std::fabs(a[static_cast<std::size_t>(n)]);
  const double w = n > 0 && an > 0 ? std::pow(an, 1.0 / n) : 1.0;
  if (n > 1 && std::isfinite(w) && w > 0) {
    Eigen::VectorXd t(n);
    for (int i = 0; i < n; ++i) t[i] = std::pow(w, n - 1 - i);
    ss.A = t.cwiseInverse().asDiagonal() * ss.A * t.asDiagonal();
    ss.B = t.cwiseInverse().asDiagonal() * ss.B;
    ss.C = ss.C * t.asDiagonal();
  }
  // Then B and C of equal size (x = k z): the gain sits half in each.
  const double bn = ss.B.norm(), cn = ss.C.norm();
  if (n > 0 && bn > 0 && cn > 0) {
    const double k = std::sqrt(cn / bn);
    ss.B *= k;
    ss.C /= k;
  }
  return ss;
}

StateSpace realise(const std::vector<std::vector<TransferFunction>>& entries) {
  if (entries.empty() || entries.front().empty()) throw Error("empty transfer-function matrix");
  const std::size_t cols = entries.front().size();
  StateSpace result;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].size() != cols)
      throw Error("transfer-function matrix row " + std::to_string(i + 1) + " has " +
                  std::to_string(entries[i].size()) + " entries, row 1 has " +
                  std::to_string(cols));
    StateSpace row = realise(entries[i].front());
    for (std::size_t j = 1; j < cols; ++j) row = stack_inputs(row, realise(entries[i][j]));
    result = i == 0 ? row : stack_outputs(result, row);
  }
  return result;
}

}  // namespace vsim::lti
