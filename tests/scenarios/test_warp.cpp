// The warp scenarios (scenarios/files/*_warp.yaml, issue 19): a diagonal road twist of
// amplitude a (zr1 = zr4 = a, zr2 = zr3 = -a, so (zr)warp = a). Ch. 7.3.3 designs the warp loop
// so that the closed-loop d.c. gain (zr)warp -> (zu)warp is 1: at rest the active car's wheels
// follow the twist and its body stays level. The passive linear full car's wheels follow
// kt / (ks + kt) of it (the warp quarter car of spec models.md M5: ks = 2 (kf + kr),
// kt = 2 (ktf + ktr)), its body level too (equal front and rear roll stiffness).
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "vsim/core/dae.hpp"
#include "vsim/core/equilibrium.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/core/signal.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace {

using namespace vsim;

// (zu)warp = (tr rho_f - tf rho_r) / (tf + tr), rho_f = (zu1 - zu2) / 2, rho_r = (zu3 - zu4) / 2
// (thesis 7.10, 7.14), from the corners' final values; tf = tr.
double zu_warp(const std::map<std::string, scenarios::SignalSummary>& s) {
  const double rho_f = (s.at("zu1").final - s.at("zu2").final) / 2;
  const double rho_r = (s.at("zu3").final - s.at("zu4").final) / 2;
  return (rho_f - rho_r) / 2;
}

std::map<std::string, scenarios::SignalSummary> run(const std::string& file, bool passive) {
  auto sc = scenarios::load_scenario(std::string(VSIM_SOURCE_DIR) + "/scenarios/files/" + file);
  if (passive) sc.controller.clear();  // the compare run: controller none
  scenarios::RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() /
              ("vsim_warp_" + std::to_string(::getpid()) + "_" + sc.name);
  o.quiet = true;
  const auto r = scenarios::run_scenario(sc, o);
  std::filesystem::remove_all(o.out_dir);
  std::map<std::string, scenarios::SignalSummary> out;
  for (const auto& s : r.signals) out[s.name] = s;
  return out;
}

TEST(Warp, FullCarActiveWarpDcGainIsOneAndTheBodyStaysLevel) {
  const double a = 0.03, t = 0.75;
  const auto s = run("full_car_warp.yaml", false);
  EXPECT_NEAR(zu_warp(s) / a, 1.0, 1e-4);  // Ch. 7.3.3: T(0) = 1
  // The axles twist with the road: front minus rear axle roll, 2 a / t.
  const double warp = (s.at("zu1").final - s.at("zu2").final) / (2 * t) -
                      (s.at("zu3").final - s.at("zu4").final) / (2 * t);
  EXPECT_NEAR(warp, 2 * a / t, 1e-4 * 2 * a / t);
  EXPECT_NEAR(s.at("warp").final, 2 * a / t, 1e-4 * 2 * a / t);  // the model's warp output
  EXPECT_LT(std::fabs(s.at("roll").final), 1e-6);
  for (const char* body : {"zphi", "ztheta", "zs"}) {
    EXPECT_LT(std::max(std::fabs(s.at(body).min), std::fabs(s.at(body).max)), 1e-6)
        << body;  // level all along
  }
  // Wheels on the road: every corner's tyre force back to zero (no diagonal load change).
  for (const char* f : {"Fr1", "Fr2", "Fr3", "Fr4"}) EXPECT_LT(std::fabs(s.at(f).final), 1.0) << f;
  // The struts take the twist: D = -zu at each corner with the body level.
  EXPECT_NEAR(s.at("D1").final, -a, 1e-4 * a);
  EXPECT_NEAR(s.at("D2").final, a, 1e-4 * a);
}

TEST(Warp, FullCarPassiveWheelsFollowKtOverKsPlusKt) {
  const double a = 0.03, ks = 2 * (20e3 + 20e3), kt = 2 * (250e3 + 250e3);
  const auto s = run("full_car_warp.yaml", true);
  EXPECT_NEAR(zu_warp(s) / a, kt / (ks + kt), 1e-4);
  EXPECT_LT(std::max(std::fabs(s.at("zphi").min), std::fabs(s.at("zphi").max)), 1e-6);
  // One diagonal unloads: Fr1 = kt (zr1 - zu1) = ktf a ks / (ks + kt) per corner.
  EXPECT_NEAR(s.at("Fr1").final, 250e3 * a * (1 - kt / (ks + kt)), 1e-3 * 250e3 * a);
}

TEST(Warp, DoubleWishboneActiveWarpDcGainIsOneAtTheScenariosTwoMillimetres) {
  // The shipped 2 mm twist (2 cm makes the closed loop unstable about the twisted geometry:
  // the scenario file and docs/ride.md): the wheels follow the road's warp 2 a / t, the tyre
  // loads return to zero and the body stays level.
  const double a = 0.002, t = 1.5;
  const auto s = run("double_wishbone_full_warp.yaml", false);
  EXPECT_NEAR(s.at("warp").final / (2 * a / t), 1.0, 2e-3);
  for (const char* f : {"Fr1", "Fr2", "Fr3", "Fr4"}) EXPECT_LT(std::fabs(s.at(f).final), 2.0) << f;
  EXPECT_LT(std::fabs(s.at("zphi").final), 1e-6);
  EXPECT_LT(std::max(std::fabs(s.at("zphi").min), std::fabs(s.at("zphi").max)), 1e-5);
}

// Outputs `names` of `model` at its static equilibrium under constant road heights zr1..zr4.
std::map<std::string, double> static_outputs(const std::string& model,
                                             const std::vector<vehicles::Override>& sets,
                                             const std::array<double, 4>& zr,
                                             const std::vector<std::string>& names) {
  vehicles::LoadOptions lo;
  lo.overrides = sets;
  const auto v =
      vehicles::load_vehicle(std::string(VSIM_SOURCE_DIR) + "/vehicles/models/" + model, lo);
  const core::Model& m = *v.model;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
  for (int i = 0; i < 4; ++i) u[m.find_input("zr" + std::to_string(i + 1))] = zr[i];
  const core::OperatingPoint op = core::static_equilibrium(m, core::nominal_point(m, u));
  EXPECT_LT(core::rate_norm(m, op), 1e-8);
  core::MultibodyDae dae(m);
  Eigen::VectorXd yp(op.y.size());
  dae.consistent_rates(op.y.data(), op.u, yp.data());
  std::vector<int> sel;
  for (const auto& n : names) sel.push_back(m.find_output(n));
  core::OutputEvaluator ev(m, sel);
  std::vector<double> values;
  ev.evaluate(dae, op.y, yp, values);
  std::map<std::string, double> out;
  for (std::size_t k = 0; k < names.size(); ++k) out[names[k]] = values[k];
  return out;
}

TEST(Warp, FullCarWarpAndRollOutputsMatchTheStaticTwistInClosedForm) {
  // A pure diagonal road twist zr = a [1, -1, -1, 1] under a passive linear full car made
  // unequal front to rear (tr = 0.6 m, kr = 30 kN/m, ktr = 200 kN/m), so the body rolls. Each
  // corner is the strut k and the tyre kt in series, K = k kt / (k + kt), between the body
  // corner b_i = zs -+ l theta +- t phi and the road. Heave and pitch see no net input; the
  // roll balance tf Kf (2 tf phi - 2a) + tr Kr (2 tr phi + 2a) = 0 gives
  //   phi = a (Kf tf - Kr tr) / (Kf tf^2 + Kr tr^2),
  // and each wheel sits where kt (zr - zu) = k (zu - b): zu = (kt zr + k b) / (k + kt).
  // (The model's body rolls on a pin, so its corners move by t sin(phi): the closed form of
  // the linear equations holds to phi^2 ~ 3e-6 relative.)
  const double a = 0.02, tf = 0.75, tr = 0.6, kf = 20e3, kr = 30e3, ktf = 250e3, ktr = 200e3;
  const double Kf = kf * ktf / (kf + ktf), Kr = kr * ktr / (kr + ktr);
  const double phi = a * (Kf * tf - Kr * tr) / (Kf * tf * tf + Kr * tr * tr);
  const std::array<double, 4> zr = {a, -a, -a, a}, b = {tf * phi, -tf * phi, tr * phi, -tr * phi};
  const std::array<double, 4> k = {kf, kf, kr, kr}, kt = {ktf, ktf, ktr, ktr};
  std::array<double, 4> zu{};
  for (int i = 0; i < 4; ++i) zu[i] = (kt[i] * zr[i] + k[i] * b[i]) / (k[i] + kt[i]);
  const double rho_f = (zu[0] - zu[1]) / 2, rho_r = (zu[2] - zu[3]) / 2;
  const auto s = static_outputs("full_car.urdf", {{"tr", "0.6"}, {"kr", "30e3"}, {"ktr", "200e3"}},
                                zr, {"warp", "roll", "zphi", "zs", "ztheta"});
  EXPECT_NEAR(s.at("zphi"), phi, 1e-5 * std::fabs(phi));
  EXPECT_LT(std::fabs(s.at("zs")) + std::fabs(s.at("ztheta")), 1e-10);
  EXPECT_NEAR(s.at("warp"), rho_f / tf - rho_r / tr, 1e-5 * (rho_f / tf - rho_r / tr));
  EXPECT_NEAR(s.at("roll"), (rho_f + rho_r) / (tf + tr), 1e-5 * std::fabs(phi));
  // The road's own warp angle, a/tf + a/tr, of which the wheels follow kt/(k + kt) = 0.87-0.93.
  EXPECT_GT(s.at("warp") / (a / tf + a / tr), 0.85);
  // A rigid roll of the whole car (every road height on one plane, t sin(phi) at the corners)
  // is no warp, and the wheels' roll is sin(phi).
  const double r = 0.01;
  const auto plane = static_outputs("full_car.urdf", {{"tr", "0.6"}, {"kr", "30e3"}},
                                    {r * tf, -r * tf, r * tr, -r * tr}, {"warp", "roll", "zphi"});
  EXPECT_LT(std::fabs(plane.at("warp")), 1e-12);
  EXPECT_NEAR(plane.at("roll"), r, 1e-12);
  EXPECT_NEAR(plane.at("zphi"), std::asin(r), 1e-12);
}

TEST(Warp, DoubleWishboneWarpAndRollOutputsAreTheCornersTransformed) {
  // The double wishbone's warp and roll (tf = tr = 1.5 m, the wheel centres P_i) at its static
  // equilibrium on the scenario's twist: from the corner heights by the spec's Lf,1 and Lf,2,
  // with roll left side up as zphi (ISO); and a rigid roll of the road plane is no warp and the
  // car's roll.
  const double a = 0.02, t = 1.5;
  const auto s = static_outputs("double_wishbone_full.urdf", {}, {a, -a, -a, a},
                                {"warp", "roll", "zu1", "zu2", "zu3", "zu4"});
  const double rho_f = (s.at("zu1") - s.at("zu2")) / 2, rho_r = (s.at("zu3") - s.at("zu4")) / 2;
  EXPECT_NEAR(s.at("warp"), rho_f / t - rho_r / t, 1e-12);
  EXPECT_NEAR(s.at("roll"), -(rho_f + rho_r) / (2 * t), 1e-12);
  EXPECT_GT(s.at("warp") / (2 * a / t), 0.5);  // positive: the wheels follow the road's twist
  const double r = 0.004;                      // the road plane rolled by r, left side up
  const auto plane = static_outputs("double_wishbone_full.urdf", {}, {-r * t, r * t, -r * t, r * t},
                                    {"warp", "roll", "zphi"});
  EXPECT_LT(std::fabs(plane.at("warp")), 1e-6 * r);
  EXPECT_NEAR(plane.at("roll"), r, 1e-3 * r);
  EXPECT_NEAR(plane.at("zphi"), r, 1e-3 * r);
}

}  // namespace

namespace vsim {
namespace {

// static_equilibrium on the double-wishbone car under road twists of 5 and 15 mm, where the
// first Newton step (along the car's soft stance on the tyres' horizontal stiffness) went beyond
// the loops' reach and the solve gave up with "cannot assemble the loops". The independent
// reference is where the car comes to rest: the twist ramped in over 1 s and held, 30 s
// simulated (the suspension's damping settles it; the coordinates stop changing to 1e-12).
TEST(Warp, DoubleWishboneEquilibriumOfLargeTwistsIsWhereTheCarComesToRest) {
  const auto v = vehicles::load_vehicle(std::string(VSIM_SOURCE_DIR) +
                                        "/vehicles/models/double_wishbone_full.urdf");
  const core::Model& m = *v.model;
  const int nv = m.nv();
  for (const double a : {0.005, 0.015}) {
    const std::array<double, 4> zr = {a, -a, -a, a};
    Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()));
    core::InputSchedule inputs(m.inputs.size());
    for (int i = 0; i < 4; ++i) {
      const int k = m.find_input("zr" + std::to_string(i + 1));
      u[k] = zr[static_cast<std::size_t>(i)];
      inputs.set(static_cast<std::size_t>(k),
                 core::PiecewiseLinear({{0.0, 0.0}, {1.0, zr[static_cast<std::size_t>(i)]}}));
    }
    const core::OperatingPoint op = core::static_equilibrium(m, core::nominal_point(m, u));
    EXPECT_LT(core::rate_norm(m, op), 1e-8) << a;

    core::SolverOptions opt;
    opt.rtol = 1e-9;
    opt.atol = 1e-11;
    core::Simulator sim(m, inputs, opt);
    sim.initialize(0.0, core::nominal_point(m, Eigen::VectorXd::Zero(u.size())).y);
    sim.advance_to(30.0);
    const Eigen::VectorXd rest = sim.y().head(nv);
    EXPECT_LT(sim.y().segment(nv, nv).cwiseAbs().maxCoeff(), 1e-9) << a;
    EXPECT_LT((op.y.head(nv) - rest).cwiseAbs().maxCoeff(), 1e-8)
        << a << ": equilibrium " << op.y.head(nv).transpose() << "\nrest " << rest.transpose();
    // Not the nominal stance: the twist moves the wheels' joints by about 12 rad/m of twist.
    EXPECT_GT(op.y.head(nv).cwiseAbs().maxCoeff(), 8.0 * a) << a;
  }
}

}  // namespace
}  // namespace vsim
