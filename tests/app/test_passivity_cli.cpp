// vsim passivity against the closed-form mixed immittance of the quarter car (spec M1).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>

#include <Eigen/Eigenvalues>

#include "csv.hpp"

namespace vsim {
namespace {

namespace fs = std::filesystem;
using C = std::complex<double>;

// G of spec models.md M1 with parameters (ks, cs): [s zs; Fr] = G [Fs; s zr].
Eigen::Matrix2cd quarter_car_G(double ks, double cs, double w) {
  const double ms = 250, mu = 35, kt = 150e3;
  const C s(0, w);
  const C P4 = ms * mu * std::pow(s, 4) + (ms + mu) * cs * std::pow(s, 3) +
               (ms * kt + (ms + mu) * ks) * s * s + kt * cs * s + kt * ks;
  Eigen::Matrix2cd G;
  G(0, 0) = (mu * std::pow(s, 3) + cs * s * s + (ks + kt) * s) / P4;
  G(0, 1) = kt * (cs * s + ks) / P4;
  G(1, 0) = -kt * (cs * s + ks) / P4;
  G(1, 1) = kt * s * (ms * mu * s * s + (ms + mu) * cs * s + (ms + mu) * ks) / P4;
  return G;
}

TEST(PassivityCli, QuarterCarEigenvaluesMatchTheClosedFormImmittance) {
  const fs::path out = fs::temp_directory_path() / "vsim_passivity_qc.csv";
  const std::string spec = std::string(VSIM_SOURCE_DIR) + "/scenarios/passivity/quarter_car.yaml";
  const std::string cmd = std::string(VSIM_BINARY) + " passivity " + spec + " -o " + out.string() +
                          " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const testing::Csv csv = testing::read_csv(out.string());
  ASSERT_EQ(csv.rows.size(), 100u);
  double worst = 0, most_negative = 0;
  for (const auto& r : csv.rows) {
    const double w = r[0];
    // Load column from the hard set, road column from the soft set (analysis.md §2.2).
    const Eigen::Matrix2cd Gh = quarter_car_G(120e3, 40e3, w), Gs = quarter_car_G(12e3, 4e3, w);
    const C G11 = Gh(0, 0), G21 = Gh(1, 0), G12 = Gs(0, 1), G22 = Gs(1, 1);
    Eigen::Matrix2cd Y;
    Y << 1.0 / G11, -G12 / G11, G21 / G11, G22 - G21 * G12 / G11;
    const Eigen::Matrix2cd H = Y + Y.adjoint();
    const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2cd>(H).eigenvalues();
    for (int k = 0; k < 2; ++k)
      worst = std::max(worst, std::fabs(r[1 + k] - ev[k]) / ev.cwiseAbs().maxCoeff());
    most_negative = std::min(most_negative, ev[0]);
  }
  EXPECT_LT(worst, 1e-7);
  // The thesis's conclusion (Fig. 2.3): not positive real, so a passive suspension cannot be
  // hard to the load and soft to the road at once.
  EXPECT_LT(most_negative, 0.0);
  fs::remove(out);
}

}  // namespace
}  // namespace vsim
