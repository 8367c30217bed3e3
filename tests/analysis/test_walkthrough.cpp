// docs/design-walkthrough.md end to end: vsim design structure -> loopshape -> compose on the
// half car, then the composed file read by the controller runtime (load_controller, the reader
// vsim run uses), the closed loop linearised with the runtime's LoopController in the loop
// (independent of compose's own check), a short nonlinear closed-loop vsim run against the
// passive twin, and the shipped copy controllers/designed/half_car_K.yaml compared with the
// regenerated file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "vsim/controllers/controller_file.hpp"
#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/analysis/passivity.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::analysis {
namespace {

using namespace vsim::controllers;
using namespace vsim::lti;

namespace fs = std::filesystem;

int run_vsim(const std::string& args, std::string* out = nullptr) {
  const std::string cmd = std::string(VSIM_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) text += buf;
  const int status = pclose(p);
  if (out) *out = text;
  return WEXITSTATUS(status);
}

const std::string kSrc = VSIM_SOURCE_DIR;
const std::string kHalfCar = kSrc + "/vehicles/models/half_car.urdf";

/// The runtime's reading of a controller file as an LTI system (throws if it is not LTI).
StateSpace runtime_lti(const fs::path& file) {
  const ControllerSpec spec = load_controller(file);
  const StateSpace* ss = spec.controller->linear();
  if (!ss) throw std::runtime_error(file.string() + ": not LTI");
  return *ss;
}

/// Column `name` of a vsim run CSV.
std::vector<double> column(const fs::path& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  std::string h;
  int idx = -1;
  for (int i = 0; std::getline(hs, h, ','); ++i)
    if (h == name) idx = i;
  if (idx < 0) throw std::runtime_error(csv.string() + ": no column " + name);
  std::vector<double> v;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (int i = 0; i <= idx; ++i) std::getline(ls, cell, ',');
    v.push_back(std::stod(cell));
  }
  return v;
}

class Walkthrough : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("vsim_walk_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(Walkthrough, HalfCarFromModelFileToRunningController) {
  // Steps 1-3 of the walkthrough, exactly its commands (outputs in a scratch folder).
  const fs::path u2 = dir / "half_car_U2.yaml", k1 = dir / "half_car_K1.yaml",
                 k = dir / "half_car_K.yaml";
  std::string out;
  ASSERT_EQ(run_vsim("design structure " + kHalfCar +
                         " --road zr1,zr2 --measure zs_ddot,zpsi_ddot,D1,D2 --control u1,u2 -o " +
                         u2.string(),
                     &out),
            0)
      << out;
  ASSERT_EQ(run_vsim("design loopshape --plant " + kHalfCar + " --structure " + u2.string() +
                         " --control u1,u2 --weight 10,800/1,8 --order 6 -o " + k1.string(),
                     &out),
            0)
      << out;
  ASSERT_EQ(
      run_vsim("design compose --plant " + kHalfCar + " --structure " + u2.string() + " --k1 " +
                   k1.string() + " --road zr1,zr2 --loads Fs,Fpsi --responses zs,zpsi,D1,D2 -o " +
                   k.string(),
               &out),
      0)
      << out;

  // All three files load in the controller runtime; the stages are LTI.
  const StateSpace U = runtime_lti(u2), K1 = runtime_lti(k1), K = runtime_lti(k);
  ASSERT_EQ(U.num_inputs(), 4);
  ASSERT_EQ(U.num_outputs(), 2);
  ASSERT_EQ(K1.num_inputs(), 2);
  ASSERT_EQ(K1.num_outputs(), 2);
  ASSERT_EQ(K.num_inputs(), 4);
  ASSERT_EQ(K.num_outputs(), 2);
  // The runtime's `series: [U2, K1]` is K = K1 U2 (y passes U2 first).
  for (double w : {0.0, 1.0, 30.0, 300.0}) {
    const Eigen::MatrixXcd composed = frequency_response(K, w),
                           product = frequency_response(K1, w) * frequency_response(U, w);
    EXPECT_LT((composed - product).norm(), 1e-10 * product.norm()) << w;
  }

  // Closed loop linearised with the runtime's LoopController in the loop.
  const vehicles::Vehicle v = vehicles::load_vehicle(kHalfCar, {});
  const core::Model& m = *v.model;
  const ControllerSpec spec = load_controller(k, {}, nominal_linearisation(m));
  LoopController loop(m, spec);
  const core::OperatingPoint op = core::static_equilibrium(
      m, core::nominal_point(m, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()))));
  std::vector<int> in, outs;
  for (const char* n : {"zr1", "zr2", "Fs", "Fpsi"}) in.push_back(m.find_input(n));
  for (const char* n : {"zs", "zpsi", "D1", "D2"}) outs.push_back(m.find_output(n));
  const lti::StateSpace open = core::linearise(m, op, in, outs);
  const lti::StateSpace closed = core::linearise(m, op, in, outs, &loop);
  ASSERT_EQ(closed.states.size(), open.states.size() + static_cast<std::size_t>(K.num_states()));
  const StateSpace Po = open, Pc = closed;
  EXPECT_TRUE(is_stable(Pc));
  // Road invariance: zr1, zr2 -> zs, zpsi, D1, D2 unchanged by the controller.
  const StateSpace road_o = subsystem(Po, {0, 1, 2, 3}, {0, 1}),
                  road_c = subsystem(Pc, {0, 1, 2, 3}, {0, 1});
  for (double w : log_grid(1e-2, 1e3, 60)) {
    const Eigen::MatrixXcd a = frequency_response(road_o, w), b = frequency_response(road_c, w);
    EXPECT_LT((b - a).norm(), 1e-8 * a.norm()) << "road response at " << w << " rad/s";
  }
  // Load paths: statically the strut force k (D - u) carries the same load with u = Kc(0) D
  // (accelerations vanish, so U2 passes D only): D_active = D_passive / (1 - Kc(0)), Kc(0) the
  // d.c. gain of the diagonal of K1 read from its file.
  const Eigen::MatrixXcd k10 = frequency_response(K1, 0.0);
  const double kc0 = k10(0, 0).real();
  EXPECT_LT(kc0, -1.0);  // positive feedback: a negative d.c. gain stiffens
  EXPECT_NEAR(k10(1, 1).real(), kc0, 1e-9 * std::abs(kc0));
  const Eigen::MatrixXcd lo = frequency_response(subsystem(Po, {0, 1, 2, 3}, {2, 3}), 0.0),
                         lc = frequency_response(subsystem(Pc, {0, 1, 2, 3}, {2, 3}), 0.0);
  for (int i : {2, 3})
    for (int j : {0, 1})
      EXPECT_NEAR(lc(i, j).real(), lo(i, j).real() / (1 - kc0), 1e-6 * std::abs(lo(i, j).real()))
          << "D" << i - 1 << " load column " << j;
  EXPECT_LT(std::abs(lc(0, 0).real()), 0.2 * std::abs(lo(0, 0).real()));  // heave much stiffer

  // The shipped copy is what these commands write (same transfer matrix).
  const StateSpace shipped = runtime_lti(kSrc + "/controllers/designed/half_car_K.yaml");
  for (double w : {0.0, 0.5, 8.0, 80.0, 800.0}) {
    const Eigen::MatrixXcd a = frequency_response(K, w), b = frequency_response(shipped, w);
    EXPECT_LT((b - a).norm(), 1e-6 * a.norm()) << w;
  }

  // Step 4: the nonlinear model with K in the loop beside the passive twin (short runs).
  auto scenario = [&](const std::string& name, const std::string& inputs) {
    const fs::path f = dir / (name + ".yaml");
    std::ofstream(f) << "name: " << name << "\nmodel: " << kHalfCar
                     << "\ncontroller: " << k.string()
                     << "\ncompare: {label: passive, controller: none}\n"
                     << "duration: 2.0\ninputs:\n"
                     << inputs << "output:\n  dt: 0.005\n  signals: [zs, zpsi, D1, D2, u1, u2]\n"
                     << "solver: {rtol: 1.0e-10, atol: 1.0e-12}\n";
    return f;
  };
  const fs::path load = scenario("load", "  Fs: {step: {time: 0.1, value: 500}}\n"),
                 road = scenario("road",
                                 "  zr1: {step: {time: 0.1, value: 0.002}}\n"
                                 "  zr2: {step: {time: 0.35, value: 0.002}}\n");
  ASSERT_EQ(run_vsim("run " + load.string() + " -o " + (dir / "runs_load").string(), &out), 0)
      << out;
  ASSERT_EQ(run_vsim("run " + road.string() + " -o " + (dir / "runs_road").string(), &out), 0)
      << out;
  // Load step: the static deflection is the linear d.c. gain times the load, active and
  // passive (the active one settles by 2 s: slowest closed-loop pole -4.69 1/s).
  const auto zs_a = column(dir / "runs_load/timeseries.csv", "zs"),
             zs_p = column(dir / "runs_load/passive/timeseries.csv", "zs");
  const auto u1 = column(dir / "runs_load/timeseries.csv", "u1");
  EXPECT_NEAR(zs_a.back(), 500 * lc(0, 0).real(), 2e-3 * 500 * std::abs(lc(0, 0).real()));
  EXPECT_LT(std::abs(zs_a.back()), 0.2 * std::abs(zs_p.back()));
  EXPECT_GT(std::abs(u1.back()), 1e-4);  // the actuators work
  // Road: the nonlinear active and passive responses coincide.
  const auto r_a = column(dir / "runs_road/timeseries.csv", "zs"),
             r_p = column(dir / "runs_road/passive/timeseries.csv", "zs");
  ASSERT_EQ(r_a.size(), r_p.size());
  double diff = 0, peak = 0;
  for (std::size_t i = 0; i < r_a.size(); ++i) {
    diff = std::max(diff, std::abs(r_a[i] - r_p[i]));
    peak = std::max(peak, std::abs(r_p[i]));
  }
  EXPECT_GT(peak, 1e-3);
  EXPECT_LT(diff, 1e-6 * peak);
}

}  // namespace
}  // namespace vsim::analysis
