// The Magic Formula characteristic against an independent evaluation: tables of MFeval 4.0
// (M. Furlan's MATLAB implementation of MF 5.2/6.1/6.2, validated against TNO MF-Tyre), run
// under GNU Octave on public .tir files. tests/tyres/data/README.md says where the files and
// the tables come from. Every quantity agrees to 1e-6 of its peak over the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "vsim/tyres/magic_formula.hpp"
#include "vsim/tyres/tir.hpp"
#include "vsim/tyres/tyre.hpp"

namespace {

using vsim::tyres::MagicFormulaTyre;
using vsim::tyres::SlipInput;
using vsim::tyres::TyreForces;
using vsim::tyres::TyreOptions;

const std::string kData = std::string(VSIM_SOURCE_DIR) + "/tests/tyres/data/";

struct Row {
  std::string limits, alpha_star;
  double fz, kappa, alpha, gamma, pressure, vx;
  std::array<double, 5> ref;  // fx, fy, mx, my, mz
};

std::vector<Row> read_table(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "limits,alpha_star,fz,kappa,alpha,gamma,pressure,vx,fx,fy,mx,my,mz");
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    EXPECT_EQ(f.size(), 13u) << line;
    if (f.size() != 13u) continue;
    Row r;
    r.limits = f[0];
    r.alpha_star = f[1];
    r.fz = std::stod(f[2]);
    r.kappa = std::stod(f[3]);
    r.alpha = std::stod(f[4]);
    r.gamma = std::stod(f[5]);
    r.pressure = std::stod(f[6]);
    r.vx = std::stod(f[7]);
    for (int i = 0; i < 5; ++i)
      r.ref[static_cast<std::size_t>(i)] = std::stod(f[8 + static_cast<std::size_t>(i)]);
    rows.push_back(r);
  }
  return rows;
}

// Compares every row of <name>.mfeval.csv with vsim's evaluation of <name>.tir.
void compare(const std::string& name) {
  const std::vector<Row> rows = read_table(kData + name + ".mfeval.csv");
  ASSERT_GT(rows.size(), 100u);
  const vsim::tyres::TirFile file = vsim::tyres::read_tir(kData + name + ".tir");
  std::map<std::string, std::unique_ptr<MagicFormulaTyre>> tyres;
  std::array<double, 5> peak{}, worst{};
  std::vector<std::array<double, 5>> got;
  for (const Row& r : rows) {
    TyreOptions o;
    o.limits = r.limits;
    o.alpha_star = r.alpha_star;
    o.pressure = r.pressure;
    const std::string key = r.limits + r.alpha_star + std::to_string(r.pressure);
    auto& t = tyres[key];
    if (!t) t = std::make_unique<MagicFormulaTyre>(file, o);
    SlipInput in;
    in.fz = r.fz;
    in.kappa = r.kappa;
    in.alpha = r.alpha;
    in.gamma = r.gamma;
    in.vx = r.vx;
    const TyreForces f = t->forces(in);
    got.push_back({f.fx, f.fy, f.mx, f.my, f.mz});
    for (std::size_t i = 0; i < 5; ++i) peak[i] = std::max(peak[i], std::abs(r.ref[i]));
  }
  const char* names[] = {"fx", "fy", "mx", "my", "mz"};
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (std::size_t i = 0; i < 5; ++i) {
      const double err = std::abs(got[k][i] - rows[k].ref[i]);
      worst[i] = std::max(worst[i], err / std::max(peak[i], 1e-300));
      EXPECT_LE(err, 1e-6 * peak[i])
          << name << " " << names[i] << " at fz " << rows[k].fz << " kappa " << rows[k].kappa
          << " alpha " << rows[k].alpha << " gamma " << rows[k].gamma << " pressure "
          << rows[k].pressure << " limits " << rows[k].limits << " alpha_star "
          << rows[k].alpha_star << ": vsim " << got[k][i] << ", MFeval " << rows[k].ref[i];
    }
  for (std::size_t i = 0; i < 5; ++i)
    std::printf("%s %s: worst error %.3g of the peak %.6g\n", name.c_str(), names[i], worst[i],
                peak[i]);
  // The pressure as an input of each evaluation (SlipInput::pressure, what the tyre element's
  // pressure_change uses) gives what the pressure option gives, also for the slip stiffnesses
  // and relaxation lengths.
  std::map<std::string, std::unique_ptr<MagicFormulaTyre>> own;
  int n_input = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    if (!(r.pressure > 0.0)) continue;
    auto& t = own[r.limits + r.alpha_star];
    if (!t) {
      TyreOptions o;
      o.limits = r.limits;
      o.alpha_star = r.alpha_star;
      t = std::make_unique<MagicFormulaTyre>(file, o);
    }
    SlipInput in;
    in.fz = r.fz;
    in.kappa = r.kappa;
    in.alpha = r.alpha;
    in.gamma = r.gamma;
    in.vx = r.vx;
    in.pressure = r.pressure;
    const TyreForces f = t->forces(in);
    EXPECT_EQ(f.fx, got[k][0]);
    EXPECT_EQ(f.fy, got[k][1]);
    EXPECT_EQ(f.mx, got[k][2]);
    EXPECT_EQ(f.my, got[k][3]);
    EXPECT_EQ(f.mz, got[k][4]);
    const auto& fixed = *tyres[r.limits + r.alpha_star + std::to_string(r.pressure)];
    EXPECT_DOUBLE_EQ(t->cornering_stiffness(r.fz, r.pressure), fixed.cornering_stiffness(r.fz));
    EXPECT_DOUBLE_EQ(t->longitudinal_slip_stiffness(r.fz, r.pressure),
                     fixed.longitudinal_slip_stiffness(r.fz));
    EXPECT_DOUBLE_EQ(t->relaxation_length_x(r.fz, r.pressure), fixed.relaxation_length_x(r.fz));
    EXPECT_DOUBLE_EQ(t->relaxation_length_y(r.fz, r.pressure), fixed.relaxation_length_y(r.fz));
    ++n_input;
  }
  if (!own.empty()) {
    EXPECT_GT(n_input, 100);  // MF 6.x tables (MF 5.2 files have no pressure)
  }
  // limits = warn clips as clip does (and says so on standard error).
  std::map<double, std::unique_ptr<MagicFormulaTyre>> warn;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].limits != "clip" || rows[k].alpha_star != "plain") continue;
    auto& t = warn[rows[k].pressure];
    if (!t) {
      TyreOptions o;
      o.limits = "warn";
      o.pressure = rows[k].pressure;
      t = std::make_unique<MagicFormulaTyre>(file, o);
    }
    SlipInput in;
    in.fz = rows[k].fz;
    in.kappa = rows[k].kappa;
    in.alpha = rows[k].alpha;
    in.gamma = rows[k].gamma;
    in.vx = rows[k].vx;
    const TyreForces f = t->forces(in);
    EXPECT_EQ(f.fx, got[k][0]);
    EXPECT_EQ(f.mz, got[k][4]);
  }
}

TEST(MfevalReference, Mf61) {
  compare("MFeval_MagicFormula61");
}
TEST(MfevalReference, Mf62) {
  compare("MFeval_MagicFormula62");
}
TEST(MfevalReference, Mf61ReferenceTyreOfTheBook) {
  compare("OpenTire_reference_tire_tvd3");
}
TEST(MfevalReference, Mf52) {
  compare("MFeval_MagicFormula52");
}
TEST(MfevalReference, Pac2002WithoutFittyp) {
  compare("Chrono_HMMWV_Pac02Tire");
}

// Every collected file loads unedited (with its accepted-not-modelled warning at most).
TEST(MfevalReference, EveryCollectedFileLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kData)) {
    if (e.path().extension() != ".tir") continue;
    ++n;
    std::unique_ptr<vsim::tyres::TyreModel> t;
    EXPECT_NO_THROW(t = vsim::tyres::make_tyre(e.path().string())) << e.path();
    if (!t) continue;
    SlipInput in;
    in.fz = 3000.0;
    in.kappa = 0.05;
    in.alpha = 0.05;
    in.vx = 10.0;
    const TyreForces f = t->forces(in);
    EXPECT_TRUE(std::isfinite(f.fx) && std::isfinite(f.fy) && std::isfinite(f.mz) &&
                std::isfinite(f.mx) && std::isfinite(f.my))
        << e.path();
  }
  EXPECT_GE(n, 4);
}

// A file of another tyre model (Harty's TYR501, OpenTire/Sandbox "Harty Fortran/tg2.tir") is
// refused with one line that says so.
TEST(MfevalReference, OtherTyreModelsAreRefusedWithOneReason) {
  const std::string path = kData + "refused/Harty_tg2_TYR501.tir";
  try {
    vsim::tyres::make_tyre(path);
    ADD_FAILURE() << "loaded";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m, path +
                     ": not a Magic Formula property file: it has no [MODEL] FITTYP and no "
                     "[LONGITUDINAL_COEFFICIENTS] or [LATERAL_COEFFICIENTS] (PROPERTY_FILE_FORMAT "
                     "'USER', FUNCTION_NAME 'HTire501_2013::TYR501'); vsim reads MF 5.2 / PAC2002, "
                     "6.1 and 6.2 files");
  }
}

}  // namespace
