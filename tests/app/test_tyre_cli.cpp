// vsim tyre end to end: the CSV's header and values against hand evaluations of the formulas,
// the plot, and the usage and file errors with their exit codes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "csv.hpp"

namespace vsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("vsim_tyre_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

int vsim(const std::string& args, const fs::path& out, const fs::path& err) {
  const std::string cmd =
      std::string(VSIM_BINARY) + " " + args + " > " + out.string() + " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

const std::string kExample = std::string(VSIM_SOURCE_DIR) + "/tyres/data/example_205_60R15.tir";

// The thesis's formula in kN and percent (spec tyres.md §5.1).
double mf1987_by_hand(double fz, double kappa) {
  const double F = fz / 1000.0, k = 100.0 * kappa;
  const double D = -21.3 * F * F + 1144.0 * F;
  const double B = (49.6 * F * F + 226.0 * F) * std::exp(-0.069 * F) / (1.65 * D);
  const double E = -0.006 * F * F + 0.056 * F + 0.486;
  const double phi = (1.0 - E) * k + (E / B) * std::atan(B * k);
  return D * std::sin(1.65 * std::atan(B * phi));
}

TEST(TyreCli, Mf1987CsvHeaderAndValues) {
  TempDir t;
  const fs::path csv = t.path / "c.csv";
  ASSERT_EQ(vsim("tyre mf1987 --fz 4730,2000 --slip -0.2:0.2:0.05 -o " + csv.string(),
                 t.path / "out", t.path / "err"),
            0)
      << slurp(t.path / "err");
  EXPECT_FALSE(fs::exists(csv.string() + ".partial"));
  std::ifstream f(csv);
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header, "fz,slip,slip_angle,fx,fy,mz");
  const testing::Csv c = testing::read_csv(csv.string());
  ASSERT_EQ(c.rows.size(), 2u * 9u);
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const auto& r = c.rows[i];
    EXPECT_EQ(r[0], i < 9 ? 4730.0 : 2000.0);
    EXPECT_NEAR(r[1], -0.2 + 0.05 * static_cast<double>(i % 9), 1e-12);  // ratio, TO included
    EXPECT_EQ(r[2], 0.0);
    EXPECT_NEAR(r[3], mf1987_by_hand(r[0], r[1]), 1e-6 * 5000.0);
    EXPECT_EQ(r[4], 0.0);
    EXPECT_EQ(r[5], 0.0);
  }
}

TEST(TyreCli, TirToStandardOutput) {
  TempDir t;
  ASSERT_EQ(vsim("tyre " + kExample + " --fz 3000 --slip 0 --slip-angle 0.05,-0.05", t.path / "out",
                 t.path / "err"),
            0)
      << slurp(t.path / "err");
  const testing::Csv c = testing::read_csv((t.path / "out").string());
  ASSERT_EQ(c.rows.size(), 2u);
  // Fz = 3000 N, alpha = 0.05 rad: the point computed by hand in tests/tyres.
  EXPECT_NEAR(c.rows[0][2], 0.05, 1e-15);
  EXPECT_NEAR(c.rows[0][4], -1668.048343, 1e-5);
  EXPECT_NEAR(c.rows[0][5], 24.4153447, 1e-6);
  EXPECT_GT(c.rows[1][4], 0.0);  // the other side
}

TEST(TyreCli, Plot) {
  TempDir t;
  const fs::path png = t.path / "p.png";
  ASSERT_EQ(vsim("tyre " + kExample +
                     " --fz 2000,4000 --slip -0.3:0.3:0.01 --slip-angle 0,0.05 "
                     "--plot " +
                     png.string(),
                 t.path / "out", t.path / "err"),
            0)
      << slurp(t.path / "err");
  const std::string img = slurp(png);
  ASSERT_GT(img.size(), 1000u);
  EXPECT_EQ(img.substr(1, 3), "PNG");
  EXPECT_FALSE(fs::exists(png.string() + ".partial"));
}

TEST(TyreCli, UsageErrorsExitTwoWithOneLine) {
  TempDir t;
  for (const std::string args :
       {"tyre mf1987 --slip 0", "tyre mf1987 --fz 4000", "tyre mf1987 --fz 4000 --slip 0:1",
        "tyre mf1987 --fz 4000 --slip 0:1:0", "tyre mf1987 --fz 4000 --slip 1:0:0.1",
        "tyre mf1987 --fz 4000 --slip 0:1:1e-9", "tyre mf1987 --fz 40x0 --slip 0",
        "tyre mf1987 --fz 4000 --slip 0, ", "tyre mf1987 --fz 4000 --slip 0 --slip-angle a"}) {
    EXPECT_EQ(vsim(args, t.path / "out", t.path / "err"), 2) << args;
    const std::string err = slurp(t.path / "err");
    EXPECT_THAT(err, HasSubstr("vsim: error: ")) << args;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << args << ": " << err;
  }
}

TEST(TyreCli, TyreErrorsExitOne) {
  TempDir t;
  EXPECT_EQ(vsim("tyre mf1988 --fz 4000 --slip 0", t.path / "out", t.path / "err"), 1);
  EXPECT_THAT(slurp(t.path / "err"), HasSubstr("unknown tyre 'mf1988'"));
  const fs::path bad = t.path / "bad.tir";
  std::ofstream(bad) << "[MODEL]\nFITTYP = 61\n[UNITS]\nLENGTH = 'mm'\n";
  const fs::path csv = t.path / "c.csv";
  EXPECT_EQ(vsim("tyre " + bad.string() + " --fz 4000 --slip 0 -o " + csv.string(), t.path / "out",
                 t.path / "err"),
            1);
  EXPECT_THAT(slurp(t.path / "err"), HasSubstr(bad.string() + ":4: key 'LENGTH' in [UNITS]"));
  EXPECT_FALSE(fs::exists(csv));
}

}  // namespace
}  // namespace vsim
