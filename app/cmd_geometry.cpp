// vsim geometry MODEL: anti-squat / anti-dive pivot positions of the trailing-arm half car
// (thesis Ch. 3.2-3.5, analysis.md §3), printed as ground-referenced distances and as --set
// overrides of the model's A_x, A_z, B_x, B_z; --verify runs the model with them.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "vsim/analysis/anti_squat.hpp"

namespace vsim::app {
namespace {

namespace fs = std::filesystem;
using analysis::Reaction;

struct GeometryOptions {
  std::string model, params, condition = "anti-squat", brakes = "outboard";
  std::vector<std::string> sets;
  double torque_ratio = NAN, force_ratio = NAN, brake_force_ratio = NAN;
  double pivot_height = NAN, front_height = NAN, rear_height = NAN, arm_length = NAN,
         front_arm = NAN, rear_arm = NAN;
  bool combined = false, massless = false, verify = false;
  double accel = NAN, duration = 1.0;
};

struct Result {
  double x1, y1, x2, y2;
};

}  // namespace

void add_geometry_command(CLI::App& app) {
  auto o = std::make_shared<GeometryOptions>();
  auto* cmd = app.add_subcommand("geometry", analysis_description("geometry"));
  cmd->add_option("MODEL", o->model,
                  "trailing-arm model file (vehicles/models/trailing_arm.urdf or one with the same "
                  "parameters)")
      ->required();
  cmd->add_option("--params", o->params, "parameter set to apply");
  cmd->add_option("--set", o->sets, "override a parameter: name=value (repeatable)");
  cmd->add_option(
      "--condition", o->condition,
      "anti-squat (driving torques, reactions on the body; default) or anti-dive (braking)");
  cmd->add_option("--brakes", o->brakes,
                  "anti-dive: outboard (reactions on the arms, eqs. 3.10-3.11; default) or inboard "
                  "(reactions on the body, = 3.6-3.8 with q)");
  cmd->add_option("--torque-ratio", o->torque_ratio,
                  "T1/T2, converted to the force ratio by analysis.md 3.4 (e.g. 2 for 2/1)");
  cmd->add_option("--force-ratio", o->force_ratio,
                  "front share p (or q) of the tractive (braking) force, F1/(F1+F2)");
  cmd->add_option("--brake-force-ratio", o->brake_force_ratio,
                  "with --combined: front share q of the braking force (outboard)");
  cmd->add_option(
      "--pivot-height", o->pivot_height,
      "height of both pivots above the ground; solves for the horizontal distances (Ex. 3.2)");
  cmd->add_option("--front-height", o->front_height, "height of pivot A above the ground");
  cmd->add_option("--rear-height", o->rear_height, "height of pivot B above the ground");
  cmd->add_option("--arm-length", o->arm_length,
                  "length of both arms; solves for the arm angles (Ch. 3.5)");
  cmd->add_option("--front-arm", o->front_arm, "length l4 of the front arm");
  cmd->add_option("--rear-arm", o->rear_arm, "length l5 of the rear arm");
  cmd->add_flag("--combined", o->combined,
                "anti-squat and outboard anti-dive at once (3.6 with 3.10, 3.8 with 3.11)");
  cmd->add_flag("--massless", o->massless,
                "the simplified classical conditions (wheel masses and inertias neglected)");
  cmd->add_flag("--verify", o->verify,
                "simulate the model with the geometry (rigid tyres: kt = 1e9) under constant "
                "torques in the design ratio and report the pitch");
  cmd->add_option("--accel", o->accel,
                  "--verify: longitudinal acceleration the torques produce (m/s^2; default 3 "
                  "driving, -5 braking)");
  cmd->add_option("--duration", o->duration, "--verify: simulated time (s; default 1)");
  cmd->callback([o]() {
    const vehicles::Vehicle v = vehicles::load_vehicle(o->model, {o->params, parse_sets(o->sets)});
    auto param = [&](const std::string& n) {
      for (const auto& p : v.parameters)
        if (p.name == n) return p.value;
      throw std::runtime_error(o->model + ": model has no parameter '" + n +
                               "' (vsim geometry needs the trailing-arm parameters ms, m1, m2, I1, "
                               "I2, r1, r2, h, C1_x, C2_x)");
    };
    analysis::TrailingArmData d = analysis::trailing_arm_data(param);
    d.check();
    if (o->massless) d = d.massless();
    if (o->condition != "anti-squat" && o->condition != "anti-dive")
      throw std::runtime_error("--condition " + o->condition +
                               ": expected anti-squat or anti-dive");
    if (o->brakes != "outboard" && o->brakes != "inboard")
      throw std::runtime_error("--brakes " + o->brakes + ": expected outboard or inboard");
    const bool dive = o->condition == "anti-dive";
    const Reaction reaction =
        dive && o->brakes == "outboard" && !o->combined ? Reaction::Arm : Reaction::Body;
    if (std::isnan(o->torque_ratio) == std::isnan(o->force_ratio))
      throw std::runtime_error("give exactly one of --torque-ratio and --force-ratio");
    const double p = std::isnan(o->force_ratio)
                         ? analysis::force_ratio_from_torque_ratio(d, o->torque_ratio)
                         : o->force_ratio;
    if (!(p >= 0 && p <= 1))
      throw std::runtime_error("the force ratio p = " + short_number(p) + " is outside [0, 1]");
    const double fh = std::isnan(o->front_height) ? o->pivot_height : o->front_height;
    const double rh = std::isnan(o->rear_height) ? o->pivot_height : o->rear_height;
    const double fl = std::isnan(o->front_arm) ? o->arm_length : o->front_arm;
    const double rl = std::isnan(o->rear_arm) ? o->arm_length : o->rear_arm;
    Result g{};
    std::string how;
    double q = NAN;
    if (o->combined) {
      if (std::isnan(o->brake_force_ratio))
        throw std::runtime_error("--combined needs --brake-force-ratio q");
      q = o->brake_force_ratio;
      const auto A = analysis::combined_front(d, p, q), B = analysis::combined_rear(d, p, q);
      g = {A.x, A.y, B.x, B.y};
      how = "combined anti-squat (3.6, 3.8) and outboard anti-dive (3.10, 3.11)";
    } else if (!std::isnan(fh) && !std::isnan(rh)) {
      g = {fh, analysis::front_distance(d, p, reaction, fh), rh,
           analysis::rear_distance(d, p, reaction, rh)};
      how = "pivot heights given, distances solved";
    } else if (!std::isnan(fl) && !std::isnan(rl)) {
      const double f4 = analysis::front_arm_angle(d, p, reaction, fl),
                   f5 = analysis::rear_arm_angle(d, p, reaction, rl);
      g = {fl * std::cos(f4) + d.r1, fl * std::sin(f4), rl * std::cos(f5) + d.r2,
           rl * std::sin(f5)};
      how = "arm lengths " + short_number(fl) + ", " + short_number(rl) + " m given; angles phi4 = " + short_number(f4) +
            ", phi5 = " + short_number(f5) + " rad from the downward vertical";
    } else {
      throw std::runtime_error(
          "choose the free parameters: --pivot-height (or --front-height and --rear-height), "
          "--arm-length (or --front-arm and --rear-arm), or --combined");
    }
    const char* eqs = o->combined                 ? "3.6/3.8 + 3.10/3.11"
                      : reaction == Reaction::Arm ? "3.10/3.11 (outboard brakes)"
                                                  : "3.6/3.8";
    std::printf("%s geometry for %s%s: %s\n", o->combined ? "combined" : o->condition.c_str(),
                v.model->name.c_str(),
                o->massless ? " (massless wheels: classical conditions)" : "", how.c_str());
    std::printf("  Mx = %.6g kg, My = %.6g kg, wheelbase L = %.6g m, h = %.6g m\n", d.Mx(), d.My(),
                d.L, d.h);
    std::printf("  %s force ratio p = F1/(F1+F2) = %.6g%s\n", dive ? "braking" : "tractive", p,
                std::isnan(o->torque_ratio)
                    ? ""
                    : (" (from T1/T2 = " + short_number(o->torque_ratio) + ")").c_str());
    if (!std::isnan(q)) std::printf("  braking force ratio q = %.6g\n", q);
    std::printf("  equations %s\n", eqs);
    std::printf("  pivot A: height x1 = %.6g m, %.6g m behind the front contact point\n", g.x1,
                g.y1);
    std::printf("  pivot B: height x2 = %.6g m, %.6g m ahead of the rear contact point\n", g.x2,
                g.y2);
    const double C1x = param("C1_x"), C2x = param("C2_x"), h = param("h");
    const double Ax = C1x - g.y1, Az = g.x1 - h, Bx = C2x + g.y2, Bz = g.x2 - h;
    auto res = [&](Reaction r, double share) {
      return std::max(std::abs(analysis::front_condition(d, share, r, g.x1, g.y1)),
                      std::abs(analysis::rear_condition(d, share, r, g.x2, g.y2)));
    };
    if (o->combined)
      std::printf("  residuals: anti-squat %.3g, anti-dive %.3g (kg m)\n", res(Reaction::Body, p),
                  res(Reaction::Arm, q));
    else
      std::printf("  residual of the conditions: %.3g (kg m)\n", res(reaction, p));
    std::printf(
        "  model overrides (ISO, relative to the CG):\n    --set A_x=%.10g --set A_z=%.10g --set "
        "B_x=%.10g --set B_z=%.10g\n",
        Ax, Az, Bx, Bz);
    if (!o->verify) return;
    const std::vector<std::pair<std::string, std::string>> sets = {
        {"A_x", short_number(Ax)}, {"A_z", short_number(Az)}, {"B_x", short_number(Bx)}, {"B_z", short_number(Bz)}};
    // Torques in the design ratio for a chosen acceleration (analysis.md §3.4, full masses).
    const analysis::TrailingArmData full = analysis::trailing_arm_data(param);
    auto check = [&](bool braking, double share, bool outboard) {
      const double a = std::isnan(o->accel) ? (braking ? -5.0 : 3.0) : o->accel;
      const auto [T1, T2] = analysis::wheel_torques(full, share, a);
      const double v0 = braking ? 15.0 : 1e-3;
      analysis::PitchRun run{v.file, o->params, {}, T1, T2, v0, o->duration, outboard};
      for (const auto& s2 : parse_sets(o->sets)) run.overrides.emplace_back(s2.name, s2.value);
      const std::size_t user = run.overrides.size();
      run.overrides.insert(run.overrides.end(), sets.begin(), sets.end());
      const double pitch = analysis::verify_pitch(run);
      // Reference: the same torques with both pivots at the wheel-centre height, level with the
      // wheel centres (no anti effect from the arms).
      const std::vector<std::pair<std::string, std::string>> ref = {
          {"A_x", short_number(Ax)}, {"A_z", short_number(d.r1 - h)}, {"B_x", short_number(Bx)}, {"B_z", short_number(d.r2 - h)}};
      run.overrides.resize(user);
      run.overrides.insert(run.overrides.end(), ref.begin(), ref.end());
      const double pitch_ref = analysis::verify_pitch(run);
      std::printf(
          "  verify %s (a = %.3g m/s^2: T1 = %.6g, T2 = %.6g N m, %s reactions, rigid tyres, %.3g "
          "s):\n",
          braking ? "braking" : "driving", a, T1, T2, outboard ? "arm" : "body", o->duration);
      std::printf(
          "    max |pitch| %.3g rad with this geometry; %.3g rad with the pivots level with the "
          "wheel centres\n",
          pitch, pitch_ref);
    };
    if (o->combined) {
      check(false, p, false);
      check(true, q, true);
    } else {
      check(dive, p, reaction == Reaction::Arm);
    }
  });
}

}  // namespace vsim::app
