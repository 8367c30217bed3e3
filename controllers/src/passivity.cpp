#include "vsim/controllers/passivity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace vsim::controllers {

std::vector<std::string> passivity_inputs(const std::vector<LoadPort>& loads,
                                          const std::vector<RoadPort>& roads) {
  std::vector<std::string> v;
  for (const auto& l : loads) v.push_back(l.force_input);
  for (const auto& r : roads) v.push_back(r.road_input);
  return v;
}

std::vector<std::string> passivity_outputs(const std::vector<LoadPort>& loads,
                                           const std::vector<RoadPort>& roads) {
  std::vector<std::string> v;
  for (const auto& l : loads) v.push_back(l.displacement_output);
  for (const auto& r : roads) v.push_back(r.force_output);
  return v;
}

Eigen::MatrixXcd port_admittance(const core::LinearModel& hard, const core::LinearModel& soft,
                                 std::size_t n_load, double omega) {
  using C = std::complex<double>;
  const auto nl = static_cast<Eigen::Index>(n_load);
  const Eigen::Index n = hard.B.cols(), nr = n - nl;
  const Eigen::MatrixXcd Hh = core::frequency_response(hard, omega);
  const Eigen::MatrixXcd Hs = core::frequency_response(soft, omega);
  const C s(0.0, omega);
  // Mixed immittance [v_load; F_road] = G [F_load; v_road] (analysis.md §2.2 step 2):
  // load columns from the hard model, road columns from the soft one, with v = s z.
  const Eigen::MatrixXcd G11 = s * Hh.topLeftCorner(nl, nl);
  const Eigen::MatrixXcd G12 = Hs.topRightCorner(nl, nr);  // s z / (s zr)
  const Eigen::MatrixXcd G21 = Hh.bottomLeftCorner(nr, nl);
  const Eigen::MatrixXcd G22 = Hs.bottomRightCorner(nr, nr) / s;  // F / (s zr)
  // Admittance (step 3): Y11 = G11^-1, Y12 = -G11^-1 G12, Y21 = G21 G11^-1,
  // Y22 = G22 - G21 G11^-1 G12.
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(G11);
  const Eigen::MatrixXcd G11inv = lu.inverse();
  Eigen::MatrixXcd Y(n, n);
  Y.topLeftCorner(nl, nl) = G11inv;
  Y.topRightCorner(nl, nr) = -G11inv * G12;
  Y.bottomLeftCorner(nr, nl) = G21 * G11inv;
  Y.bottomRightCorner(nr, nr) = G22 - G21 * G11inv * G12;
  return Y;
}

PassivityResult passivity_test(const core::LinearModel& hard, const core::LinearModel& soft,
                               const std::vector<LoadPort>& loads,
                               const std::vector<RoadPort>& roads,
                               const std::vector<double>& omega) {
  PassivityResult r;
  for (const auto& l : loads) r.ports.push_back(l.force_input + "/" + l.displacement_output);
  for (const auto& p : roads) r.ports.push_back(p.force_output + "/" + p.road_input);
  const auto n = static_cast<Eigen::Index>(r.ports.size());
  r.omega = omega;
  r.eigenvalues.resize(static_cast<Eigen::Index>(omega.size()), n);
  r.min_eigenvalue = std::numeric_limits<double>::infinity();
  double largest = 0.0;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    const Eigen::MatrixXcd Y = port_admittance(hard, soft, loads.size(), omega[k]);
    const Eigen::MatrixXcd H = Y + Y.adjoint();
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(H).eigenvalues();
    r.eigenvalues.row(static_cast<Eigen::Index>(k)) = ev.transpose();  // ascending
    largest = std::max(largest, ev.cwiseAbs().maxCoeff());
    if (ev[0] < r.min_eigenvalue) {
      r.min_eigenvalue = ev[0];
      r.omega_at_min = omega[k];
    }
  }
  r.positive_real_on_grid = !(r.min_eigenvalue < -1e-9 * largest);
  return r;
}

std::vector<double> log_grid(double from, double to, int n) {
  std::vector<double> w;
  for (int k = 0; k < n; ++k)
    w.push_back(from * std::pow(to / from, n > 1 ? static_cast<double>(k) / (n - 1) : 0.0));
  return w;
}

}  // namespace vsim::controllers
