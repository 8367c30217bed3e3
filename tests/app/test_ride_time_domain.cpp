// A 200 s time-domain run of the quarter car on ISO 8608 class C at 20 m/s (vsim run with a
// road: section) against vsim ride's figures from the linear model, within the run's
// statistical error (docs/ride.md, "How close the two are").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "csv.hpp"

namespace vsim {
namespace {

namespace fs = std::filesystem;

TEST(RideTimeDomain, TwoHundredSecondsOnClassCAgreeWithVsimRide) {
  const fs::path dir = fs::temp_directory_path() / "vsim_ride_time_domain";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string model = std::string(VSIM_SOURCE_DIR) + "/vehicles/models/quarter_car.urdf";
  {
    std::ofstream f(dir / "ride.yaml");
    // rtol 1e-4: the figures agree with rtol 1e-6 to 1e-4 (docs/ride.md) at a quarter of the cost.
    f << "model: " << model << "\n"
      << "duration: 205\n"
      << "road: {speed: 20, iso8608: {class: C, seed: 1}}\n"
      << "metrics: {from: 5}\n"
      << "output: {dt: 0.002, signals: [zs_ddot, D, Fr]}\n"
      << "solver: {rtol: 1.0e-4, atol: 1.0e-6}\n";
  }
  const std::string run = std::string(VSIM_BINARY) + " run " + (dir / "ride.yaml").string() +
                          " --out " + (dir / "run").string() + " > /dev/null";
  ASSERT_EQ(std::system(run.c_str()), 0) << run;
  const std::string ride = std::string(VSIM_BINARY) + " ride " + model +
                           " --road iso8608:C --speed 20 --outputs zs_ddot,D,Fr -o " +
                           (dir / "ride.json").string() + " > /dev/null";
  ASSERT_EQ(std::system(ride.c_str()), 0) << ride;
  nlohmann::json summary, linear;
  std::ifstream(dir / "run" / "summary.json") >> summary;
  std::ifstream(dir / "ride.json") >> linear;
  const testing::Csv csv = testing::read_csv((dir / "run" / "timeseries.csv").string());

  for (const std::string name : {"zs_ddot", "D", "Fr"}) {
    const double td = summary["signals"][name]["rms"].get<double>();
    const double fd = linear["outputs"][name]["rms"].get<double>();
    // Statistical error of the run's mean square by batch means: 10 batches of 20 s from
    // t = 5 s; the standard error of the mean square is the batches' spread / sqrt(10).
    const int col = csv.column(name);
    std::vector<double> batch(10, 0.0);
    std::vector<int> count(10, 0);
    for (const auto& row : csv.rows) {
      if (row[0] < 5.0) continue;
      const int b = std::min(9, static_cast<int>((row[0] - 5.0) / 20.0));
      batch[static_cast<std::size_t>(b)] +=
          row[static_cast<std::size_t>(col)] * row[static_cast<std::size_t>(col)];
      ++count[static_cast<std::size_t>(b)];
    }
    double mean = 0, var = 0;
    for (int b = 0; b < 10; ++b)
      mean += (batch[static_cast<std::size_t>(b)] /= count[static_cast<std::size_t>(b)]) / 10;
    for (int b = 0; b < 10; ++b) var += std::pow(batch[static_cast<std::size_t>(b)] - mean, 2) / 9;
    const double se_ms = std::sqrt(var / 10);  // of the mean square
    const double se_rms = 0.5 * se_ms / td;    // of the rms (first order)
    EXPECT_NEAR(mean, td * td,
                1e-4 * td * td);  // the summary's rms is these rows' (batch ends aside)
    EXPECT_LT(std::fabs(td - fd), 3 * se_rms)
        << name << ": run " << td << ", vsim ride " << fd << ", standard error " << se_rms;
    // ... and the error estimate is a few percent or less, as the check needs.
    EXPECT_LT(se_rms / fd, 0.05) << name;
  }
  const double wk_td = summary["signals"]["zs_ddot"]["rms_wk"].get<double>();
  const double wk_fd = linear["outputs"]["zs_ddot"]["rms_wk"].get<double>();
  EXPECT_NEAR(wk_td / wk_fd, 1.0, 0.02);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vsim
