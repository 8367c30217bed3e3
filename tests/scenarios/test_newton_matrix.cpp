// The Newton matrix J = dF/dy + cj dF/dy' against central differences of the residual, on
// perturbed states of every kind of shipped model: with NewtonMatrix::Difference it holds every
// term (to 1e-6 of the matrix's largest entry); NewtonMatrix::Analytic is the documented
// approximation and is only checked to be close where the dropped terms vanish (at rest).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "vsim/controllers/controller.hpp"
#include "vsim/controllers/controller_file.hpp"
#include "vsim/core/dae.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim {
namespace {

struct Loaded {
  vehicles::Vehicle vehicle;
  std::unique_ptr<controllers::LoopController> loop;
};

Loaded load(const std::string& model, const std::string& controller) {
  Loaded l{vehicles::load_vehicle(std::string(VSIM_SOURCE_DIR) + "/vehicles/models/" + model),
           nullptr};
  if (!controller.empty()) {
    const auto& v = l.vehicle;
    auto spec = controllers::load_controller(
        std::string(VSIM_SOURCE_DIR) + "/controllers/thesis/" + controller,
        [&](const std::string& name) {
          const auto* p = v.find_parameter(name);
          return p ? std::optional<double>(p->value) : std::nullopt;
        },
        controllers::nominal_linearisation(*v.model));
    l.loop = std::make_unique<controllers::LoopController>(*v.model, spec);
  }
  return l;
}

// Largest |J - J_central| over the largest |J_central|, at a state perturbed from the nominal
// configuration by `spread` (m, rad, m/s, ...) with random rates.
double newton_matrix_error(const std::string& model, const std::string& controller,
                           core::NewtonMatrix kind, double spread, unsigned seed) {
  const Loaded l = load(model, controller);
  const core::Model& m = *l.vehicle.model;
  core::MultibodyDae dae(m);
  dae.set_feedback(l.loop.get());
  dae.set_newton_matrix(kind);
  const int n = dae.size();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::VectorXd y(n), yp(n), u(static_cast<Eigen::Index>(m.inputs.size()));
  for (int i = 0; i < n; ++i) y[i] = spread * uni(rng);
  // Multipliers of the size of real constraint forces (N), so d(G^T lambda)/dq matters.
  for (int i = m.lambda_offset(); i < m.ny(); ++i) y[i] = 100.0 * uni(rng);
  for (int i = 0; i < n; ++i) yp[i] = uni(rng);
  for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = 0.0;
  const double cj = 317.0;
  Eigen::MatrixXd J(n, n), Jc(n, n);
  dae.jacobian(y.data(), yp.data(), u, cj, J.data());
  Eigen::VectorXd rp(n), rm(n);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::fabs(y[j]));
    Eigen::VectorXd a = y, b = y, ap = yp, bp = yp;
    a[j] += h;
    b[j] -= h;
    ap[j] += cj * h;  // dF/dy + cj dF/dy' in one difference
    bp[j] -= cj * h;
    dae.residual(a.data(), ap.data(), u, rp.data());
    dae.residual(b.data(), bp.data(), u, rm.data());
    Jc.col(j) = (rp - rm) / (2 * h);
  }
  return (J - Jc).cwiseAbs().maxCoeff() / Jc.cwiseAbs().maxCoeff();
}

struct Case {
  const char* model;
  const char* controller;
};

class DifferenceNewtonMatrix : public ::testing::TestWithParam<Case> {};

TEST_P(DifferenceNewtonMatrix, MatchesCentralDifferencesOfTheResidual) {
  const Case c = GetParam();
  for (unsigned seed : {1u, 2u, 3u})
    EXPECT_LT(
        newton_matrix_error(c.model, c.controller, core::NewtonMatrix::Difference, 0.02, seed),
        1e-6)
        << c.model << " " << c.controller << " seed " << seed;
}

INSTANTIATE_TEST_SUITE_P(
    ShippedModels, DifferenceNewtonMatrix,
    ::testing::Values(Case{"quarter_car.urdf", ""}, Case{"half_car.urdf", ""},
                      Case{"full_car.urdf", ""}, Case{"full_car.urdf", "full_car.yaml"},
                      Case{"full_car_nonlinear.urdf", ""}, Case{"trailing_arm.urdf", ""},
                      Case{"trailing_arm_mf.urdf", ""}, Case{"trailing_arm_rigid.urdf", ""},
                      Case{"double_wishbone_half.urdf", ""}, Case{"double_wishbone_full.urdf", ""},
                      Case{"double_wishbone_full.urdf", "double_wishbone_full.yaml"}),
    [](const ::testing::TestParamInfo<Case>& p) {
      std::string s = std::string(p.param.model) + "_" + p.param.controller;
      for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return s;
    });

TEST(AnalyticNewtonMatrix, DropsTermsAwayFromRestButNotTheLinearOnes) {
  // The linear quarter car has no second-order terms: the analytic matrix is exact there.
  EXPECT_LT(newton_matrix_error("quarter_car.urdf", "", core::NewtonMatrix::Analytic, 0.02, 1),
            1e-6);
  // The double wishbone's loops and preloaded struts: the analytic matrix is an approximation
  // (docs/decisions.md), visibly so; the difference matrix is not.
  const double analytic =
      newton_matrix_error("double_wishbone_full.urdf", "", core::NewtonMatrix::Analytic, 0.02, 1);
  const double difference =
      newton_matrix_error("double_wishbone_full.urdf", "", core::NewtonMatrix::Difference, 0.02, 1);
  EXPECT_GT(analytic, 100 * difference);
}

}  // namespace
}  // namespace vsim
