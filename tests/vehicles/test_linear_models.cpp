// The engine's equations of the shipped linear models against the hand-derived linear
// equations of the thesis (spec models.md M2 eqs. 5.3-5.6, M4 eqs. 6.1-6.6, M5 eqs. 7.1-7.9),
// compared as transfer functions (independent of the choice of state coordinates).
#include <gtest/gtest.h>

#include <cmath>

#include "../support/engine_linearisation.hpp"
#include "linear_models.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim {
namespace {

struct Case {
  std::string file, parameter_set;
  reference::LinearModel (*reference)(const reference::Params&);
};

std::string model_path(const std::string& f) { return std::string(VSIM_SOURCE_DIR) + "/vehicles/models/" + f; }

class LinearModelTest : public ::testing::TestWithParam<Case> {};

TEST_P(LinearModelTest, TransferFunctionsMatchHandDerivedEquations) {
  const Case& c = GetParam();
  const vehicles::Vehicle v = vehicles::load_vehicle(model_path(c.file), {c.parameter_set, {}});
  reference::Params p;
  for (const auto& par : v.parameters) p[par.name] = par.value;
  const reference::LinearModel ref = c.reference(p);
  const reference::LinearModel eng = testing::linearise_engine(*v.model, ref.inputs, ref.outputs);

  double worst = 0.0;
  std::string where;
  for (int k = 0; k <= 40; ++k) {
    const double w = std::pow(10.0, -1.0 + 4.0 * k / 40.0);  // 0.1 .. 1000 rad/s
    const Eigen::MatrixXcd Gr = reference::freq_response(ref, w);
    const Eigen::MatrixXcd Ge = reference::freq_response(eng, w);
    for (int i = 0; i < Gr.rows(); ++i) {
      // Relative to the largest entry of the output's row, so structural zeros compare sanely.
      const double scale = Gr.row(i).cwiseAbs().maxCoeff();
      for (int j = 0; j < Gr.cols(); ++j) {
        const double err = std::abs(Ge(i, j) - Gr(i, j)) / scale;
        if (err > worst) {
          worst = err;
          where = ref.inputs[j] + " -> " + ref.outputs[i] + " at " + std::to_string(w) + " rad/s";
        }
      }
    }
  }
  // Central differences with h = 1e-6 of exactly linear (quarter car) or trigonometric (pitch,
  // roll: truncation O(h^2)) equations; the observed worst case is 2e-9 (rounding).
  EXPECT_LT(worst, 1e-8) << "worst: " << where;
}

TEST_P(LinearModelTest, DcGainsMatchHandDerivedEquations) {
  const Case& c = GetParam();
  const vehicles::Vehicle v = vehicles::load_vehicle(model_path(c.file), {c.parameter_set, {}});
  reference::Params p;
  for (const auto& par : v.parameters) p[par.name] = par.value;
  const reference::LinearModel ref = c.reference(p);
  const reference::LinearModel eng = testing::linearise_engine(*v.model, ref.inputs, ref.outputs);
  const Eigen::MatrixXd Gr = ref.D - ref.C * ref.A.fullPivLu().solve(ref.B);
  const Eigen::MatrixXd Ge = eng.D - eng.C * eng.A.fullPivLu().solve(eng.B);
  EXPECT_LT((Ge - Gr).cwiseAbs().maxCoeff(), 1e-7 * Gr.cwiseAbs().maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(
    Thesis, LinearModelTest,
    ::testing::Values(Case{"quarter_car.urdf", "", reference::quarter_car},
                      Case{"quarter_car.urdf", "hard", reference::quarter_car},
                      Case{"half_car.urdf", "", reference::half_car},
                      Case{"half_car.urdf", "soft", reference::half_car},
                      Case{"full_car.urdf", "", reference::full_car},
                      Case{"full_car.urdf", "soft", reference::full_car}),
    [](const auto& param_info) {
      std::string n = param_info.param.file.substr(0, param_info.param.file.find('.'));
      return n + (param_info.param.parameter_set.empty() ? "" : "_" + param_info.param.parameter_set);
    });

}  // namespace
}  // namespace vsim
