// End to end: vsim design structure -> loopshape -> compose on the half car (Ex. 6.1
// parameters and weight), then an independent check of the written controller against the
// linearised plant: closed-loop stability (positive feedback), road-response invariance, and
// the thesis's structure (6.7) in the written U2. Plus the errors users meet first.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "design_models.hpp"
#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/analysis/design.hpp"
#include "vsim/analysis/design_file.hpp"
#include "vsim/analysis/passivity.hpp"

namespace vsim::analysis {
namespace {

using namespace vsim::controllers;
using namespace vsim::lti;

namespace fs = std::filesystem;

struct CliRun {
  int code;
  std::string out;
};

CliRun vsim(const std::string& args) {
  const std::string cmd = std::string(VSIM_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

const std::string kModels = std::string(VSIM_SOURCE_DIR) + "/vehicles/models/";

class DesignCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("vsim_design_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(DesignCli, HalfCarChainStabilisesAndKeepsRoadResponses) {
  const std::string hc = kModels + "half_car.urdf";
  const fs::path u2 = dir / "U2.yaml", k1 = dir / "K1.yaml", k = dir / "K.yaml";
  CliRun r =
      vsim("design structure " + hc +
           " --road zr1,zr2 --measure zs_ddot,zpsi_ddot,D1,D2 --control u1,u2 -o " + u2.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("residual"), std::string::npos);
  r = vsim("design loopshape --plant " + hc + " --structure " + u2.string() +
           " --control u1,u2 --weight 10,800/1,8 --order 6 -o " + k1.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("achieved margin"), std::string::npos);
  r = vsim("design compose --plant " + hc + " --structure " + u2.string() + " --k1 " + k1.string() +
           " --road zr1,zr2 --loads Fs,Fpsi --responses zs,zpsi,D1,D2 -o " + k.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("stable"), std::string::npos);
  EXPECT_FALSE(fs::exists(k.string() + ".partial"));

  // Independent check of the written K: linearise again, close the loop here.
  const LoadedDesign K = read_design_file(k);
  ASSERT_EQ(K.inputs, (std::vector<std::string>{"zs_ddot", "zpsi_ddot", "D1", "D2"}));
  ASSERT_EQ(K.outputs, (std::vector<std::string>{"u1", "u2"}));
  const std::vector<std::string> z = {"zs", "zpsi", "D1", "D2"};
  std::vector<std::string> outs = z;
  outs.insert(outs.end(), K.inputs.begin(), K.inputs.end());
  const auto L = test::linear_vehicle("half_car", "", {"zr1", "zr2", "Fs", "u1", "u2"}, outs);
  const StateSpace P = L;
  const StateSpace cl = lower_lft(P, K.system, 4, 2);
  EXPECT_TRUE(is_stable(cl));
  for (double w : log_grid(1e-2, 1e3, 80)) {
    const Eigen::MatrixXcd open = frequency_response(subsystem(P, {0, 1, 2, 3}, {0, 1}), w);
    const Eigen::MatrixXcd closed = frequency_response(subsystem(cl, {0, 1, 2, 3}, {0, 1}), w);
    EXPECT_LT((closed - open).norm(), 1e-8 * open.norm()) << w;
  }
  // The load path is stiffened at d.c. (the point of the design): |zs/Fs| smaller.
  const Eigen::MatrixXcd open_load = frequency_response(subsystem(P, {0}, {2}), 1e-3);
  const Eigen::MatrixXcd closed_load = frequency_response(subsystem(cl, {0}, {2}), 1e-3);
  EXPECT_LT(std::abs(closed_load(0, 0)), 0.5 * std::abs(open_load(0, 0)));
  // K1 of the positive-feedback convention has a negative d.c. gain (controllers.md §1.1).
  const LoadedDesign K1 = read_design_file(k1);
  const Eigen::MatrixXcd k10 = frequency_response(K1.system, 0.0);
  EXPECT_LT(k10(0, 0).real(), 0.0);

  // The written U2 is eq. (6.7).
  const LoadedDesign U = read_design_file(u2);
  const double ms = 1600, Ipsi = 1000, k1v = 40e3, c1 = 10e3, l1 = 1.15, l2 = 1.35;
  const std::complex<double> s(0, 2.0);
  const Eigen::MatrixXcd Uw = frequency_response(U.system, 2.0);
  EXPECT_NEAR(std::abs(Uw(0, 0) - ms * l2 / ((c1 * s + k1v) * (l1 + l2))), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(Uw(0, 1) - Ipsi / ((c1 * s + k1v) * (l1 + l2))), 0.0, 1e-9);
}

TEST_F(DesignCli, Errors) {
  const std::string qc = kModels + "quarter_car.urdf";
  const fs::path u2 = dir / "U2.yaml";
  CliRun r = vsim("design structure " + qc + " --road zr --measure zs_ddot,Dx --control u -o " +
                  u2.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("Dx"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(u2));
  r = vsim("design structure " + qc + " --road zr --measure D,zs --control u -o " + u2.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--pivot"), std::string::npos) << r.out;
  // D over zs'' is proper, zs'' over D is not: choosing D for M is refused.
  r = vsim("design structure " + qc + " --road zr --measure zs_ddot,D --pivot D --control u -o " +
           u2.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("improper"), std::string::npos) << r.out;
  ASSERT_EQ(vsim("design structure " + qc + " --road zr --measure zs_ddot,D --control u -o " +
                 u2.string())
                .code,
            0);
  r = vsim("design loopshape --plant " + qc + " --structure " + u2.string() +
           " --control u --weight 10,x/1,8 -o " + (dir / "K1.yaml").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("'x' is not a number"), std::string::npos) << r.out;
  r = vsim("design loopshape --plant " + qc + " --structure " + u2.string() +
           " --control u --weight 1,2,3/1,8 -o " + (dir / "K1.yaml").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("improper"), std::string::npos) << r.out;
  std::ofstream(dir / "bad.yaml") << "vsim_controller: 1\nname: bad\ninputs: [a]\noutputs: "
                                     "[b]\ncontroller: {tf: [[{num: [1], den: [oops]}]]}\n";
  r = vsim("design loopshape --plant " + qc + " --structure " + (dir / "bad.yaml").string() +
           " --control u --weight 1/1 -o " + (dir / "K1.yaml").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("bad.yaml:5"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace vsim::analysis
