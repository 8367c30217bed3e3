// The design tools read controller files with the controller runtime's reader: expressions and
// model parameters (the thesis file controllers/thesis/half_car.yaml), inline weights, and a
// clear refusal of blocks without a linear model.
#include <gtest/gtest.h>

#include <unistd.h>

#include <complex>
#include <filesystem>
#include <fstream>
#include <map>

#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/analysis/design_file.hpp"

namespace vsim::analysis {
namespace {

using namespace vsim::controllers;
using namespace vsim::lti;

namespace fs = std::filesystem;

TEST(DesignReader, ReadsExpressionsWithModelParameters) {
  // Ex. 6.1 parameters of half_car.urdf.
  const std::map<std::string, double> p = {{"ms", 1600}, {"Ipsi", 1000}, {"k1", 40e3},
                                           {"k2", 40e3}, {"c1", 10e3},   {"c2", 10e3},
                                           {"l1", 1.15}, {"l2", 1.35}};
  const LoadedDesign d =
      read_design_file(std::string(VSIM_SOURCE_DIR) + "/controllers/thesis/half_car.yaml",
                       [&](const std::string& n) {
                         const auto it = p.find(n);
                         return it == p.end() ? std::nullopt : std::optional<double>(it->second);
                       });
  EXPECT_EQ(d.name, "half_car");
  EXPECT_EQ(d.inputs, (std::vector<std::string>{"zs_ddot", "zpsi_ddot", "D1", "D2"}));
  ASSERT_EQ(d.system.num_inputs(), 4);
  ASSERT_EQ(d.system.num_outputs(), 2);
  // K = diag(Kc, Kc) U2 with U2 of (6.7): row 1 of K at s is Kc(s) [ms l2/((c1 s + k1) L),
  // Ipsi/((c1 s + k1) L), 1, 0], Kc = -24.81 (s + 27.94)((s + 72.56)^2 + 73.47^2) /
  // ((s + 8.06)((s + 101.45)^2 + 114.65^2)) (eq. 6.11 as the file states it).
  const std::complex<double> s(0.0, 3.0);
  const double L = 1.15 + 1.35;
  const std::complex<double> kc = -24.81 * (s + 27.94) *
                                  ((s + 72.56) * (s + 72.56) + 73.47 * 73.47) /
                                  ((s + 8.06) * ((s + 101.45) * (s + 101.45) + 114.65 * 114.65));
  const Eigen::MatrixXcd K = frequency_response(d.system, 3.0);
  EXPECT_LT(std::abs(K(0, 0) - kc * 1600.0 * 1.35 / ((10e3 * s + 40e3) * L)), 1e-9 * std::abs(kc));
  EXPECT_LT(std::abs(K(0, 1) - kc * 1000.0 / ((10e3 * s + 40e3) * L)), 1e-9 * std::abs(kc));
  EXPECT_LT(std::abs(K(0, 2) - kc), 1e-9 * std::abs(kc));
  EXPECT_LT(std::abs(K(0, 3)), 1e-9 * std::abs(kc));
  EXPECT_LT(std::abs(K(1, 1) + kc * 1000.0 / ((10e3 * s + 40e3) * L)), 1e-9 * std::abs(kc));
}

TEST(DesignReader, UnknownModelParameterAndNonLinearBlocksAreClearErrors) {
  // Without the model's parameters the thesis file's ${ms*l2/L} names an unknown 'ms'.
  try {
    read_design_file(std::string(VSIM_SOURCE_DIR) + "/controllers/thesis/half_car.yaml");
    ADD_FAILURE() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("half_car.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("l1"), std::string::npos) << e.what();
  }
  const fs::path f =
      fs::temp_directory_path() / ("vsim_reader_" + std::to_string(::getpid()) + ".yaml");
  // The example plug-in (built into vsim's plug-in folder, found by its bare name).
  std::ofstream(f) << "vsim_controller: 1\nname: sky\ninputs: [zs_dot]\noutputs: [u]\n"
                      "controller: {plugin: {library: skyhook.so, parameters: {c_sky: 3000, k: "
                      "40000, tau: 0.01}}}\n";
  try {
    read_design_file(f);
    ADD_FAILURE() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("not linear time-invariant"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
  fs::remove(f);
}

TEST(DesignReader, InlineWeightBlocks) {
  // 10 (s + 80) / (s + 8) as tf and as zpk: the same system.
  const StateSpace a = parse_block_text("{tf: [[{num: [10, 800], den: [1, 8]}]]}", "--weight"),
                  b = parse_block_text("{zpk: {zeros: [-80], poles: [-8], gain: 10}}", "--weight");
  for (double w : {0.0, 1.0, 8.0, 100.0}) {
    const std::complex<double> s(0.0, w);
    const std::complex<double> exact = 10.0 * (s + 80.0) / (s + 8.0);
    EXPECT_LT(std::abs(frequency_response(a, w)(0, 0) - exact), 1e-12 * std::abs(exact));
    EXPECT_LT(std::abs(frequency_response(b, w)(0, 0) - exact), 1e-12 * std::abs(exact));
  }
  EXPECT_THROW(parse_block_text("{tf: [[{num: [1, 2, 3], den: [1, 8]}]]}", "--weight"),
               std::runtime_error);
  EXPECT_THROW(parse_block_text("{tf: [[", "--weight"), std::runtime_error);
}

}  // namespace
}  // namespace vsim::analysis
