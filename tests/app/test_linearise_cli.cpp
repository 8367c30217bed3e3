// vsim linearise / modes / freqresp end to end: the written models against the hand-derived
// linear equations of the thesis (tests/reference), and the formats against each other.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "csv.hpp"
#include "linear_models.hpp"

namespace vsim {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = fs::path(VSIM_SOURCE_DIR) / "vehicles/models";

struct TempDir {
  fs::path path;
  TempDir() {
    // A parameterised test's name is "Name/0": one directory, not a subdirectory of a shared
    // (and never removed) "Name".
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    path = fs::temp_directory_path() /
           ("vsim_lin_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            name);
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

int vsim(const std::string& args, const fs::path& stdout_file = {}, const fs::path& stderr_file = {}) {
  std::string cmd = std::string(VSIM_BINARY) + " " + args;
  cmd += stdout_file.empty() ? " > /dev/null" : " > " + stdout_file.string();
  cmd += stderr_file.empty() ? " 2> /dev/null" : " 2> " + stderr_file.string();
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

Eigen::MatrixXd matrix(const nlohmann::json& j) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(j.size()),
                    j.empty() ? 0 : static_cast<Eigen::Index>(j[0].size()));
  for (std::size_t i = 0; i < j.size(); ++i)
    for (std::size_t k = 0; k < j[i].size(); ++k)
      M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = j[i][k].get<double>();
  return M;
}

reference::LinearModel from_json(const nlohmann::json& j) {
  reference::LinearModel L;
  L.states = j["states"].get<std::vector<std::string>>();
  L.inputs = j["inputs"].get<std::vector<std::string>>();
  L.outputs = j["outputs"].get<std::vector<std::string>>();
  L.A = matrix(j["A"]);
  L.B = matrix(j["B"]);
  L.C = matrix(j["C"]);
  L.D = matrix(j["D"]);
  return L;
}

reference::LinearModel linearise_json(const std::string& args, const TempDir& tmp) {
  const fs::path out = tmp.path / "model.json";
  EXPECT_EQ(vsim("linearise " + args + " -o " + out.string()), 0) << args;
  return from_json(nlohmann::json::parse(slurp(out)));
}

reference::Params params_of(const std::string& model_file, const std::string& set) {
  // The parameters as vsim info reports them, so the reference uses the same numbers.
  TempDir tmp;
  const fs::path out = tmp.path / "info.txt";
  EXPECT_EQ(vsim("info " + model_file + (set.empty() ? "" : " --params " + set), out), 0);
  reference::Params p;
  std::istringstream is(slurp(out));
  std::string line;
  bool in_params = false;
  const std::regex row(R"(^\s+(\w+)\s+=\s+(\S+))");
  while (std::getline(is, line)) {
    if (line.rfind("parameters", 0) == 0) in_params = true;
    else if (line.rfind("parameter sets", 0) == 0) in_params = false;
    std::smatch m;
    if (in_params && std::regex_search(line, m, row)) p[m[1]] = std::stod(m[2]);
  }
  return p;
}

double worst_tf_error(const reference::LinearModel& ref, const reference::LinearModel& eng) {
  double worst = 0.0;
  for (int k = 0; k <= 40; ++k) {
    const double w = std::pow(10.0, -1.0 + 4.0 * k / 40.0);
    const Eigen::MatrixXcd Gr = reference::freq_response(ref, w);
    const Eigen::MatrixXcd Ge = reference::freq_response(eng, w);
    for (std::size_t i = 0; i < ref.outputs.size(); ++i) {
      const int ei = eng.output_index(ref.outputs[i]);
      const double scale = Gr.row(static_cast<Eigen::Index>(i)).cwiseAbs().maxCoeff();
      for (std::size_t j = 0; j < ref.inputs.size(); ++j) {
        const int ej = eng.input_index(ref.inputs[j]);
        worst = std::max(worst, std::abs(Ge(ei, ej) - Gr(static_cast<Eigen::Index>(i),
                                                          static_cast<Eigen::Index>(j))) /
                                    scale);
      }
    }
  }
  return worst;
}

struct Case {
  std::string file, set;
  reference::LinearModel (*reference)(const reference::Params&);
};

class LineariseModel : public ::testing::TestWithParam<Case> {};

TEST_P(LineariseModel, TransferFunctionsMatchHandDerivedEquationsTo1e8) {
  const Case& c = GetParam();
  TempDir tmp;
  const std::string model = (kModels / c.file).string();
  const auto eng =
      linearise_json(model + (c.set.empty() ? "" : " --params " + c.set), tmp);
  const auto ref = c.reference(params_of(model, c.set));
  EXPECT_LT(worst_tf_error(ref, eng), 1e-8);
  // Minimal: the linear thesis models have no constraints, so every state is independent.
  EXPECT_EQ(eng.A.rows(), ref.A.rows());
}

INSTANTIATE_TEST_SUITE_P(
    Thesis, LineariseModel,
    ::testing::Values(Case{"quarter_car.urdf", "", reference::quarter_car},
                      Case{"quarter_car.urdf", "hard", reference::quarter_car},
                      Case{"half_car.urdf", "", reference::half_car},
                      Case{"full_car.urdf", "soft", reference::full_car}),
    [](const auto& param_info) {
      return param_info.param.file.substr(0, param_info.param.file.find('.')) +
             (param_info.param.set.empty() ? "" : "_" + param_info.param.set);
    });

TEST(LineariseCli, DcGainsMatchStaticCompliances) {
  TempDir tmp;
  const auto L = linearise_json((kModels / "quarter_car.urdf").string() +
                                    " --inputs Fs,zr --outputs zs,zu,D,Fr",
                                tmp);
  const Eigen::MatrixXd G = L.D - L.C * L.A.fullPivLu().solve(L.B);
  const double ks = 12e3, kt = 150e3;
  EXPECT_NEAR(G(0, 0), 1 / ks + 1 / kt, 1e-12);  // Fs -> zs
  EXPECT_NEAR(G(1, 0), 1 / kt, 1e-12);           // Fs -> zu
  EXPECT_NEAR(G(2, 0), 1 / ks, 1e-12);           // Fs -> D
  EXPECT_NEAR(G(3, 0), -1.0, 1e-10);             // Fs -> Fr: the tyre carries the load
  EXPECT_NEAR(G(0, 1), 1.0, 1e-10);              // zr -> zs: the car follows the road
  EXPECT_NEAR(G(3, 1), 0.0, 1e-6);               // zr -> Fr: no static tyre force change

  // Full car: heave under Fs with kappa_i = 1/k_i + 1/kt_i per corner (moment balance about
  // the axles): zs = Fs (lr^2 kappa_f + lf^2 kappa_r) / (2 L^2).
  const auto F = linearise_json((kModels / "full_car.urdf").string() +
                                    " --inputs Fs --outputs zs",
                                tmp);
  const double kf = 20e3, ktf = 250e3, lf = 1.15, lr = 1.35, L2 = (lf + lr) * (lf + lr);
  const double kap = 1 / kf + 1 / ktf;
  const Eigen::MatrixXd GF = F.D - F.C * F.A.fullPivLu().solve(F.B);
  EXPECT_NEAR(GF(0, 0), (lr * lr * kap + lf * lf * kap) / (2 * L2), 1e-12);
}

TEST(LineariseCli, MatlabAndCsvFilesHoldTheJsonNumbers) {
  TempDir tmp;
  const std::string model = (kModels / "half_car.urdf").string() + " --inputs Fs,zr1 --outputs zs,zpsi_ddot";
  const auto J = linearise_json(model, tmp);
  const fs::path m = tmp.path / "half.m";
  ASSERT_EQ(vsim("linearise " + model + " -o " + m.string()), 0);
  const std::string text = slurp(m);
  // Parse "MatrixX = [a b; c d];" back (the Octave syntax vsim writes).
  auto parse = [&](const std::string& name) {
    const auto start = text.find(name + " = [");
    EXPECT_NE(start, std::string::npos) << name;
    const auto end = text.find("];", start);
    std::string body = text.substr(start + name.size() + 4, end - start - name.size() - 4);
    std::vector<std::vector<double>> rows(1);
    std::istringstream is(body);
    std::string tok;
    while (is >> tok) {
      const bool row_end = tok.back() == ';';
      if (row_end) tok.pop_back();
      if (!tok.empty()) rows.back().push_back(std::stod(tok));
      if (row_end) rows.emplace_back();
    }
    Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows[0].size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t k = 0; k < rows[i].size(); ++k)
        M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = rows[i][k];
    return M;
  };
  EXPECT_EQ(parse("MatrixA"), J.A);
  EXPECT_EQ(parse("MatrixB"), J.B);
  EXPECT_EQ(parse("MatrixC"), J.C);
  EXPECT_EQ(parse("MatrixD"), J.D);
  EXPECT_THAT(text, ::testing::HasSubstr("InputNames = {'Fs'; 'zr1'};"));
  EXPECT_THAT(text, ::testing::HasSubstr("OutputNames = {'zs'; 'zpsi_ddot'};"));
  EXPECT_THAT(text, ::testing::HasSubstr("StateNames = {'zs'; 'zpsi'; 'zu1'; 'zu2';"));

  const fs::path prefix = tmp.path / "half";
  ASSERT_EQ(vsim("linearise " + model + " --format csv -o " + prefix.string()), 0);
  const auto csvA = testing::read_csv_named((prefix.string() + "_A.csv"));
  const auto csvD = testing::read_csv_named((prefix.string() + "_D.csv"));
  EXPECT_EQ(csvA.col_names, J.states);
  EXPECT_EQ(csvA.row_names, J.states);
  EXPECT_EQ(csvA.values, J.A);
  EXPECT_EQ(csvD.col_names, J.inputs);
  EXPECT_EQ(csvD.row_names, J.outputs);
  EXPECT_EQ(csvD.values, J.D);
}

TEST(LineariseCli, NonlinearResponseToATinyInputMatchesTheLinearModel) {
  // The half car's exact kinematics under a 1 N m pitch step (|zpsi| ~ 1e-5 rad) against the
  // linear model vsim writes: the deviation is second order, ~1e-10 relative.
  TempDir tmp;
  const auto L = linearise_json((kModels / "half_car.urdf").string() +
                                    " --inputs Fpsi --outputs zs,zpsi,D1,D2",
                                tmp);
  const fs::path sc = tmp.path / "tiny.yaml";
  {
    std::ofstream f(sc);
    f << "model: " << (kModels / "half_car.urdf").string() << "\nduration: 1.5\n"
      << "inputs: {Fpsi: {step: {time: 0.05, value: 1.0}}}\n"
      << "output: {dt: 0.005, signals: [zs, zpsi, D1, D2]}\nsolver: {rtol: 1.0e-11, atol: 1.0e-14}\n";
  }
  ASSERT_EQ(vsim("run " + sc.string() + " --out " + (tmp.path / "run").string()), 0);
  const testing::Csv csv = testing::read_csv((tmp.path / "run/timeseries.csv").string());
  std::vector<double> times;
  for (const auto& r : csv.rows) times.push_back(r[0]);
  const Eigen::MatrixXd lin = reference::step_response(L, "Fpsi", 1.0, 0.05, times);
  for (std::size_t c = 1; c < csv.header.size(); ++c) {
    double err = 0, scale = 0;
    for (std::size_t r = 0; r < csv.rows.size(); ++r) {
      err = std::max(err, std::fabs(csv.rows[r][c] - lin(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c - 1))));
      scale = std::max(scale, std::fabs(lin(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c - 1))));
    }
    EXPECT_LT(err / scale, 1e-6) << csv.header[c];
  }
}

TEST(ModesCli, QuarterCarModesAreTheReferenceEigenvalues) {
  TempDir tmp;
  const fs::path out = tmp.path / "modes.json";
  ASSERT_EQ(vsim("modes " + (kModels / "quarter_car.urdf").string() + " --format json", out), 0);
  const auto j = nlohmann::json::parse(slurp(out));
  const auto ref = reference::quarter_car(reference::quarter_car_defaults());
  Eigen::EigenSolver<Eigen::MatrixXd> es(ref.A);
  std::vector<double> expected;
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k)
    if (es.eigenvalues()[k].imag() >= 0) expected.push_back(std::abs(es.eigenvalues()[k]));
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(j.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(j[k]["natural_frequency_rad_s"].get<double>(), expected[k], 1e-8 * expected[k]);
}

TEST(FreqrespCli, CsvMatchesTheReferenceTransferFunction) {
  TempDir tmp;
  const fs::path out = tmp.path / "fr.csv";
  ASSERT_EQ(vsim("freqresp " + (kModels / "quarter_car.urdf").string() +
                     " --inputs zr --outputs zs --from 1 --to 100 --points 5 -o " + out.string()),
            0);
  const testing::Csv csv = testing::read_csv(out.string());
  ASSERT_EQ(csv.rows.size(), 5u);
  const auto ref = reference::quarter_car(reference::quarter_car_defaults());
  const int o = ref.output_index("zs"), i = ref.input_index("zr");
  for (const auto& r : csv.rows) {
    const std::complex<double> G = reference::freq_response(ref, r[0])(o, i);
    EXPECT_NEAR(r[csv.column("zs/zr_mag")], std::abs(G), 1e-9 * std::abs(G));
    // Phase unwrapped along the grid: equal to arg(G) up to whole turns.
    const double d = r[csv.column("zs/zr_phase_deg")] - std::arg(G) * 180 / M_PI;
    EXPECT_NEAR(d - 360.0 * std::round(d / 360.0), 0.0, 1e-7);
  }
  // zs/zr falls like kt cs s / (ms mu s^4): -270 degrees at high frequency once unwrapped.
  EXPECT_LT(csv.rows.back()[csv.column("zs/zr_phase_deg")], -180.0);
}

TEST(LineariseCli, UnknownChannelIsOneClearError) {
  TempDir tmp;
  const fs::path err = tmp.path / "err.txt";
  EXPECT_EQ(vsim("linearise " + (kModels / "quarter_car.urdf").string() + " --inputs Fs,Fz", {}, err), 1);
  EXPECT_EQ(slurp(err),
            "vsim: error: --inputs: model 'quarter_car' has no input 'Fz'; it has: Fs, zr, u\n");
  EXPECT_EQ(vsim("linearise " + (kModels / "quarter_car.urdf").string() + " --format xml", {}, err), 1);
  EXPECT_THAT(slurp(err), ::testing::HasSubstr("--format xml: expected json, matlab or csv"));
}

}  // namespace
}  // namespace vsim

namespace vsim {
namespace {

// The true degrees of freedom, counted by hand from the model descriptions (spec models.md):
//   trailing arm: body x, z, pitch + two arm pins + two wheel spins = 7 coordinates; two
//     rolling constraints leave 5 speeds; 2 Sharp actuators add 4 states: 16.
//   double-wishbone half car: body lateral, vertical, roll + one suspension motion per side = 5
//     (each side's four-bar has 2 links + upright pins closed by 2 constraints); 5 speeds;
//     4 actuator states: 14.
//   double-wishbone full car: heave, pitch, roll + 4 corners = 7; 7 speeds; 8 actuator
//     states: 22.
struct DofCase {
  std::string file;
  int positions, speeds, element_states;
};

class MinimalDimension : public ::testing::TestWithParam<DofCase> {};

TEST_P(MinimalDimension, StatesAreTheTrueDegreesOfFreedom) {
  const DofCase& c = GetParam();
  TempDir tmp;
  const auto L = linearise_json((kModels / c.file).string(), tmp);
  EXPECT_EQ(L.A.rows(), c.positions + c.speeds + c.element_states);
  int rates = 0;
  for (const auto& s : L.states)
    if (s.size() > 4 && s.compare(s.size() - 4, 4, "_dot") == 0 &&
        !(s.size() > 6 && s.compare(s.size() - 6, 6, ".e_dot") == 0))  // not actuator states
      ++rates;
  EXPECT_EQ(rates, c.speeds);
}

INSTANTIATE_TEST_SUITE_P(Constrained, MinimalDimension,
                         ::testing::Values(DofCase{"trailing_arm.urdf", 7, 5, 4},
                                           DofCase{"double_wishbone_half.urdf", 5, 5, 4},
                                           DofCase{"double_wishbone_full.urdf", 7, 7, 8}),
                         [](const auto& param_info) {
                           return param_info.param.file.substr(0, param_info.param.file.find('.'));
                         });

TEST(LineariseCli, ConstrainedModelTinyRoadStepMatchesItsLinearModel) {
  // Double-wishbone half car (loop-closure constraints) under small road steps on the right
  // wheel: `vsim run` against the step response of the minimal linear model. The deviation is
  // the kinematic nonlinearity, so relative to the response it must shrink in proportion to
  // the step (10x smaller step, ~10x smaller relative deviation) down to the integration floor.
  TempDir tmp;
  const auto model = (kModels / "double_wishbone_half.urdf").string();
  const auto L = linearise_json(model + " --inputs zr1 --outputs zs,zpsi,zu1,D1,D2", tmp);
  auto deviation = [&](double step) {
    const fs::path sc = tmp.path / "tiny.yaml";
    {
      std::ofstream f(sc);
      f << "model: " << model << "\nduration: 1.0\n"
        << "inputs: {zr1: {step: {time: 0.05, value: " << step << "}}}\n"
        << "output: {dt: 0.005, signals: [zs, zpsi, zu1, D1, D2]}\n"
        << "solver: {rtol: 1.0e-11, atol: 1.0e-14}\n";
    }
    EXPECT_EQ(vsim("run " + sc.string() + " --out " + (tmp.path / "run").string()), 0);
    const testing::Csv csv = testing::read_csv((tmp.path / "run/timeseries.csv").string());
    std::vector<double> times;
    for (const auto& r : csv.rows) times.push_back(r[0]);
    const Eigen::MatrixXd lin = reference::step_response(L, "zr1", step, 0.05, times);
    std::vector<double> dev;
    for (std::size_t c = 1; c < csv.header.size(); ++c) {
      double err = 0, scale = 0;
      for (std::size_t r = 0; r < csv.rows.size(); ++r) {
        const auto ri = static_cast<Eigen::Index>(r), ci = static_cast<Eigen::Index>(c - 1);
        err = std::max(err, std::fabs(csv.rows[r][c] - lin(ri, ci)));
        scale = std::max(scale, std::fabs(lin(ri, ci)));
      }
      dev.push_back(err / scale);
    }
    return dev;
  };
  const auto big = deviation(1e-5), small = deviation(1e-6);
  for (std::size_t c = 0; c < big.size(); ++c) {
    EXPECT_LT(big[c], 1e-3) << "signal " << c;
    EXPECT_LT(small[c], 0.2 * big[c] + 1e-6) << "signal " << c;
  }
}

}  // namespace
}  // namespace vsim

namespace vsim {
namespace {

TEST(EquilibriumCli, ConstrainedModelUnderLoadIsAtRest) {
  // The double-wishbone half car under a 200 N load: large, geometrically nonlinear deflection
  // (the uprights turn by ~0.25 rad). A run started from `initial: equilibrium` with the same
  // constant load must not move (independent of how the equilibrium was found), and the
  // written state must be accepted by `vsim linearise --at FILE`.
  TempDir tmp;
  const auto model = (kModels / "double_wishbone_half.urdf").string();
  const fs::path eq = tmp.path / "eq.yaml";
  const fs::path out = tmp.path / "eq.txt";
  ASSERT_EQ(vsim("equilibrium " + model + " --input-value Fs=-200 -o " + eq.string(), out), 0);
  EXPECT_THAT(slurp(eq), ::testing::HasSubstr("positions:"));
  const fs::path sc = tmp.path / "rest.yaml";
  {
    std::ofstream f(sc);
    f << "model: " << model << "\ninitial: equilibrium\nduration: 2.0\n"
      << "inputs: {Fs: -200}\noutput: {dt: 0.01, signals: [zs, zpsi, zu1, D1]}\n"
      << "solver: {rtol: 1.0e-10, atol: 1.0e-13}\n";
  }
  ASSERT_EQ(vsim("run " + sc.string() + " --out " + (tmp.path / "run").string()), 0);
  const testing::Csv csv = testing::read_csv((tmp.path / "run/timeseries.csv").string());
  const auto& first = csv.rows.front();
  EXPECT_LT(first[csv.column("zs")], -0.02);  // it did deflect: about 2.4 cm
  for (const auto& r : csv.rows)
    for (std::size_t c = 1; c < r.size(); ++c)
      EXPECT_NEAR(r[c], first[c], 1e-8) << csv.header[c] << " at t = " << r[0];
  const auto L = linearise_json(model + " --at " + eq.string() + " --input-value Fs=-200 --inputs zr1 --outputs zs", tmp);
  EXPECT_EQ(L.A.rows(), 14);
}

TEST(EquilibriumCli, UnconstrainedStaticDeflectionIsTheCompliance) {
  // Quarter car under Fs = 1 kN: zs = Fs (1/ks + 1/kt), zu = Fs / kt.
  TempDir tmp;
  const fs::path eq = tmp.path / "eq.yaml";
  ASSERT_EQ(vsim("equilibrium " + (kModels / "quarter_car.urdf").string() +
                     " --input-value Fs=1000 -o " + eq.string()),
            0);
  const std::string text = slurp(eq);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(zs: (\S+))")));
  EXPECT_NEAR(std::stod(m[1]), 1000 * (1 / 12e3 + 1 / 150e3), 1e-12);
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(zu: (\S+))")));
  EXPECT_NEAR(std::stod(m[1]), 1000 / 150e3, 1e-12);
}

}  // namespace
}  // namespace vsim
