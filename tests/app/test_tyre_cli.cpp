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
  EXPECT_EQ(header, "fz,slip,slip_angle,fx,fy,mz,mx,my");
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
    EXPECT_EQ(r[6], 0.0);
    EXPECT_EQ(r[7], 0.0);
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
  // Fz = 3000 N, alpha = 0.05 rad: the point computed by hand in tests/tyres. MFeval 4.0's
  // values (MF-Tyre's equations; the book's alpha* = tan alpha gave -1668.048343, 24.4153447),
  // its mz at vx = 1e6 m/s, where its guard cos(alpha') = vx / (Vc + 1e-6) is exact to 1e-12
  // (vsim has no such guard, so its mz does not depend on |vx|; at MFeval's vx = 10 m/s the
  // guard alone moves mz by 3e-6 N m).
  EXPECT_NEAR(c.rows[0][2], 0.05, 1e-15);
  EXPECT_NEAR(c.rows[0][4], -1666.909378672201, 1e-5);
  EXPECT_NEAR(c.rows[0][5], 24.40170286393254, 1e-6);
  EXPECT_GT(c.rows[1][4], 0.0);  // the other side
}

// The options of a .tir tyre, the Mx/My columns and --check.
TEST(TyreCli, OptionsMomentsAndCheck) {
  TempDir t;
  const std::string file =
      std::string(VSIM_SOURCE_DIR) + "/tests/tyres/data/MFeval_MagicFormula61.tir";
  ASSERT_EQ(vsim("tyre " + file +
                     " --fz 6752,20000 --slip 0.05 --slip-angle 0.05 --camber 0.05 --speed 16 "
                     "--pressure 221000 --check",
                 t.path / "out", t.path / "err"),
            0)
      << slurp(t.path / "err");
  const testing::Csv c = testing::read_csv((t.path / "out").string());
  ASSERT_EQ(c.rows.size(), 2u);
  ASSERT_EQ(c.rows[0].size(), 8u);
  EXPECT_NE(c.rows[0][6], 0.0);  // mx
  EXPECT_LT(c.rows[0][7], 0.0);  // my: rolling resistance opposes forward rolling
  const std::string err = slurp(t.path / "err");
  EXPECT_THAT(err, HasSubstr("warning: accepted, not modelled by vsim:"));
  EXPECT_THAT(err, HasSubstr("Magic Formula 6.1"));
  EXPECT_THAT(err, HasSubstr("pressure: 221000 Pa"));
  EXPECT_THAT(err, HasSubstr("would clip at fz 20000"));
  EXPECT_THAT(err, HasSubstr("fz 20000 > FZMAX 18000"));
  // Turn slip is refused; an unknown option value is a usage error.
  EXPECT_EQ(
      vsim("tyre " + file + " --fz 4000 --slip 0 --turn-slip", t.path / "out", t.path / "err"), 1);
  EXPECT_THAT(slurp(t.path / "err"), HasSubstr("turn slip is not modelled"));
  EXPECT_EQ(
      vsim("tyre " + file + " --fz 4000 --slip 0 --limits maybe", t.path / "out", t.path / "err"),
      2);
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
