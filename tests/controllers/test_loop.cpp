// The thesis's controllers in the loop: road-response invariance of the U2 structures (time
// domain and linearised), stiffer load responses against the closed-form d.c. gain, the warp
// quarter-car relation of Ch. 7.3.3, and closed-loop consistency with acceleration feedthrough.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "vsim/controllers/blocks.hpp"
#include "vsim/controllers/controller_file.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/core/outputs.hpp"
#include "vsim/core/simulator.hpp"
#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/vehicles/vehicle.hpp"

using namespace vsim;

namespace {

const std::string kSrc = VSIM_SOURCE_DIR;

struct Loaded {
  vehicles::Vehicle vehicle;
  std::shared_ptr<controllers::LoopController> loop;
};

controllers::ParameterLookup lookup_of(const vehicles::Vehicle& v) {
  return [&v](const std::string& n) {
    const auto* p = v.find_parameter(n);
    return p ? std::optional<double>(p->value) : std::nullopt;
  };
}

Loaded load(const std::string& model, const std::string& controller_text_or_file,
            bool is_text = false) {
  Loaded l;
  l.vehicle = vehicles::load_vehicle(kSrc + "/vehicles/models/" + model + ".urdf");
  const auto plant = controllers::nominal_linearisation(*l.vehicle.model);
  const auto spec =
      is_text
          ? controllers::load_controller_from_string(controller_text_or_file, "test.yaml", ".",
                                                     lookup_of(l.vehicle), plant)
          : controllers::load_controller(kSrc + "/controllers/thesis/" + controller_text_or_file,
                                         lookup_of(l.vehicle), plant);
  l.loop = std::make_shared<controllers::LoopController>(*l.vehicle.model, spec);
  return l;
}

// Outputs `outs` at times `times` after a step of `amplitude` in the inputs `ins` at t = 0.
std::vector<std::vector<double>> respond(const core::Model& m, core::Feedback* fb,
                                         const std::vector<std::string>& ins, double amplitude,
                                         const std::vector<std::string>& outs,
                                         const std::vector<double>& times, double rtol,
                                         double atol) {
  core::InputSchedule sched(m.inputs.size());
  for (const auto& n : ins)
    sched.set(static_cast<std::size_t>(m.find_input(n)),
              core::PiecewiseLinear({{0.0, 0.0}, {0.0, amplitude}}));
  core::SolverOptions opt;
  opt.rtol = rtol;
  opt.atol = atol;
  core::Simulator sim(m, sched, opt, fb);
  std::vector<int> sel;
  for (const auto& o : outs) sel.push_back(m.find_output(o));
  core::OutputEvaluator ev(m, sel);
  sim.initialize(0.0, Eigen::VectorXd::Zero(m.ny()));
  std::vector<std::vector<double>> r;
  for (double t : times) {
    sim.advance_to(t);
    const Eigen::VectorXd& yp = sim.rates();
    std::vector<double> v;
    ev.evaluate(sim.dae(), sim.y(), yp, v);
    r.push_back(v);
  }
  return r;
}

// Largest |active - passive| over the largest |passive| of all outputs (outputs that a
// symmetric input leaves at zero are compared on the same scale).
double invariance_error(const Loaded& l, const std::vector<std::string>& ins, double amplitude,
                        const std::vector<std::string>& outs, double rtol, double atol) {
  std::vector<double> times;
  for (int k = 1; k <= 40; ++k) times.push_back(0.025 * k);
  const auto& m = *l.vehicle.model;
  const auto passive = respond(m, nullptr, ins, amplitude, outs, times, rtol, atol);
  const auto active = respond(m, l.loop.get(), ins, amplitude, outs, times, rtol, atol);
  double peak = 0.0, diff = 0.0;
  for (std::size_t j = 0; j < outs.size(); ++j)
    for (std::size_t k = 0; k < times.size(); ++k) {
      peak = std::max(peak, std::fabs(passive[k][j]));
      diff = std::max(diff, std::fabs(active[k][j] - passive[k][j]));
    }
  EXPECT_GT(peak, 0.0);
  return diff / peak;
}

std::vector<int> indices(const core::Model& m, const std::vector<std::string>& names, bool inputs) {
  std::vector<int> v;
  for (const auto& n : names) v.push_back(inputs ? m.find_input(n) : m.find_output(n));
  return v;
}

// Largest relative difference of the frequency responses (road inputs -> positions) of the
// linearised open and closed loops over a frequency grid.
double linear_invariance_error(const Loaded& l, const std::vector<std::string>& ins,
                               const std::vector<std::string>& outs) {
  const auto& m = *l.vehicle.model;
  const auto op =
      core::nominal_point(m, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size())));
  const auto Lp = core::linearise(m, op, indices(m, ins, true), indices(m, outs, false));
  const auto Lc =
      core::linearise(m, op, indices(m, ins, true), indices(m, outs, false), l.loop.get());
  EXPECT_EQ(Lc.A.rows(), Lp.A.rows() + l.loop->num_states());
  double worst = 0.0;
  for (double w : {0.0, 0.3, 1.0, 3.0, 8.0, 20.0, 60.0, 150.0}) {
    const Eigen::MatrixXcd Gp =
        w == 0.0 ? Eigen::MatrixXcd(lti::dc_gain(Lp).cast<std::complex<double>>())
                 : lti::frequency_response(Lp, w);
    const Eigen::MatrixXcd Gc =
        w == 0.0 ? Eigen::MatrixXcd(lti::dc_gain(Lc).cast<std::complex<double>>())
                 : lti::frequency_response(Lc, w);
    worst = std::max(worst, (Gc - Gp).cwiseAbs().maxCoeff() / Gp.cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace

// --- quarter car (exactly linear model) ---------------------------------------------------

TEST(RoadInvariance, QuarterCarHinfTimeDomain) {
  const auto l = load("quarter_car", "quarter_car_hinf.yaml");
  EXPECT_LT(invariance_error(l, {"zr"}, 0.01, {"zs", "zu"}, 1e-12, 1e-16), 1e-9);
}

TEST(RoadInvariance, QuarterCarQ1TimeDomain) {
  const auto l = load("quarter_car", "quarter_car_q1.yaml");
  EXPECT_LT(invariance_error(l, {"zr"}, 0.01, {"zs", "zu"}, 1e-12, 1e-16), 1e-9);
}

TEST(RoadInvariance, QuarterCarLinearised) {
  for (const char* f : {"quarter_car_hinf.yaml", "quarter_car_q1.yaml"}) {
    const auto l = load("quarter_car", f);
    EXPECT_LT(linear_invariance_error(l, {"zr"}, {"zs", "zu"}), 1e-9) << f;
  }
}

TEST(RoadInvariance, LoadPathIsNotInvariant) {
  // The check above must be able to fail: the load path does change.
  const auto l = load("quarter_car", "quarter_car_hinf.yaml");
  EXPECT_GT(linear_invariance_error(l, {"Fs"}, {"zs"}), 0.5);
}

// --- half car and full car (rigid bodies and joints: linear for small motions) -------------

TEST(RoadInvariance, HalfCarTimeDomain) {
  // The half car's rigid bodies and joints are linear only for small motions (tilting struts),
  // so the time-domain invariance is exact to first order in the amplitude: at 0.1 mm the
  // difference is at the integration tolerance, and it grows with the square of the amplitude
  // (the geometric nonlinearity, not the controller).
  const auto l = load("half_car", "half_car.yaml");
  const std::vector<std::string> outs = {"zs", "zpsi", "zu1", "zu2"};
  for (const char* zr : {"zr1", "zr2"}) {
    const double e4 = invariance_error(l, {zr}, 1e-4, outs, 1e-10, 1e-14);
    const double e3 = invariance_error(l, {zr}, 1e-3, outs, 1e-10, 1e-13);
    std::printf("half car %s: relative invariance error %.3g at 0.1 mm, %.3g at 1 mm\n", zr, e4,
                e3);
    EXPECT_LT(e4, 2e-9) << zr;
    EXPECT_GT(e3, 20 * e4) << zr;
  }
}

TEST(RoadInvariance, HalfCarLinearised) {
  const auto l = load("half_car", "half_car.yaml");
  EXPECT_LT(linear_invariance_error(l, {"zr1", "zr2"}, {"zs", "zpsi", "zu1", "zu2"}), 1e-9);
}

TEST(RoadInvariance, FullCarTimeDomainBouncePitchRoll) {
  // Road inputs without a warp component (the warp path is deliberately not kept, §6.4):
  // a front bump (zr1 = zr2) and a one-sided bump (zr1 = zr3, tf = tr). Small motions, as for
  // the half car.
  const auto l = load("full_car", "full_car.yaml");
  const std::vector<std::string> outs = {"zs", "ztheta", "zphi", "zu1", "zu2", "zu3", "zu4"};
  for (const auto& ins :
       {std::vector<std::string>{"zr1", "zr2"}, std::vector<std::string>{"zr1", "zr3"}}) {
    const double e4 = invariance_error(l, ins, 1e-4, outs, 1e-10, 1e-14);
    std::printf("full car %s+%s: relative invariance error %.3g at 0.1 mm\n", ins[0].c_str(),
                ins[1].c_str(), e4);
    EXPECT_LT(e4, 2e-9);
  }
}

TEST(RoadInvariance, FullCarLinearisedBouncePitchRoll) {
  // Road inputs as mode combinations: bounce/pitch (front pair, rear pair) and roll
  // (zr1 = zr3 = +1, zr2 = zr4 = -1) have no warp component.
  auto l = load("full_car", "full_car.yaml");
  const auto& m = *l.vehicle.model;
  const auto op =
      core::nominal_point(m, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size())));
  const std::vector<std::string> ins = {"zr1", "zr2", "zr3", "zr4"};
  const std::vector<std::string> outs = {"zs", "ztheta", "zphi", "zu1", "zu2", "zu3", "zu4"};
  const auto Lp = core::linearise(m, op, indices(m, ins, true), indices(m, outs, false));
  const auto Lc =
      core::linearise(m, op, indices(m, ins, true), indices(m, outs, false), l.loop.get());
  Eigen::MatrixXd modes(4, 3);  // columns: front bounce, rear bounce, roll
  modes << 1, 0, 1, 1, 0, -1, 0, 1, 1, 0, 1, -1;
  double worst = 0.0;
  for (double w : {0.5, 2.0, 8.0, 30.0, 100.0}) {
    const Eigen::MatrixXcd Gp = lti::frequency_response(Lp, w) * modes;
    const Eigen::MatrixXcd Gc = lti::frequency_response(Lc, w) * modes;
    worst = std::max(worst, (Gc - Gp).cwiseAbs().maxCoeff() / Gp.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);
}

// --- load responses -------------------------------------------------------------------------

namespace {
std::string read(const std::string& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(LoadResponse, QuarterCarQ1DcGainMatchesFormula) {
  // T_Fs->zs(0) = (ks + kt - Q1 kt)/(ks kt) (controllers.md §4.2), for several Q1 including the
  // file's optimum (ks + kt)/kt, where it vanishes.
  const double ks = 12000, kt = 150000;
  std::string text = read(kSrc + "/controllers/thesis/quarter_car_q1.yaml");
  const auto pos = text.find("Q1: \"${(ks + kt)/kt}\"");
  ASSERT_NE(pos, std::string::npos);
  for (double q1 : {0.3, 0.8, 1.0 + ks / kt}) {
    std::string t = text;
    t.replace(pos, std::string("Q1: \"${(ks + kt)/kt}\"").size(), "Q1: " + std::to_string(q1));
    const auto l = load("quarter_car", t, true);
    const auto& m = *l.vehicle.model;
    const auto op = core::nominal_point(m, Eigen::VectorXd::Zero(3));
    const auto L =
        core::linearise(m, op, {m.find_input("Fs")}, {m.find_output("zs")}, l.loop.get());
    const double expected = (ks + kt - q1 * kt) / (ks * kt);
    EXPECT_NEAR(lti::dc_gain(L)(0, 0), expected, 1e-9 * (1 + ks / kt) / ks) << q1;
  }
}

TEST(LoadResponse, QuarterCarHinfIsStifferAndMatchesItsYoulaParameter) {
  // K1(0) = -6.65776e6/163680; with U2 P22 (0) = 1 the Youla parameter at d.c. is
  // Q1(0) = -K1(0)/(1 - K1(0)), and the static load deflection follows the Q1 formula.
  const auto l = load("quarter_car", "quarter_car_hinf.yaml");
  const auto& m = *l.vehicle.model;
  const auto op = core::nominal_point(m, Eigen::VectorXd::Zero(3));
  const auto Lc = core::linearise(m, op, {m.find_input("Fs")}, {m.find_output("zs")}, l.loop.get());
  const auto Lp = core::linearise(m, op, {m.find_input("Fs")}, {m.find_output("zs")});
  const auto tf = lti::zpk_to_tf({-25.37, {-72.55, 75.70}, {-72.55, -75.70}},
                                         {-8.10, {-92.22, 108.18}, {-92.22, -108.18}}, -23.87);
  const double k10 = tf.num.back() / tf.den.back(), q10 = -k10 / (1 - k10);
  const double ks = 12000, kt = 150000;
  EXPECT_NEAR(lti::dc_gain(Lp)(0, 0), 1 / ks + 1 / kt, 1e-12);
  EXPECT_NEAR(lti::dc_gain(Lc)(0, 0), (ks + kt - q10 * kt) / (ks * kt), 1e-12);
  EXPECT_LT(lti::dc_gain(Lc)(0, 0), 0.11 * lti::dc_gain(Lp)(0, 0));
}

TEST(LoadResponse, HalfAndFullCarStifferUnderLoads) {
  {
    const auto l = load("half_car", "half_car.yaml");
    const auto& m = *l.vehicle.model;
    const auto op = core::nominal_point(m, Eigen::VectorXd::Zero(6));
    const auto in = indices(m, {"Fs", "Fpsi"}, true), out = indices(m, {"zs", "zpsi"}, false);
    const Eigen::MatrixXd Gp = lti::dc_gain(core::linearise(m, op, in, out));
    const Eigen::MatrixXd Gc = lti::dc_gain(core::linearise(m, op, in, out, l.loop.get()));
    EXPECT_LT(std::fabs(Gc(0, 0)), 0.2 * std::fabs(Gp(0, 0)));
    EXPECT_LT(std::fabs(Gc(1, 1)), 0.2 * std::fabs(Gp(1, 1)));
  }
  {
    const auto l = load("full_car", "full_car.yaml");
    const auto& m = *l.vehicle.model;
    const auto op = core::nominal_point(m, Eigen::VectorXd::Zero(11));
    const auto in = indices(m, {"Fs", "Ttheta", "Tphi"}, true);
    const auto out = indices(m, {"zs", "ztheta", "zphi"}, false);
    const Eigen::MatrixXd Gp = lti::dc_gain(core::linearise(m, op, in, out));
    const Eigen::MatrixXd Gc = lti::dc_gain(core::linearise(m, op, in, out, l.loop.get()));
    for (int i = 0; i < 3; ++i) EXPECT_LT(std::fabs(Gc(i, i)), 0.2 * std::fabs(Gp(i, i))) << i;
  }
}

TEST(WarpRelation, FullCarClosedLoopWarpDcGainIsOne) {
  // Ch. 7.3.3 / Prop. 7.1: with Kwarp(0) = 1, (mu s^2 + cs s + ks + kt - ks gamma Kwarp) zu = kt zr
  // gives T_(zr)warp->(zu)warp(0) = 1: a warp road input is followed by the wheels without
  // twisting the chassis. Passive: kt/(ks + kt) < 1.
  const auto l = load("full_car", "full_car.yaml");
  const auto& m = *l.vehicle.model;
  const auto op = core::nominal_point(m, Eigen::VectorXd::Zero(11));
  const auto in = indices(m, {"zr1", "zr2", "zr3", "zr4"}, true);
  const auto out = indices(m, {"zu1", "zu2", "zu3", "zu4"}, false);
  const double tf = 0.75, tr = 0.75, T = tf + tr;
  // Lf2 Lf1 row for x_warp: (tr x_rho_f - tf x_rho_r)/T with x_rho_f = (x1 - x2)/2, x_rho_r = (x3 -
  // x4)/2.
  Eigen::RowVector4d warp_of;
  warp_of << tr / (2 * T), -tr / (2 * T), -tf / (2 * T), tf / (2 * T);
  // A road pattern that is pure warp: x_rho_f = warp, x_rho_r = -warp (x_roll = 0), bounce 0.
  Eigen::Vector4d road;
  road << 1, -1, -1, 1;
  const double road_warp = warp_of.dot(road);
  const Eigen::MatrixXd Gc = lti::dc_gain(core::linearise(m, op, in, out, l.loop.get()));
  const Eigen::MatrixXd Gp = lti::dc_gain(core::linearise(m, op, in, out));
  EXPECT_NEAR(warp_of.dot(Gc * road) / road_warp, 1.0, 1e-9);
  const double ks = 20000, kt = 250000;
  EXPECT_NEAR(warp_of.dot(Gp * road) / road_warp, kt / (ks + kt), 1e-9);
}

// --- closed-loop consistency ------------------------------------------------------------------

TEST(ClosedLoop, AccelerationFeedthroughGivesConsistentAccelerations) {
  // A static gain on the acceleration that drives a force input directly: u = K zs_ddot with
  // F = u makes ms a = -ks x + K a + ..., an implicit equation for a. The consistent rates must
  // satisfy the residual exactly.
  const std::string text = R"(vsim_controller: 1
name: accel_force
inputs: [zs_ddot]
outputs: [Fs]
controller: {gain: -100}
)";
  const auto l = load("quarter_car", text, true);
  const auto& m = *l.vehicle.model;
  core::MultibodyDae dae(m);
  dae.set_feedback(l.loop.get());
  Eigen::VectorXd y = Eigen::VectorXd::Zero(dae.size()), yp(dae.size()), r(dae.size());
  y[0] = 0.01;  // zs displaced: the spring accelerates the sprung mass
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(3);
  dae.consistent_rates(y.data(), u, yp.data());
  dae.residual(y.data(), yp.data(), u, r.data());
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-9);
  // Hand-derived: ms a = -ks (zs - zu) - cs v + K a  =>  a = -ks zs / (ms - K).
  EXPECT_NEAR(yp[2], -12000 * 0.01 / (250 + 100), 1e-12);
}

TEST(ClosedLoop, NewtonMatrixMatchesDifferencedResidual) {
  // The analytic plant Jacobian plus the differenced controller coupling against a central
  // difference of the whole closed-loop residual (quarter car, H-infinity controller).
  const auto l = load("quarter_car", "quarter_car_hinf.yaml");
  const auto& m = *l.vehicle.model;
  core::MultibodyDae dae(m);
  dae.set_feedback(l.loop.get());
  const int n = dae.size();
  Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(n, 0.01, 0.05), yp(n),
                  u = Eigen::VectorXd::Zero(3);
  dae.consistent_rates(y.data(), u, yp.data());
  yp += Eigen::VectorXd::LinSpaced(n, -0.3, 0.2);
  const double cj = 250.0;
  Eigen::MatrixXd J(n, n), Jfd(n, n);
  dae.jacobian(y.data(), yp.data(), u, cj, J.data());
  Eigen::VectorXd rp(n), rm(n);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6;
    Eigen::VectorXd a = y, b = y, ap = yp, bp = yp;
    a[j] += h;
    b[j] -= h;
    ap[j] += cj * h;  // d/dy + cj d/dy' in one difference
    bp[j] -= cj * h;
    dae.residual(a.data(), ap.data(), u, rp.data());
    dae.residual(b.data(), bp.data(), u, rm.data());
    Jfd.col(j) = (rp - rm) / (2 * h);
  }
  // The quarter car is linear, so the plant's dropped terms vanish and the match is close.
  EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-5 * Jfd.cwiseAbs().maxCoeff());
}

TEST(LoadResponse, ListingControllersStiffenTheirModels) {
  // The trailing-arm (Ch. 9) and double-wishbone (Ch. 8.2) controllers were designed in the
  // listing signs; mapped onto the ISO signals they must stiffen the struts (controllers.md
  // §10.3 sign check): static strut deflections under loads much smaller than passive.
  struct Case {
    const char *model, *file;
    std::vector<std::string> loads, outs;
  };
  for (const Case& c : {Case{"trailing_arm", "trailing_arm.yaml", {"Fs", "Ts"}, {"D1", "D2"}},
                        Case{"double_wishbone_full",
                             "double_wishbone_full.yaml",
                             {"Fs", "Ttheta", "Tphi"},
                             {"D1", "D2", "D3", "D4"}}}) {
    const auto l = load(c.model, c.file);
    const auto& m = *l.vehicle.model;
    const auto op = core::static_equilibrium(
        m,
        core::nominal_point(m, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.inputs.size()))));
    const auto in = indices(m, c.loads, true), out = indices(m, c.outs, false);
    // Near d.c. (the trailing arm rolls freely forward: A has a zero eigenvalue).
    const Eigen::MatrixXd Gp =
        lti::frequency_response(core::linearise(m, op, in, out), 1e-3).cwiseAbs();
    const Eigen::MatrixXd Gc =
        lti::frequency_response(core::linearise(m, op, in, out, l.loop.get()), 1e-3).cwiseAbs();
    EXPECT_LT(Gc.maxCoeff(), 0.1 * Gp.maxCoeff()) << c.model;
  }
}

TEST(RefinedDesign, HalfCarKeepsRoadAndFsPathsAndStiffensPitch) {
  // Ch. 6.4.4: the second stage keeps [zr1, zr2, Fs] -> z at the stage-1 values (Theorem 4.4)
  // and stiffens the Fpsi path further; the closed loop is stable.
  const auto l1 = load("half_car", "half_car.yaml");
  const auto l2 = load("half_car", "half_car_refined.yaml");
  const auto& m = *l2.vehicle.model;
  const auto op = core::nominal_point(m, Eigen::VectorXd::Zero(6));
  const auto in = indices(m, {"zr1", "zr2", "Fs"}, true);
  const auto out = indices(m, {"zs", "zpsi", "zu1", "zu2"}, false);
  const auto L1 = core::linearise(*l1.vehicle.model, op, in, out, l1.loop.get());
  const auto L2 = core::linearise(m, op, in, out, l2.loop.get());
  double worst = 0.0;
  for (double w : {0.3, 1.0, 3.0, 10.0, 30.0, 100.0}) {
    const Eigen::MatrixXcd G1 = lti::frequency_response(L1, w),
                           G2 = lti::frequency_response(L2, w);
    for (int j = 0; j < 3; ++j)
      worst = std::max(
          worst, (G2.col(j) - G1.col(j)).cwiseAbs().maxCoeff() / G1.col(j).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6);
  for (const auto& mode : lti::modes(L2)) EXPECT_LT(mode.eigenvalue.real(), 0.0);
  const auto pin = indices(m, {"Fpsi"}, true), pout = indices(m, {"zpsi"}, false);
  const double g1 =
      lti::dc_gain(core::linearise(*l1.vehicle.model, op, pin, pout, l1.loop.get()))(0, 0);
  const double g2 = lti::dc_gain(core::linearise(m, op, pin, pout, l2.loop.get()))(0, 0);
  std::printf("Fpsi -> zpsi d.c.: stage 1 %.4g, refined %.4g rad/(N m)\n", g1, g2);
  EXPECT_LT(std::fabs(g2), std::fabs(g1));
}

TEST(FeedbackBlock, MatchesTheClosedLoopFormula) {
  // (I - G H)^-1 G with G = 2/(s + 1), H = 1/(s + 3): 2 (s + 3)/((s + 1)(s + 3) - 2).
  const auto G = lti::realise(lti::TransferFunction{{2}, {1, 1}});
  const auto H = lti::realise(lti::TransferFunction{{1}, {1, 3}});
  const auto F = lti::feedback(G, H);
  for (std::complex<double> s : {std::complex<double>(0, 0.5), std::complex<double>(-0.3, 4)}) {
    const std::complex<double> ref = 2.0 * (s + 3.0) / ((s + 1.0) * (s + 3.0) - 2.0);
    EXPECT_LT(std::abs(lti::evaluate(F, s)(0, 0) - ref), 1e-12);
  }
}
