#include "vsim/lti/response.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace vsim::lti {

using Eigen::MatrixXd;

Eigen::VectorXcd poles(const StateSpace& g) {
  if (g.num_states() == 0) return {};
  Eigen::EigenSolver<MatrixXd> es(g.A, false);
  if (es.info() != Eigen::Success) throw Error("eigenvalue computation failed");
  return es.eigenvalues();
}

bool is_stable(const StateSpace& g, double margin) {
  const Eigen::VectorXcd p = poles(g);
  return std::all_of(p.begin(), p.end(), [margin](auto z) { return z.real() < -margin; });
}

std::vector<Mode> modes(const StateSpace& g) {
  std::vector<Mode> out;
  if (g.num_states() == 0) return out;
  Eigen::EigenSolver<MatrixXd> es(g.A);
  if (es.info() != Eigen::Success) throw Error("eigenvalue computation failed");
  const Eigen::VectorXcd lambda = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    const std::complex<double> l = lambda[k];
    if (l.imag() < 0) continue;  // its conjugate is listed
    Mode m;
    m.eigenvalue = l;
    m.natural_frequency = std::abs(l);
    m.damping_ratio = m.natural_frequency > 0 ? -l.real() / m.natural_frequency : 1.0;
    // Dominant state: the largest |component| of the eigenvector; a rate "<q>_dot" names its
    // coordinate q (for an oscillation the rate component is omega times the position's).
    Eigen::Index best = 0;
    V.col(k).cwiseAbs().maxCoeff(&best);
    m.dominant_state = g.states.empty() ? "x" + std::to_string(best + 1)
                                        : g.states.at(static_cast<std::size_t>(best));
    const auto dot = m.dominant_state.rfind("_dot");
    if (dot != std::string::npos && dot + 4 == m.dominant_state.size()) m.dominant_state.erase(dot);
    out.push_back(m);
  }
  std::sort(out.begin(), out.end(),
            [](const Mode& a, const Mode& b) { return a.natural_frequency < b.natural_frequency; });
  return out;
}

Eigen::MatrixXcd evaluate(const StateSpace& g, std::complex<double> s) {
  Eigen::MatrixXcd r = g.D.cast<std::complex<double>>();
  if (g.num_states() == 0) return r;
  Eigen::MatrixXcd M = -g.A.cast<std::complex<double>>();
  M.diagonal().array() += s;
  r += g.C.cast<std::complex<double>>() * M.partialPivLu().solve(g.B.cast<std::complex<double>>());
  return r;
}

Eigen::MatrixXcd frequency_response(const StateSpace& g, double omega) {
  return evaluate(g, std::complex<double>(0.0, omega));
}

Eigen::MatrixXd dc_gain(const StateSpace& g) {
  if (g.num_states() == 0) return g.D;
  // Equilibrate: As = R A S with R, S diagonal powers of two (exact), rows then columns scaled
  // to unit max-norm. A^-1 = S As^-1 R.
  const Eigen::Index n = g.A.rows();
  Eigen::VectorXd r = Eigen::VectorXd::Ones(n), s = Eigen::VectorXd::Ones(n);
  auto pow2 = [](double x) {
    return x > 0 && std::isfinite(x) ? std::exp2(-std::round(std::log2(x))) : 1.0;
  };
  for (Eigen::Index i = 0; i < n; ++i) r[i] = pow2(g.A.row(i).cwiseAbs().maxCoeff());
  MatrixXd As = r.asDiagonal() * g.A;
  for (Eigen::Index j = 0; j < n; ++j) s[j] = pow2(As.col(j).cwiseAbs().maxCoeff());
  As = As * s.asDiagonal();
  Eigen::FullPivLU<MatrixXd> lu(As);
  if (lu.rank() < n)
    throw Error(
        "the d.c. gain is undefined: A is singular (the model has a free integrator, "
        "e.g. a coordinate without a restoring force)");
  return g.D - g.C * (s.asDiagonal() * lu.solve(r.asDiagonal() * g.B));
}

PeakGain peak_gain(const StateSpace& g, const std::vector<double>& omega) {
  PeakGain p;
  for (double w : omega) {
    const Eigen::MatrixXcd G = frequency_response(g, w);
    if (G.size() == 0) continue;
    const double sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(G).singularValues()(0);
    if (sv > p.value) p = {sv, w};
  }
  return p;
}

std::vector<double> log_grid(double from, double to, int n) {
  std::vector<double> w;
  for (int k = 0; k < n; ++k)
    w.push_back(from * std::pow(to / from, n > 1 ? static_cast<double>(k) / (n - 1) : 0.0));
  return w;
}

}  // namespace vsim::lti
