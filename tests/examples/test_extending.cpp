// The worked example of docs/extending.md (examples/extending/): the bump stop's law, energy
// and Newton-matrix terms against closed forms and central differences, its reader's errors,
// the example program's contact time against the closed form, and the doc's quotes against
// the files they quote.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>

#include "bump_stop.hpp"
#include "vsim/core/dae.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
namespace vehicles = vsim::vehicles;

const std::string kDir = std::string(VSIM_SOURCE_DIR) + "/examples/extending";

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

vehicles::LoadOptions with_bump_stop() {
  vehicles::LoadOptions o;
  o.elements.push_back(bump_stop::element_kind());
  return o;
}

vehicles::Vehicle drop_model() {
  return vehicles::load_vehicle(kDir + "/drop.urdf", with_bump_stop());
}

// y = [q, v] of the drop model with the puck at z (the stop engages below z = -0.05).
Eigen::VectorXd state(const vsim::core::Model& m, double z, double v) {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m.ny());
  y[m.find_dof("z")] = z;
  y[m.nv() + m.find_dof("z")] = v;
  return y;
}

TEST(ExtendingBumpStop, ForceAndEnergyAreTheClosedForm) {
  const auto v = drop_model();
  const auto& m = *v.model;
  const auto& stop = *m.elements.at(static_cast<std::size_t>(m.find_element("stop")));
  vsim::core::MultibodyDae dae(m);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(0);
  for (double z : {0.0, -0.04, -0.05, -0.06, -0.08}) {
    const Eigen::VectorXd y = state(m, z, 0.0);
    dae.kinematics(y.data());
    const double x = 0.15 + z, c = std::max(0.0, 0.1 - x);
    EXPECT_NEAR(stop.potential_energy(m, dae.data(), nullptr), 0.5 * 2.0e4 * c * c, 1e-12) << z;
    std::array<double, 2> values{};
    dae.data().f_ext.assign(m.bodies.size(), vsim::core::Vec6::Zero());
    stop.evaluate(m, dae.data(), nullptr, u, nullptr, values.data());
    EXPECT_NEAR(values[0], 2.0e4 * c, 1e-9) << z;
    EXPECT_NEAR(values[1], x, 1e-15) << z;
    EXPECT_NEAR(dae.data().f_ext[0].tail<3>().z(), 2.0e4 * c, 1e-9) << z;  // pushes the puck up
  }
}

TEST(ExtendingBumpStop, NewtonMatrixIsTheCentralDifferenceOfTheResidual) {
  const auto v = drop_model();
  const auto& m = *v.model;
  vsim::core::MultibodyDae dae(m);
  const int n = dae.size();
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(0);
  const Eigen::VectorXd y = state(m, -0.07, -0.3);
  const Eigen::VectorXd yp = Eigen::VectorXd::Constant(n, 0.2);
  const double cj = 250.0;
  Eigen::MatrixXd J(n, n), Jc(n, n);
  dae.jacobian(y.data(), yp.data(), u, cj, J.data());
  Eigen::VectorXd rp(n), rm(n);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6;
    Eigen::VectorXd a = y, b = y, ap = yp, bp = yp;
    a[j] += h;
    b[j] -= h;
    ap[j] += cj * h;
    bp[j] -= cj * h;
    dae.residual(a.data(), ap.data(), u, rp.data());
    dae.residual(b.data(), bp.data(), u, rm.data());
    Jc.col(j) = (rp - rm) / (2 * h);
  }
  // One vertical slide: the dropped term f dG/dq vanishes, so the matrix is exact.
  EXPECT_LT((J - Jc).cwiseAbs().maxCoeff(), 1e-6 * Jc.cwiseAbs().maxCoeff()) << J << "\n" << Jc;
}

TEST(ExtendingBumpStop, ReaderErrorsNameFileLineAndElement) {
  std::string xml = slurp(kDir + "/drop.urdf");
  const std::string bad = std::regex_replace(xml, std::regex(" clearance=\"0.1\""), "");
  try {
    vehicles::load_vehicle_from_string(bad, "drop.urdf", with_bump_stop());
    FAIL() << "no error";
  } catch (const vehicles::LoadError& e) {
    const std::string before = bad.substr(0, bad.find("<vsim:bump_stop"));
    const auto line = 1 + std::count(before.begin(), before.end(), '\n');
    EXPECT_THAT(e.what(), StartsWith("drop.urdf:" + std::to_string(line) +
                                     ": <vsim:bump_stop name=\"stop\">: attribute 'clearance': "
                                     "expected a number, but it is missing"));
  }
  // Without the program's row the element is unknown, and the list the loader writes has no
  // vsim:bump_stop; with it, the list ends with it.
  try {
    vehicles::load_vehicle_from_string(xml, "drop.urdf");
    FAIL() << "no error";
  } catch (const vehicles::LoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown vsim element; expected one of vsim:parameter,"));
    EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("vsim:bump_stop,")));
  }
  const std::string unknown =
      std::regex_replace(xml, std::regex("<vsim:gravity"), "<vsim:gravitation");
  try {
    vehicles::load_vehicle_from_string(unknown, "drop.urdf", with_bump_stop());
    FAIL() << "no error";
  } catch (const vehicles::LoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vsim:output, vsim:description, vsim:bump_stop"));
  }
  vehicles::LoadOptions twice = with_bump_stop();
  twice.elements.push_back({"strut", bump_stop::read_bump_stop});
  EXPECT_THROW(vehicles::load_vehicle_from_string(xml, "drop.urdf", twice), vehicles::LoadError);
}

TEST(ExtendingBumpStop, TheProgramsContactTimeIsTheClosedForm) {
  // The test's own closed form: on the stop the puck is a mass-spring oscillator about its
  // loaded rest position; it leaves the stop where it met it, with the speed it came with.
  const double m = 2.0, k = 2.0e4, g = 9.81, gap = 0.05;
  const double w = std::sqrt(k / m), delta = m * g / k, v0 = std::sqrt(2 * g * gap);
  const double A = std::sqrt(delta * delta + v0 * v0 / (w * w));
  const double contact = (std::numbers::pi + 2 * std::asin(delta / A)) / w;

  FILE* p = popen((std::string(VSIM_EXTENDING_BINARY) + " 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  std::array<char, 256> buf{};
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  ASSERT_EQ(pclose(p), 0) << out;
  std::smatch t, apex;
  ASSERT_TRUE(std::regex_search(out, t, std::regex(R"(contact time +([0-9.e+-]+) s)"))) << out;
  ASSERT_TRUE(std::regex_search(out, apex, std::regex(R"(rebound apex +([0-9.e+-]+) m)"))) << out;
  EXPECT_NEAR(std::stod(t[1]), contact, 1e-6 * contact) << out;
  EXPECT_LT(std::fabs(std::stod(apex[1])), 1e-6) << out;  // conservative: back to z = 0
}

TEST(ExtendingBumpStop, TheDocQuotesTheExampleFiles) {
  const std::string doc = slurp(std::string(VSIM_SOURCE_DIR) + "/docs/extending.md");
  int quoted = 0;
  for (const char* file : {"bump_stop.hpp", "drop.cpp", "drop.urdf"}) {
    const std::string text = slurp(kDir + "/" + file);
    const std::regex part(R"((?://|<!--) doc: begin (\w+)[^\n]*\n([\s\S]*?)[^\n]*doc: end \1)");
    for (std::sregex_iterator it(text.begin(), text.end(), part), end; it != end; ++it) {
      EXPECT_NE(doc.find((*it)[2].str()), std::string::npos)
          << "docs/extending.md should quote part '" << (*it)[1] << "' of " << file
          << " as it is:\n"
          << (*it)[2];
      ++quoted;
    }
  }
  EXPECT_EQ(quoted, 4);
}

}  // namespace
