// The two formulations of constrained models (solver.formulation: ggl | minimal) integrate the
// same motion: peaks and final values agree to the tolerance of the runs, both against a
// tighter-tolerance GGL run, and the minimal form keeps the loops closed to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "vsim/scenarios/scenario.hpp"

namespace vsim::scenarios {
namespace {

namespace fs = std::filesystem;

struct FormRun {
  RunResult result;
  nlohmann::json summary;
};

FormRun run(const std::string& file, core::Formulation f, double rtol, const std::string& tag) {
  Scenario sc = load_scenario(std::string(VSIM_SOURCE_DIR) + "/scenarios/files/" + file);
  sc.compare.present = false;
  sc.render.present = false;
  sc.plots.clear();
  sc.solver.formulation = f;
  sc.solver.rtol = rtol;
  sc.solver.atol = rtol * 1e-2;
  RunOptions ro;
  ro.out_dir = fs::temp_directory_path() / ("vsim_formulation_" + tag);
  fs::remove_all(ro.out_dir);
  FormRun r{run_scenario(sc, ro), {}};
  std::ifstream in(r.result.summary);
  r.summary = nlohmann::json::parse(in);
  fs::remove_all(ro.out_dir);
  return r;
}

double largest_difference(const RunResult& a, const RunResult& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.signals.size(); ++k) {
    const auto& s = a.signals[k];
    const auto& t = b.signals[k];
    const double peak = std::max({std::fabs(s.min), std::fabs(s.max), 1e-12});
    worst = std::max({worst, std::fabs(s.max - t.max) / peak, std::fabs(s.min - t.min) / peak,
                      std::fabs(s.final - t.final) / peak});
  }
  return worst;
}

TEST(Formulation, MinimalAndGglAgreeOnTheDoubleWishboneFullCar) {
  const std::string file = "double_wishbone_full_road_step.yaml";
  const FormRun ggl = run(file, core::Formulation::Ggl, 1e-7, "ggl");
  const FormRun minimal = run(file, core::Formulation::Minimal, 1e-7, "minimal");
  const FormRun tight = run(file, core::Formulation::Ggl, 1e-10, "tight");
  EXPECT_EQ(ggl.summary["solver"]["formulation"], "GGL stabilised index 2");
  EXPECT_EQ(minimal.summary["solver"]["formulation"], "minimal coordinates");
  // Both within the tolerance-level distance of the tighter reference, and of each other.
  EXPECT_LT(largest_difference(tight.result, ggl.result), 1e-4);
  EXPECT_LT(largest_difference(tight.result, minimal.result), 1e-4);
  EXPECT_LT(largest_difference(ggl.result, minimal.result), 1e-4);
  // The equal-accuracy bounds, and the minimal form's round-off closure.
  for (const FormRun* r : {&ggl, &minimal}) {
    EXPECT_LE(r->summary["max_position_constraint_violation"].get<double>(), 1e-8);
    EXPECT_LE(r->summary["max_velocity_constraint_violation"].get<double>(), 1e-6);
  }
  EXPECT_LE(minimal.summary["max_position_constraint_violation"].get<double>(), 1e-12);
  EXPECT_LE(minimal.summary["max_velocity_constraint_violation"].get<double>(), 1e-12);
}

TEST(Formulation, MinimalWithAControllerInTheLoop) {
  const std::string file = "double_wishbone_half_road_step.yaml";
  const FormRun ggl = run(file, core::Formulation::Ggl, 1e-8, "half_ggl");
  const FormRun minimal = run(file, core::Formulation::Minimal, 1e-8, "half_minimal");
  EXPECT_LT(largest_difference(ggl.result, minimal.result), 1e-4);
  const FormRun active = run("double_wishbone_full_active_load_step.yaml",
                             core::Formulation::Minimal, 1e-7, "active_minimal");
  const FormRun active_ggl =
      run("double_wishbone_full_active_load_step.yaml", core::Formulation::Ggl, 1e-7, "active_ggl");
  EXPECT_LT(largest_difference(active_ggl.result, active.result), 1e-4);
}

TEST(Formulation, RollingConstraintsInMinimalCoordinates) {
  // Speed (rolling) constraints: the dependent speeds from A v = 0, positions all integrated.
  const FormRun ggl = run("trailing_arm_ex3_1.yaml", core::Formulation::Ggl, 1e-8, "ta_ggl");
  const FormRun minimal =
      run("trailing_arm_ex3_1.yaml", core::Formulation::Minimal, 1e-8, "ta_min");
  EXPECT_LT(largest_difference(ggl.result, minimal.result), 1e-4);
  EXPECT_LE(minimal.summary["max_velocity_constraint_violation"].get<double>(), 1e-12);
}

}  // namespace
}  // namespace vsim::scenarios
