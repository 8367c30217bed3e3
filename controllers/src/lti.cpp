#include "vsim/controllers/lti.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <stdexcept>

namespace vsim::controllers {

using Eigen::MatrixXd;

void LtiSystem::check() const {
  const auto n = A.rows();
  if (A.cols() != n || B.rows() != n || C.cols() != n || D.rows() != C.rows() ||
      D.cols() != B.cols())
    throw std::invalid_argument("state-space sizes disagree: A " + std::to_string(A.rows()) + "x" +
                                std::to_string(A.cols()) + ", B " + std::to_string(B.rows()) + "x" +
                                std::to_string(B.cols()) + ", C " + std::to_string(C.rows()) + "x" +
                                std::to_string(C.cols()) + ", D " + std::to_string(D.rows()) + "x" +
                                std::to_string(D.cols()));
}

LtiSystem static_gain(const MatrixXd& K) {
  return {MatrixXd(0, 0), MatrixXd(0, K.cols()), MatrixXd(K.rows(), 0), K};
}

LtiSystem transfer_function(std::vector<double> num, std::vector<double> den) {
  while (!num.empty() && num.front() == 0.0) num.erase(num.begin());
  while (!den.empty() && den.front() == 0.0) den.erase(den.begin());
  if (den.empty()) throw std::invalid_argument("transfer function: the denominator is zero");
  if (num.size() > den.size())
    throw std::invalid_argument("transfer function: improper (numerator degree " +
                                std::to_string(num.size() - 1) + " > denominator degree " +
                                std::to_string(den.size() - 1) + ")");
  const double lead = den.front();
  for (double& c : den) c /= lead;
  for (double& c : num) c /= lead;
  const int n = static_cast<int>(den.size()) - 1;
  num.insert(num.begin(), den.size() - num.size(), 0.0);
  LtiSystem g{MatrixXd::Zero(n, n), MatrixXd::Zero(n, 1), MatrixXd::Zero(1, n),
              MatrixXd::Constant(1, 1, num[0])};
  // Controllable canonical form: x1' = -a1 x1 - ... - an xn + u, x_{k+1}' = x_k.
  for (int k = 0; k < n; ++k) {
    g.A(0, k) = -den[static_cast<std::size_t>(k + 1)];
    if (k + 1 < n) g.A(k + 1, k) = 1.0;
    g.C(0, k) =
        num[static_cast<std::size_t>(k + 1)] - num[0] * den[static_cast<std::size_t>(k + 1)];
  }
  if (n > 0) g.B(0, 0) = 1.0;
  return g;
}

LtiSystem stack_inputs(const LtiSystem& a, const LtiSystem& b) {
  if (a.outputs() != b.outputs()) throw std::invalid_argument("stack_inputs: output counts differ");
  const int n = a.order() + b.order();
  LtiSystem g{MatrixXd::Zero(n, n), MatrixXd::Zero(n, a.inputs() + b.inputs()),
              MatrixXd(a.outputs(), n), MatrixXd(a.outputs(), a.inputs() + b.inputs())};
  g.A.topLeftCorner(a.order(), a.order()) = a.A;
  g.A.bottomRightCorner(b.order(), b.order()) = b.A;
  g.B.topLeftCorner(a.order(), a.inputs()) = a.B;
  g.B.bottomRightCorner(b.order(), b.inputs()) = b.B;
  g.C << a.C, b.C;
  g.D << a.D, b.D;
  return g;
}

LtiSystem stack_outputs(const LtiSystem& a, const LtiSystem& b) {
  if (a.inputs() != b.inputs()) throw std::invalid_argument("stack_outputs: input counts differ");
  const int n = a.order() + b.order();
  LtiSystem g{MatrixXd::Zero(n, n), MatrixXd(n, a.inputs()),
              MatrixXd::Zero(a.outputs() + b.outputs(), n),
              MatrixXd(a.outputs() + b.outputs(), a.inputs())};
  g.A.topLeftCorner(a.order(), a.order()) = a.A;
  g.A.bottomRightCorner(b.order(), b.order()) = b.A;
  g.B << a.B, b.B;
  g.C.topLeftCorner(a.outputs(), a.order()) = a.C;
  g.C.bottomRightCorner(b.outputs(), b.order()) = b.C;
  g.D << a.D, b.D;
  return g;
}

LtiSystem block_diagonal(const LtiSystem& a, const LtiSystem& b) {
  const int n = a.order() + b.order();
  LtiSystem g{MatrixXd::Zero(n, n), MatrixXd::Zero(n, a.inputs() + b.inputs()),
              MatrixXd::Zero(a.outputs() + b.outputs(), n),
              MatrixXd::Zero(a.outputs() + b.outputs(), a.inputs() + b.inputs())};
  g.A.topLeftCorner(a.order(), a.order()) = a.A;
  g.A.bottomRightCorner(b.order(), b.order()) = b.A;
  g.B.topLeftCorner(a.order(), a.inputs()) = a.B;
  g.B.bottomRightCorner(b.order(), b.inputs()) = b.B;
  g.C.topLeftCorner(a.outputs(), a.order()) = a.C;
  g.C.bottomRightCorner(b.outputs(), b.order()) = b.C;
  g.D.topLeftCorner(a.outputs(), a.inputs()) = a.D;
  g.D.bottomRightCorner(b.outputs(), b.inputs()) = b.D;
  return g;
}

LtiSystem transfer_matrix(const std::vector<std::vector<LtiSystem>>& entries) {
  if (entries.empty() || entries.front().empty())
    throw std::invalid_argument("transfer matrix: no entries");
  LtiSystem result;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].size() != entries.front().size())
      throw std::invalid_argument("transfer matrix: row " + std::to_string(i + 1) + " has " +
                                  std::to_string(entries[i].size()) + " entries, expected " +
                                  std::to_string(entries.front().size()));
    LtiSystem row = entries[i].front();
    for (std::size_t j = 1; j < entries[i].size(); ++j) row = stack_inputs(row, entries[i][j]);
    result = i == 0 ? row : stack_outputs(result, row);
  }
  return result;
}

LtiSystem series(const LtiSystem& first, const LtiSystem& second) {
  if (first.outputs() != second.inputs())
    throw std::invalid_argument("series: " + std::to_string(first.outputs()) +
                                " outputs feed a block with " + std::to_string(second.inputs()) +
                                " inputs");
  const int n1 = first.order(), n = n1 + second.order();
  LtiSystem g{MatrixXd::Zero(n, n), MatrixXd(n, first.inputs()), MatrixXd(second.outputs(), n),
              second.D * first.D};
  g.A.topLeftCorner(n1, n1) = first.A;
  g.A.bottomLeftCorner(second.order(), n1) = second.B * first.C;
  g.A.bottomRightCorner(second.order(), second.order()) = second.A;
  g.B << first.B, second.B * first.D;
  g.C << second.D * first.C, second.C;
  return g;
}

LtiSystem parallel(const LtiSystem& a, const LtiSystem& b) {
  if (a.inputs() != b.inputs() || a.outputs() != b.outputs())
    throw std::invalid_argument("parallel: sizes differ");
  LtiSystem g = stack_outputs(a, b);
  g.C = (MatrixXd(a.outputs(), g.order()) << a.C, b.C).finished();
  g.D = a.D + b.D;
  return g;
}

LtiSystem repeat_diagonal(const LtiSystem& g, int k) {
  if (k < 1) throw std::invalid_argument("repeat_diagonal: need at least one copy");
  LtiSystem r = g;
  for (int i = 1; i < k; ++i) r = block_diagonal(r, g);
  return r;
}

LtiSystem scaled(const LtiSystem& g, double k) {
  LtiSystem r = g;
  r.C *= k;
  r.D *= k;
  return r;
}

LtiSystem subsystem(const LtiSystem& g, const std::vector<int>& outputs,
                    const std::vector<int>& inputs) {
  LtiSystem r{g.A, MatrixXd(g.order(), static_cast<int>(inputs.size())),
              MatrixXd(static_cast<int>(outputs.size()), g.order()),
              MatrixXd(static_cast<int>(outputs.size()), static_cast<int>(inputs.size()))};
  for (std::size_t j = 0; j < inputs.size(); ++j) r.B.col(static_cast<int>(j)) = g.B.col(inputs[j]);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    r.C.row(static_cast<int>(i)) = g.C.row(outputs[i]);
    for (std::size_t j = 0; j < inputs.size(); ++j)
      r.D(static_cast<int>(i), static_cast<int>(j)) = g.D(outputs[i], inputs[j]);
  }
  return r;
}

LtiSystem from_linear_model(const core::LinearModel& L) {
  return {L.A, L.B, L.C, L.D};
}

LtiSystem channels(const core::LinearModel& L, const std::vector<std::string>& outputs,
                   const std::vector<std::string>& inputs) {
  auto find = [](const std::vector<std::string>& names, const std::string& n, const char* what) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return static_cast<int>(i);
    std::string all;
    for (const auto& x : names) all += (all.empty() ? "" : ", ") + x;
    throw std::runtime_error(std::string("the linear model has no ") + what + " '" + n +
                             "'; it has: " + all);
  };
  std::vector<int> o, i;
  for (const auto& n : outputs) o.push_back(find(L.outputs, n, "output"));
  for (const auto& n : inputs) i.push_back(find(L.inputs, n, "input"));
  return subsystem(from_linear_model(L), o, i);
}

Eigen::MatrixXcd frequency_response(const LtiSystem& g, double omega) {
  const std::complex<double> s(0.0, omega);
  Eigen::MatrixXcd M = -g.A.cast<std::complex<double>>();
  M.diagonal().array() += s;
  Eigen::MatrixXcd r = g.D.cast<std::complex<double>>();
  if (g.order() > 0)
    r +=
        g.C.cast<std::complex<double>>() * M.partialPivLu().solve(g.B.cast<std::complex<double>>());
  return r;
}

Eigen::VectorXcd poles(const LtiSystem& g) {
  if (g.order() == 0) return {};
  return Eigen::EigenSolver<MatrixXd>(g.A, false).eigenvalues();
}

bool is_stable(const LtiSystem& g, double margin) {
  const Eigen::VectorXcd p = poles(g);
  for (auto z : p)
    if (z.real() >= -margin) return false;
  return true;
}

LtiSystem positive_feedback(const LtiSystem& P, const LtiSystem& K, int n_y, int n_u) {
  const int nw = P.inputs() - n_u, nz = P.outputs() - n_y;
  if (nw < 0 || nz < 0 || K.inputs() != n_y || K.outputs() != n_u)
    throw std::invalid_argument("positive_feedback: the controller is " +
                                std::to_string(K.outputs()) + "x" + std::to_string(K.inputs()) +
                                ", the plant's control part " + std::to_string(n_u) + " inputs, " +
                                std::to_string(n_y) + " outputs");
  const int np = P.order(), nk = K.order();
  const MatrixXd B1 = P.B.leftCols(nw), B2 = P.B.rightCols(n_u);
  const MatrixXd C1 = P.C.topRows(nz), C2 = P.C.bottomRows(n_y);
  const MatrixXd D11 = P.D.topLeftCorner(nz, nw), D12 = P.D.topRightCorner(nz, n_u);
  const MatrixXd D21 = P.D.bottomLeftCorner(n_y, nw), D22 = P.D.bottomRightCorner(n_y, n_u);
  // y = C2 x + D21 w + D22 u, u = Ck xk + Dk y  =>  (I - D22 Dk) y = C2 x + D22 Ck xk + D21 w.
  const MatrixXd R = MatrixXd::Identity(n_y, n_y) - D22 * K.D;
  Eigen::FullPivLU<MatrixXd> lu(R);
  if (!lu.isInvertible()) throw std::runtime_error("positive_feedback: I - D22 Dk is singular");
  const MatrixXd Y_x = lu.solve(C2), Y_k = lu.solve(D22 * K.C), Y_w = lu.solve(D21);
  // u = Ck xk + Dk y.
  const MatrixXd U_x = K.D * Y_x, U_k = K.C + K.D * Y_k, U_w = K.D * Y_w;
  LtiSystem g{MatrixXd(np + nk, np + nk), MatrixXd(np + nk, nw), MatrixXd(nz, np + nk),
              MatrixXd(nz, nw)};
  g.A << P.A + B2 * U_x, B2 * U_k, K.B * Y_x, K.A + K.B * Y_k;
  g.B << B1 + B2 * U_w, K.B * Y_w;
  g.C << C1 + D12 * U_x, D12 * U_k;
  g.D = D11 + D12 * U_w;
  return g;
}

PeakGain peak_gain(const LtiSystem& g, const std::vector<double>& omega) {
  PeakGain p;
  for (double w : omega) {
    const Eigen::MatrixXcd G = frequency_response(g, w);
    if (G.size() == 0) continue;
    const double s = Eigen::JacobiSVD<Eigen::MatrixXcd>(G).singularValues()(0);
    if (s > p.value) p = {s, w};
  }
  return p;
}

std::vector<double> poly_multiply(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return {};
  std::vector<double> r(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

std::vector<double> poly_from_roots(const Eigen::VectorXcd& roots) {
  std::vector<std::complex<double>> c{1.0};
  for (auto r : roots) {
    std::vector<std::complex<double>> n(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      n[i] += c[i];
      n[i + 1] -= r * c[i];
    }
    c = n;
  }
  std::vector<double> out;
  for (auto z : c) out.push_back(z.real());
  return out;
}

Polynomials to_polynomials(const LtiSystem& g) {
  if (g.inputs() != 1 || g.outputs() != 1)
    throw std::invalid_argument("to_polynomials: the system is not SISO");
  const std::vector<double> den = poly_from_roots(poles(g));
  LtiSystem closed = g;
  closed.A = g.A - g.B * g.C;
  const std::vector<double> shifted = poly_from_roots(poles(closed));
  std::vector<double> num(den.size());
  for (std::size_t i = 0; i < den.size(); ++i) num[i] = shifted[i] - den[i] + g.D(0, 0) * den[i];
  return {num, den};
}

}  // namespace vsim::controllers
