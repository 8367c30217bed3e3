// The example plug-ins in the loop of the shipped quarter car (Simulator + LoopController),
// against closed forms built from the hand-derived linear quarter car (tests/reference):
//  - skyhook (continuous, one filter state): the closed loop is LTI; its road-step response is
//    the exponential of the augmented matrix;
//  - sampled_pi (500 Hz, zero-order hold): between samples the plant is LTI with constant
//    inputs, so the exact sampled-data recursion x_{k+1} = Phi x_k + Gamma w_k gives the states
//    at the sample instants; the commands must change exactly there and hold in between.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <unsupported/Eigen/MatrixFunctions>

#include "linear_models.hpp"
#include "vsim/controllers/plugin.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

const fs::path kModel = fs::path(VSIM_SOURCE_DIR) / "vehicles/models/quarter_car.urdf";
const fs::path kExamples = VSIM_EXAMPLE_PLUGIN_DIR;
const fs::path kBroken = VSIM_TEST_PLUGIN_DIR;

int index_of(const std::vector<std::string>& names, const std::string& n) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return static_cast<int>(i);
  throw std::out_of_range(n);
}

controllers::ControllerSpec spec(std::shared_ptr<controllers::Controller> c,
                                 std::vector<std::string> in, std::vector<std::string> out) {
  controllers::ControllerSpec s;
  s.file = "test";
  s.name = "plugin";
  s.inputs = std::move(in);
  s.outputs = std::move(out);
  s.controller = std::move(c);
  return s;
}

struct Loaded {
  vehicles::Vehicle vehicle;
  reference::Params params;
};

Loaded load_quarter_car() {
  Loaded l{vehicles::load_vehicle(kModel), {}};
  for (const auto& p : l.vehicle.parameters) l.params[p.name] = p.value;
  return l;
}

core::SolverOptions tight() {
  core::SolverOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  return o;
}

TEST(PluginLoop, SkyhookRoadStepMatchesClosedLoopClosedForm) {
  const Loaded l = load_quarter_car();
  const core::Model& model = *l.vehicle.model;
  const double c_sky = 3000.0, ks = l.params.at("ks"), tau = 0.01, g = c_sky / ks;
  auto ctl = controllers::load_plugin(kExamples / "skyhook.so",
                                      {{"c_sky", c_sky}, {"k", ks}, {"tau", tau}}, 0.0, "test");
  controllers::LoopController loop(model, spec(std::move(ctl), {"zs_dot"}, {"u"}));
  core::InputSchedule schedule(model.inputs.size());
  const double t_step = 0.1, height = 0.01;
  schedule.set(static_cast<std::size_t>(model.find_input("zr")),
               core::PiecewiseLinear({{0.0, 0.0}, {t_step, 0.0}, {t_step, height}}));
  core::Simulator sim(model, schedule, tight(), &loop);
  sim.initialize(0.0, Eigen::VectorXd::Zero(model.ny()));

  // Closed form: plant states [zs, zu, zs_dot, zu_dot, e, e_dot] plus the filter state xf,
  // xf' = (zs_dot - xf) / tau, u = -g xf.
  const reference::LinearModel qc = reference::quarter_car(l.params);
  const int n = static_cast<int>(qc.A.rows());
  reference::LinearModel cl;
  cl.states = qc.states;
  cl.states.push_back("xf");
  cl.inputs = {"zr"};
  cl.outputs = qc.outputs;
  cl.A = Eigen::MatrixXd::Zero(n + 1, n + 1);
  cl.A.topLeftCorner(n, n) = qc.A;
  cl.A.topRightCorner(n, 1) = -g * qc.B.col(qc.input_index("u"));
  cl.A(n, index_of(qc.states, "zs_dot")) = 1.0 / tau;
  cl.A(n, n) = -1.0 / tau;
  cl.B = Eigen::MatrixXd::Zero(n + 1, 1);
  cl.B.topRows(n) = qc.B.col(qc.input_index("zr"));
  cl.C = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(qc.outputs.size()), n + 1);
  cl.C.leftCols(n) = qc.C;
  cl.C.col(n) = -g * qc.D.col(qc.input_index("u"));
  cl.D = qc.D.col(qc.input_index("zr"));

  std::vector<double> times;
  for (int k = 1; k <= 1500; ++k) times.push_back(k * 0.001);
  const Eigen::MatrixXd exact = reference::step_response(cl, "zr", height, t_step, times);
  const int dzs = model.find_dof("zs"), dzu = model.find_dof("zu");
  const int ozs = cl.output_index("zs"), ozu = cl.output_index("zu");
  double err = 0.0, scale = 0.0, u_err = 0.0, u_scale = 0.0;
  Eigen::VectorXd x_cl(n + 1);
  for (std::size_t k = 0; k < times.size(); ++k) {
    sim.advance_to(times[k]);
    const auto r = static_cast<Eigen::Index>(k);
    err = std::max(
        {err, std::fabs(sim.y()[dzs] - exact(r, ozs)), std::fabs(sim.y()[dzu] - exact(r, ozu))});
    scale = std::max({scale, std::fabs(exact(r, ozs)), std::fabs(exact(r, ozu))});
    // The command: the filter state is the last entry of y.
    const double u = sim.plant_inputs()[model.find_input("u")];
    const double xf = sim.y()[sim.y().size() - 1];
    u_err = std::max(u_err, std::fabs(u + g * xf));
    u_scale = std::max(u_scale, std::fabs(u));
  }
  EXPECT_GT(scale, 0.005);
  EXPECT_LT(err / scale, 1e-6);
  EXPECT_GT(u_scale, 1e-4);
  EXPECT_LT(u_err, 1e-15 + 1e-12 * u_scale);
  std::printf("skyhook road step: max relative deviation %.3g\n", err / scale);
}

TEST(PluginLoop, SampledPiHoldsBetweenSamplesAndMatchesTheSampledDataRecursion) {
  const Loaded l = load_quarter_car();
  const core::Model& model = *l.vehicle.model;
  const double rate = 500.0, T = 1.0 / rate;
  // Levelling: hold the strut deflection D at zero against a load step, u = kp e + ki I with
  // e = -D (a compressed strut, D < 0, lengthens the actuator).
  const double Kp = 0.5, Ki = 20.0;
  auto ctl =
      controllers::load_plugin(kExamples / "sampled_pi.so", {{"kp", Kp}, {"ki", Ki}}, rate, "test");
  controllers::LoopController loop(model, spec(std::move(ctl), {"D"}, {"u"}));
  core::InputSchedule schedule(model.inputs.size());
  const double t_step = 0.05, load = -1000.0;  // at sample 25
  schedule.set(static_cast<std::size_t>(model.find_input("Fs")),
               core::PiecewiseLinear({{0.0, 0.0}, {t_step, 0.0}, {t_step, load}}));
  core::Simulator sim(model, schedule, tight(), &loop);
  sim.initialize(0.0, Eigen::VectorXd::Zero(model.ny()));

  // Sampled-data recursion: exp([[A, B], [0, 0]] T) = [[Phi, Gamma], [0, I]].
  const reference::LinearModel qc = reference::quarter_car(l.params);
  const Eigen::Index n = qc.A.rows(), m = qc.B.cols();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + m, n + m);
  aug.topLeftCorner(n, n) = qc.A;
  aug.topRightCorner(n, m) = qc.B;
  const Eigen::MatrixXd E = (aug * T).exp();
  const Eigen::MatrixXd Phi = E.topLeftCorner(n, n), Gamma = E.topRightCorner(n, m);
  const int iFs = qc.input_index("Fs"), iu = qc.input_index("u"), oD = qc.output_index("D");
  const int ozs = qc.output_index("zs");

  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  double integral = 0.0;
  const int dzs = model.find_dof("zs"), dzu = model.find_dof("zu");
  const int in_u = model.find_input("u");
  double worst = 0.0, scale = 0.0;
  const int sub = 4;  // output points per sample period
  for (int k = 0; k < 150; ++k) {
    const double tk = k * T;
    // The law at t_k from the exact state there.
    const double D_k = (qc.C.row(oD) * x)(0);
    const double e = -D_k;
    integral += T * e;
    const double u_k = Kp * e + Ki * integral;
    Eigen::VectorXd w = Eigen::VectorXd::Zero(m);
    w[iFs] = tk >= t_step - 1e-12 ? load : 0.0;
    w[iu] = u_k;
    // vsim at t_k (right after the sample) and inside (t_k, t_k+1): the command is u_k.
    for (int j = 0; j < sub; ++j) {
      const double t = tk + j * T / sub;
      if (t > 0) sim.advance_to(t);
      if (j == 0) {  // the states at t_k against the recursion
        const double zs = sim.y()[dzs], D = sim.y()[dzs] - sim.y()[dzu];
        worst = std::max({worst, std::fabs(zs - (qc.C.row(ozs) * x)(0)), std::fabs(D - D_k)});
        scale = std::max(scale, std::fabs((qc.C.row(ozs) * x)(0)));
      }
      const double u = sim.plant_inputs()[in_u];
      EXPECT_NEAR(u, u_k, 1e-6 * std::max(1e-4, std::fabs(u_k))) << "t = " << t;
    }
    x = Phi * x + Gamma * w;
  }
  EXPECT_GT(scale, 1e-3);
  EXPECT_LT(worst / scale, 1e-6);
  std::printf("sampled PI: max relative deviation at the sample instants %.3g\n", worst / scale);
}

TEST(PluginLoop, NanFromPluginStopsTheRunNamingIt) {
  const Loaded l = load_quarter_car();
  const core::Model& model = *l.vehicle.model;
  auto ctl = controllers::load_plugin(kBroken / "nan_output.so", {{"g", 0.0}, {"t_bad", 0.2}}, 0.0,
                                      "ctl.yaml:4: block 'bad'");
  controllers::LoopController loop(model, spec(std::move(ctl), {"zs"}, {"u"}));
  core::InputSchedule schedule(model.inputs.size());
  core::Simulator sim(model, schedule, tight(), &loop);
  sim.initialize(0.0, Eigen::VectorXd::Zero(model.ny()));
  sim.advance_to(0.1);
  try {
    sim.advance_to(0.5);
    FAIL() << "no error";
  } catch (const controllers::PluginError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("ctl.yaml:4: block 'bad'"), HasSubstr("nan_output.so"),
                      HasSubstr("vsim_controller_outputs returned u[0]"), HasSubstr("nan")));
  }
}

TEST(PluginLoop, FailingSampleStopsTheRun) {
  const Loaded l = load_quarter_car();
  const core::Model& model = *l.vehicle.model;
  auto ctl = controllers::load_plugin(kBroken / "failing_step.so", {}, 0.0, "c");
  controllers::LoopController loop(model, spec(std::move(ctl), {"zs"}, {"u"}));
  core::Simulator sim(model, core::InputSchedule(model.inputs.size()), tight(), &loop);
  sim.initialize(0.0, Eigen::VectorXd::Zero(model.ny()));
  EXPECT_NO_THROW(sim.advance_to(0.009));
  try {
    sim.advance_to(0.02);
    FAIL() << "no error";
  } catch (const controllers::PluginError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("failing_step.so"), HasSubstr("at t = 0.01 s"),
                      HasSubstr("sensor out of range")));
  }
}

}  // namespace
}  // namespace vsim

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

namespace vsim {
namespace {

TEST(PluginLoop, ClosedLoopLinearisationWithThePlugin) {
  // vsim linearise --controller with the sky-hook plug-in (its Jacobians by differences of the
  // plug-in's functions) against the hand-built closed-loop matrix.
  const fs::path out = fs::temp_directory_path() / "vsim_plugin_linearise.json";
  const fs::path ctl =
      fs::path(VSIM_SOURCE_DIR) / "examples/plugins/skyhook/quarter_car_skyhook.yaml";
  const std::string cmd = std::string(VSIM_BINARY) + " linearise " + kModel.string() +
                          " --controller " + ctl.string() + " -o " + out.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  fs::remove(out);
  const Loaded l = load_quarter_car();
  const double g = 3000.0 / l.params.at("ks"), tau = 0.01;  // the controller file's values
  const reference::LinearModel qc = reference::quarter_car(l.params);
  const int n = static_cast<int>(qc.A.rows());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 1, n + 1);
  A.topLeftCorner(n, n) = qc.A;
  A.topRightCorner(n, 1) = -g * qc.B.col(qc.input_index("u"));
  A(n, index_of(qc.states, "zs_dot")) = 1.0 / tau;
  A(n, n) = -1.0 / tau;
  // vsim's states: zs, zu, zs_dot, zu_dot, strut.e, strut.e_dot, ctrl:zs_dot_filtered.
  const std::vector<std::string> states = j.at("states").get<std::vector<std::string>>();
  ASSERT_EQ(states.size(), static_cast<std::size_t>(n + 1));
  EXPECT_EQ(states.back(), "ctrl:zs_dot_filtered");
  const auto rows = j.at("A").get<std::vector<std::vector<double>>>();
  double err = 0.0;
  for (int r = 0; r <= n; ++r)
    for (int c = 0; c <= n; ++c)
      err = std::max(
          err, std::fabs(rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] - A(r, c)));
  EXPECT_LT(err, 1e-6 * A.cwiseAbs().maxCoeff());
  std::printf("closed-loop A with the plug-in: max deviation %.3g (|A| max %.3g)\n", err,
              A.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace vsim
