// End to end: `vsim run` on the shipped scenarios against the closed-form step responses of the
// hand-derived linear equations (tests/reference), superposed over the scenario's input steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "csv.hpp"
#include "linear_models.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim {
namespace {

namespace fs = std::filesystem;

struct Comparison {
  double worst_relative = 0.0;  ///< max over signals of max|vsim - exact| / max|exact|
  std::string worst_signal;
  double max_angle = 0.0;       ///< largest |angle| in the run (rad)
};

Comparison run_and_compare(const std::string& scenario_file,
                           reference::LinearModel (*reference_model)(const reference::Params&),
                           const std::vector<std::string>& angles) {
  const fs::path given(scenario_file);
  const fs::path scenario =
      given.is_absolute() ? given : fs::path(VSIM_SOURCE_DIR) / "scenarios/files" / given;
  const fs::path out = fs::temp_directory_path() / ("vsim_e2e_" + fs::path(scenario_file).stem().string());
  fs::remove_all(out);
  const std::string cmd = std::string(VSIM_BINARY) + " run " + scenario.string() + " --out " +
                          out.string() + " > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const testing::Csv csv = testing::read_csv((out / "timeseries.csv").string());

  // The exact answer: parameters as the run used them, inputs as the scenario gives them.
  const scenarios::Scenario sc = scenarios::load_scenario(scenario);
  vehicles::LoadOptions lo{sc.parameter_set, {}};
  for (const auto& [n, val] : sc.parameters) lo.overrides.push_back({n, val, ""});
  const vehicles::Vehicle v = vehicles::load_vehicle(sc.model, lo);
  reference::Params p;
  for (const auto& par : v.parameters) p[par.name] = par.value;
  const reference::LinearModel ref = reference_model(p);
  std::vector<double> times;
  for (const auto& row : csv.rows) times.push_back(row[0]);
  Eigen::MatrixXd exact = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(times.size()),
                                                static_cast<Eigen::Index>(ref.outputs.size()));
  for (const auto& in : sc.inputs) {
    const auto& rows = in.signal.rows();
    // Only steps from zero occur in these scenarios.
    EXPECT_EQ(in.kind, "step");
    EXPECT_EQ(rows.front().second, 0.0);
    exact += reference::step_response(ref, in.name, rows.back().second, rows.back().first, times);
  }
  Comparison c;
  for (std::size_t col = 1; col < csv.header.size(); ++col) {
    const std::string& name = csv.header[col];
    if (std::find(ref.inputs.begin(), ref.inputs.end(), name) != ref.inputs.end()) {
      // An input recorded as a signal: exactly the scenario's signal.
      for (const auto& in : sc.inputs) {
        if (in.name != name) continue;
        for (const auto& row : csv.rows) EXPECT_EQ(row[col], in.signal.value(row[0])) << name;
      }
      continue;
    }
    const int o = ref.output_index(name);
    double err = 0.0, scale = 0.0;
    for (std::size_t r = 0; r < csv.rows.size(); ++r) {
      // Accelerations jump at a step; the exact value there is the one after the step.
      err = std::max(err, std::fabs(csv.rows[r][col] - exact(static_cast<Eigen::Index>(r), o)));
      scale = std::max(scale, std::fabs(exact(static_cast<Eigen::Index>(r), o)));
    }
    if (err / scale > c.worst_relative) {
      c.worst_relative = err / scale;
      c.worst_signal = name;
    }
    for (const auto& a : angles) {
      if (name != a) continue;
      for (const auto& row : csv.rows) c.max_angle = std::max(c.max_angle, std::fabs(row[col]));
    }
  }
  fs::remove_all(out);
  return c;
}

TEST(RunClosedForm, QuarterCarLoadStepWithin1e6) {
  const Comparison c = run_and_compare("quarter_car_load_step.yaml", reference::quarter_car, {});
  EXPECT_LT(c.worst_relative, 1e-6) << c.worst_signal;
  std::printf("worst relative deviation %.3g (%s)\n", c.worst_relative, c.worst_signal.c_str());
}

TEST(RunClosedForm, QuarterCarRoadStepWithin1e6) {
  const Comparison c = run_and_compare("quarter_car_road_step.yaml", reference::quarter_car, {});
  EXPECT_LT(c.worst_relative, 1e-6) << c.worst_signal;
  std::printf("worst relative deviation %.3g (%s)\n", c.worst_relative, c.worst_signal.c_str());
}

// Half and full car: the engine keeps the exact rigid-body kinematics, the linear equations
// drop it. For these layouts (strut tops level with the pitch and roll axes, loads in world
// axes) every neglected term carries a factor 1 - cos(a) ~ a^2/2, a - sin(a) ~ a^3/6 or a
// product of two angles, so the relative deviation is second order: |y - y_lin| / max|y_lin|
// <= max|a|^2 plus the integration error (1e-8 at rtol 1e-10). docs/verification.md derives
// it; the scaling test below checks the order.
double angle_bound(double max_angle) { return max_angle * max_angle + 1e-8; }

TEST(RunClosedForm, HalfCarLoadStepWithinDerivedBound) {
  const Comparison c = run_and_compare("half_car_load_step.yaml", reference::half_car, {"zpsi"});
  EXPECT_LT(c.max_angle, 1e-3);
  EXPECT_LT(c.worst_relative, angle_bound(c.max_angle)) << c.worst_signal;
  std::printf("half car load step: worst relative deviation %.3g (%s), max angle %.3g rad\n",
              c.worst_relative, c.worst_signal.c_str(), c.max_angle);
}

TEST(RunClosedForm, HalfCarRoadBumpWithinDerivedBound) {
  const Comparison c = run_and_compare("half_car_road_bump.yaml", reference::half_car, {"zpsi"});
  EXPECT_LT(c.max_angle, 1e-3);
  EXPECT_LT(c.worst_relative, angle_bound(c.max_angle)) << c.worst_signal;
  std::printf("half car road bump: worst relative deviation %.3g (%s), max angle %.3g rad\n",
              c.worst_relative, c.worst_signal.c_str(), c.max_angle);
}

TEST(RunClosedForm, HalfCarDeviationIsSecondOrderInTheLoad) {
  // The same loads scaled by 1/10 must shrink the relative deviation about 100-fold.
  const fs::path dir = fs::temp_directory_path() / "vsim_e2e_scaled";
  fs::create_directories(dir);
  const fs::path model = fs::path(VSIM_SOURCE_DIR) / "vehicles/models/half_car.urdf";
  {
    std::ofstream f(dir / "half_car_small.yaml");
    f << "model: " << model.string() << "\nduration: 3.0\ninputs:\n"
      << "  Fs: {step: {time: 0.1, value: 50}}\n  Fpsi: {step: {time: 1.0, value: 4}}\n"
      << "output: {dt: 0.001, signals: [zs, zpsi, zu1, zu2, D1, D2, Fr1, Fr2]}\n"
      << "solver: {rtol: 1.0e-12, atol: 1.0e-15}\n";
  }
  {
    std::ofstream f(dir / "half_car_large.yaml");
    f << "model: " << model.string() << "\nduration: 3.0\ninputs:\n"
      << "  Fs: {step: {time: 0.1, value: 500}}\n  Fpsi: {step: {time: 1.0, value: 40}}\n"
      << "output: {dt: 0.001, signals: [zs, zpsi, zu1, zu2, D1, D2, Fr1, Fr2]}\n"
      << "solver: {rtol: 1.0e-12, atol: 1.0e-14}\n";
  }
  const Comparison small = run_and_compare((dir / "half_car_small.yaml").string(),
                                           reference::half_car, {"zpsi"});
  const Comparison large = run_and_compare((dir / "half_car_large.yaml").string(),
                                           reference::half_car, {"zpsi"});
  const double ratio = small.worst_relative / large.worst_relative;
  EXPECT_GT(ratio, 0.005);
  EXPECT_LT(ratio, 0.02);
  std::printf("relative deviation %.3g at 1/10 load vs %.3g: ratio %.3g\n", small.worst_relative,
              large.worst_relative, ratio);
  fs::remove_all(dir);
}

TEST(RunClosedForm, FullCarLoadStepWithinDerivedBound) {
  const Comparison c =
      run_and_compare("full_car_load_step.yaml", reference::full_car, {"ztheta", "zphi"});
  EXPECT_LT(c.max_angle, 1e-3);
  EXPECT_LT(c.worst_relative, angle_bound(c.max_angle)) << c.worst_signal;
  std::printf("full car load step: worst relative deviation %.3g (%s), max angle %.3g rad\n",
              c.worst_relative, c.worst_signal.c_str(), c.max_angle);
}

}  // namespace
}  // namespace vsim
