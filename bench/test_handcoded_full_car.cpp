// Checks of the hand-coded IDA full-car baseline.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "handcoded_full_car.hpp"

#ifdef VSIM_HANDCODED_HAVE_REFERENCE
#include <Eigen/Dense>

#include "linear_models.hpp"
#endif

namespace vsim::bench {
namespace {

std::map<std::string, double> defaults() {  // Ch. 7 set (spec M5)
  return {{"ms", 1600.0}, {"Itheta", 1000.0}, {"Iphi", 450.0}, {"mf", 50.0}, {"mr", 50.0},
          {"kf", 20e3},   {"kr", 20e3},       {"cf", 5e3},     {"cr", 5e3},  {"ktf", 250e3},
          {"ktr", 250e3}, {"lf", 1.15},       {"lr", 1.35},    {"tf", 0.75}, {"tr", 0.75},
          {"wn", 100.0},  {"delta", 0.7071}};
}

std::map<std::string, double> asymmetric() {
  auto p = defaults();
  p["mr"] = 60.0, p["kr"] = 26e3, p["cr"] = 4e3, p["ktr"] = 270e3, p["tr"] = 0.8;
  return p;
}

TEST(HandcodedTable, PiecewiseLinearWithSteps) {
  const Table tab{{{0.0, 0.0}, {1.0, 2.0}, {1.0, 5.0}, {3.0, 1.0}}};
  EXPECT_DOUBLE_EQ(tab.at(-1.0), 0.0);  // hold first value
  EXPECT_DOUBLE_EQ(tab.at(0.5), 1.0);
  EXPECT_DOUBLE_EQ(tab.at(1.0), 5.0);  // right-continuous at the jump
  EXPECT_DOUBLE_EQ(tab.left_limit(1.0), 2.0);
  EXPECT_DOUBLE_EQ(tab.at(2.0), 3.0);
  EXPECT_DOUBLE_EQ(tab.at(3.0), 1.0);
  EXPECT_DOUBLE_EQ(tab.at(10.0), 1.0);  // hold last value
  EXPECT_DOUBLE_EQ(tab.left_limit(10.0), 1.0);
  EXPECT_DOUBLE_EQ(tab.left_limit(0.0), 0.0);
  EXPECT_DOUBLE_EQ(Table{}.at(1.0), 0.0);
  const Table step_at_end{{{0.0, 1.0}, {2.0, 1.0}, {2.0, 4.0}}};
  EXPECT_DOUBLE_EQ(step_at_end.at(2.0), 4.0);
  EXPECT_DOUBLE_EQ(step_at_end.left_limit(2.0), 1.0);
}

// Static equilibrium under Fs alone. Left-right symmetry gives equal loads per axle; vertical and
// pitch balance (M5 bounce and pitch equations): 2 up_f + 2 up_r = Fs, lf up_f = lr up_r. Each
// corner moves by up (1/k + 1/kt) (spring and tyre in series), and c_f = zs - lf ztheta, c_r = zs +
// lr ztheta, so
//   zs = Fs (lr^2 kap_f + lf^2 kap_r) / (2 L^2),  ztheta = Fs (lf kap_r - lr kap_f) / (2 L^2).
// (Up-positive: an upward Fs = +1000 N raises the body; lf = lr, equal corners give Fs kap / 4.)
void check_static(const std::map<std::string, double>& p, double t_step) {
  const double Fs = 1000.0;
  HandcodedInputs in;
  in.tables["Fs"] =
      t_step > 0.0 ? Table{{{0.0, 0.0}, {t_step, 0.0}, {t_step, Fs}}} : Table{{{0.0, Fs}}};
  const HandcodedResult r = run_handcoded_full_car(p, in, 15.0 + t_step, 1e-8, 1e-12, 0.5);
  const double lf = p.at("lf"), lr = p.at("lr"), L = lf + lr;
  const double kapf = 1.0 / p.at("kf") + 1.0 / p.at("ktf");
  const double kapr = 1.0 / p.at("kr") + 1.0 / p.at("ktr");
  const double zs = Fs * (lr * lr * kapf + lf * lf * kapr) / (2.0 * L * L);
  const double zth = Fs * (lf * kapr - lr * kapf) / (2.0 * L * L);
  EXPECT_NEAR(r.final_zs, zs, 1e-6 * std::abs(zs));
  EXPECT_NEAR(r.final_ztheta, zth, 1e-6 * std::abs(zth));
  EXPECT_NEAR(r.final_zphi, 0.0, 1e-12);
  EXPECT_GT(r.steps, 0);
  EXPECT_GT(r.residual_evals, r.steps);
  EXPECT_GT(r.jac_evals, 0);
  ASSERT_EQ(r.times.size(), r.zs_ztheta_zphi.size());
  EXPECT_EQ(r.times.size(), static_cast<std::size_t>(std::lround((15.0 + t_step) / 0.5)) + 1);
  EXPECT_DOUBLE_EQ(r.times.back(), 15.0 + t_step);
  EXPECT_DOUBLE_EQ(r.zs_ztheta_zphi.back()[0], r.final_zs);
}

TEST(HandcodedFullCar, StaticDeflectionUnderFs) { check_static(defaults(), 0.0); }
TEST(HandcodedFullCar, StaticDeflectionUnderDelayedFs) { check_static(defaults(), 0.5); }
TEST(HandcodedFullCar, StaticDeflectionUnderFsAsymmetric) { check_static(asymmetric(), 0.0); }

TEST(HandcodedFullCar, ZeroInputStaysAtRest) {
  const HandcodedResult r = run_handcoded_full_car(defaults(), {}, 1.0, 1e-6, 1e-10, 0.1);
  EXPECT_EQ(r.times.size(), 11u);
  EXPECT_EQ(r.final_zs, 0.0);
}

TEST(HandcodedFullCar, Errors) {
  HandcodedInputs bad;
  bad.tables["zr5"] = Table{{{0.0, 1.0}}};
  EXPECT_THROW(run_handcoded_full_car(defaults(), bad, 1.0, 1e-6, 1e-8, 0.1),
               std::invalid_argument);
  auto p = defaults();
  p.erase("Iphi");
  EXPECT_THROW(run_handcoded_full_car(p, {}, 1.0, 1e-6, 1e-8, 0.1), std::invalid_argument);
  try {
    run_handcoded_full_car(defaults(), {}, 1.0, -1.0, 1e-8, 0.1);
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("IDASStolerances"), std::string::npos) << e.what();
  }
}

#ifdef VSIM_HANDCODED_HAVE_REFERENCE
// Trajectory against the reference model (same state order) integrated by fixed-step RK4 over
// the same input segments, with steps, ramps and holds in several inputs.
TEST(HandcodedFullCar, MatchesReferenceTrajectory) {
  const auto p = asymmetric();
  HandcodedInputs in;
  in.tables["zr1"] = Table{{{0.0, 0.0}, {0.2, 0.0}, {0.2, 0.01}, {0.6, 0.01}, {0.8, -0.02}}};
  in.tables["zr4"] = Table{{{0.1, 0.0}, {0.5, 0.015}}};
  in.tables["u3"] = Table{{{0.35, 0.0}, {0.35, 0.005}}};
  in.tables["Tphi"] = Table{{{0.0, 200.0}, {1.0, -100.0}}};
  in.tables["Ttheta"] = Table{{{0.3, 0.0}, {0.3, 150.0}, {0.9, 150.0}, {0.9, 0.0}}};
  const double t_end = 1.5, dt = 0.05;
  const HandcodedResult r = run_handcoded_full_car(p, in, t_end, 1e-10, 1e-14, dt);

  vsim::reference::Params rp(p.begin(), p.end());
  const vsim::reference::LinearModel m = vsim::reference::full_car(rp);
  ASSERT_EQ(m.A.rows(), 22);
  std::vector<double> ends = {0.1, 0.2, 0.3, 0.35, 0.5, 0.6, 0.8, 0.9, 1.0, t_end};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(22);
  const int steps_per_out = 500;  // h = 1e-4
  const double h = dt / steps_per_out;
  double ta = 0.0;
  std::size_t seg = 0;
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 1; k < r.times.size(); ++k) {
    for (int s = 0; s < steps_per_out; ++s) {
      const double t0 = (static_cast<double>(k - 1) * steps_per_out + s) * h;
      while (t0 + 0.5 * h > ends[seg]) ta = ends[seg++];
      const double tb = ends[seg];
      auto w = [&](double t) {
        Eigen::VectorXd v = Eigen::VectorXd::Zero(11);
        for (const auto& [name, tab] : in.tables) {
          const double wa = tab.at(ta), wb = tab.left_limit(tb);
          v[m.input_index(name)] = wa + (wb - wa) * (t - ta) / (tb - ta);
        }
        return v;
      };
      auto f = [&](double t, const Eigen::VectorXd& z) -> Eigen::VectorXd {
        return m.A * z + m.B * w(t);
      };
      const Eigen::VectorXd k1 = f(t0, x), k2 = f(t0 + h / 2, x + h / 2 * k1),
                            k3 = f(t0 + h / 2, x + h / 2 * k2), k4 = f(t0 + h, x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(r.zs_ztheta_zphi[k][static_cast<std::size_t>(c)] - x[c]));
      scale = std::max(scale, std::abs(x[c]));
    }
  }
  EXPECT_GT(scale, 1e-3);
  EXPECT_LT(worst, 1e-6 * scale) << "worst " << worst << " scale " << scale;
}
#endif

}  // namespace
}  // namespace vsim::bench
