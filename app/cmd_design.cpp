// vsim design structure | loopshape | compose: the thesis's controller design chain
// (Ch. 4, 8.1, 11): U2 from the linearised model, H-infinity loop shaping of W1 U2 P22, and
// K = K1 U2 checked against the linearised plant (positive feedback, u = K y).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "linear_common.hpp"
#include "vsim/analysis/design.hpp"
#include "vsim/analysis/design_file.hpp"
#include "vsim/analysis/structure_check.hpp"
#include "vsim/files/list.hpp"
#include "vsim/lti/algebra.hpp"
#include "vsim/lti/polynomial.hpp"
#include "vsim/lti/response.hpp"

namespace vsim::app {
namespace {

namespace fs = std::filesystem;
using files::split_list;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string concat_csv(const std::vector<std::vector<std::string>>& parts) {
  std::string s;
  for (const auto& p : parts)
    for (const auto& x : p) s += (s.empty() ? "" : ",") + x;
  return s;
}

/// Linear model with the given inputs and outputs (names checked by prepare_linear_problem).
lti::StateSpace linear_model(const LinearOptions& base,
                             const std::vector<std::vector<std::string>>& inputs,
                             const std::vector<std::vector<std::string>>& outputs,
                             std::string* point = nullptr) {
  LinearOptions o = base;
  o.inputs = concat_csv(inputs);
  o.outputs = concat_csv(outputs);
  const LinearProblem p = prepare_linear_problem(o);
  if (point) *point = p.point_description;
  return analysis::linearise(p);
}

void add_plant_options(CLI::App* cmd, LinearOptions& o) {
  cmd->add_option("--plant", o.model, "model file (.urdf) the design is for")->required();
  cmd->add_option("--params", o.params, "parameter set to apply (e.g. hard)");
  cmd->add_option("--set", o.sets, "override a parameter: name=value (repeatable)");
  cmd->add_option("--at", o.at,
                  "operating point: equilibrium (default), nominal or a FILE (as vsim linearise)");
  cmd->add_option("--input-value", o.operating_inputs,
                  "operating value of an input: name=value (repeatable)");
}

/// The plant's parameters (after --params and --set) for ${...} in the files read.
controllers::ParameterLookup plant_parameters(const LinearOptions& o) {
  auto v = std::make_shared<vehicles::Vehicle>(
      vehicles::load_vehicle(o.model, {o.params, parse_sets(o.sets)}));
  return [v](const std::string& n) {
    const auto* p = v->find_parameter(n);
    return p ? std::optional<double>(p->value) : std::nullopt;
  };
}

std::string model_name(const std::string& file) {
  return fs::path(file).stem().string();
}

std::string poly_text(const std::vector<double>& p) {
  std::string s = "[";
  for (std::size_t i = 0; i < p.size(); ++i) s += (i ? ", " : "") + short_number(p[i]);
  return s + "]";
}

std::string roots_text(const std::vector<double>& p) {
  const Eigen::VectorXcd r = lti::poly_roots(p);
  if (r.size() == 0) return "none";
  std::string s;
  for (auto z : r) {
    if (z.imag() < -1e-12 * std::abs(z)) continue;
    s += (s.empty() ? "" : ", ") + short_number(z.real());
    if (z.imag() > 1e-12 * std::abs(z)) s += " +- " + short_number(z.imag()) + "j";
  }
  return s;
}

/// Prints every entry of g as num/den with its zeros and poles, after a minimal realisation of
/// the entry.
void print_entries(const lti::StateSpace& g, const std::vector<std::string>& rows,
                   const std::vector<std::string>& cols) {
  for (int i = 0; i < g.num_outputs(); ++i)
    for (int j = 0; j < g.num_inputs(); ++j) {
      const lti::StateSpace e =
          analysis::minimal_realisation(lti::subsystem(g, {i}, {j}), 1e-10);
      const lti::Polynomials p = lti::to_polynomials(e);
      std::vector<double> num = p.num;
      // Leading coefficients that are rounding noise of the two characteristic polynomials
      // (to_polynomials) are dropped for display.
      double scale = 0;
      for (double c : num) scale = std::max(scale, std::abs(c));
      for (double c : p.den) scale = std::max(scale, std::abs(c));
      while (num.size() > 1 && std::abs(num.front()) <= 1e-11 * scale) num.erase(num.begin());
      if (e.num_states() == 0) {
        std::printf("  %s <- %s: %s\n", rows[static_cast<std::size_t>(i)].c_str(),
                    cols[static_cast<std::size_t>(j)].c_str(), short_number(e.D(0, 0)).c_str());
        continue;
      }
      std::printf("  %s <- %s: num %s / den %s\n", rows[static_cast<std::size_t>(i)].c_str(),
                  cols[static_cast<std::size_t>(j)].c_str(), poly_text(num).c_str(),
                  poly_text(p.den).c_str());
      std::printf("      zeros %s; poles %s\n", roots_text(num).c_str(), roots_text(p.den).c_str());
    }
}

std::vector<std::string> numbered(const std::string& stem, int n) {
  std::vector<std::string> v;
  for (int i = 1; i <= n; ++i) v.push_back(stem + std::to_string(i));
  return v;
}

std::vector<double> design_grid() {
  return lti::log_grid(1e-2, 1e4, 400);
}

void add_structure(CLI::App* design) {
  struct Options : LinearOptions {
    std::string road, measure, control, pivot, out, name;
    int order = -1;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = design->add_subcommand(
      "structure",
      "U2 of Theorem 4.2 numerically (analysis.md 5.2): factor s^k out of the road transmission "
      "P21 (road -> measurements), L = N M^-1 with M the acceleration rows, a left coprime "
      "factorisation L = M~^-1 N~, U2 = [-N~, M~]; reduced by balanced truncation. Writes a "
      "controller-structure file and checks U2 P21 = 0 over frequency.");
  add_linear_options(cmd, *o, false);
  cmd->add_option("--road", o->road,
                  "road inputs w1 whose responses must stay passive, comma-separated")
      ->required();
  cmd->add_option("--measure", o->measure,
                  "measured outputs y, comma-separated (the columns of U2)")
      ->required();
  cmd->add_option("--control", o->control,
                  "actuator inputs u, comma-separated (for the transformed plant U2 P22)")
      ->required();
  cmd->add_option("--pivot", o->pivot,
                  "measurements forming the square block M, one per road input (default: the first "
                  "measurements whose name ends in _ddot)");
  cmd->add_option("--order", o->order, "order of U2 after balanced truncation (default: minimal)");
  cmd->add_option("-o,--output", o->out, "controller-structure file to write (YAML)")->required();
  cmd->add_option("--name", o->name, "name in the file (default: the file's stem)");
  cmd->callback([o]() {
    const auto road = split_list(o->road), meas = split_list(o->measure),
               ctrl = split_list(o->control);
    std::string point;
    const lti::StateSpace L = linear_model(*o, {road, ctrl}, {meas}, &point);
    const std::vector<int> pivot =
        analysis::structure_pivot(meas, road.size(), split_list(o->pivot));
    const lti::StateSpace T31 = lti::channels(L, meas, road),
                    P22 = lti::channels(L, meas, ctrl);
    const analysis::Structure s = analysis::controller_structure(T31, pivot, o->order);
    const auto [res, at] = analysis::annihilation_residual(s.U2, T31, design_grid());
    const auto w = numbered("w", s.U2.num_outputs());
    std::vector<std::string> pv;
    for (int i : pivot) pv.push_back(meas[static_cast<std::size_t>(i)]);
    std::printf("U2 of %s about the %s point: %d x %d, order %d\n", model_name(o->model).c_str(),
                point.c_str(), s.U2.num_outputs(), s.U2.num_inputs(), s.U2.num_states());
    std::printf("  road inputs %s; T31 = s^%d T^ (F = s^%d I); M rows %s\n", join(road).c_str(),
                s.zeros_at_origin, s.zeros_at_origin, join(pv).c_str());
    std::printf("  L = N M^-1 has order %d, %s\n", s.L.num_states(),
                s.coprime_identity ? "stable: M~ = I, U2 = [-L, I]"
                                   : "unstable: normalised left coprime factors");
    std::printf("  Hankel singular values:");
    for (Eigen::Index i = 0; i < s.hankel_singular_values.size(); ++i)
      std::printf(" %.4g", s.hankel_singular_values[i]);
    std::printf("\n  reduction error bound (H-inf, 2 sum of discarded) %.3g\n", s.reduction_bound);
    std::printf("  residual max_w |U2 P21| / (|U2| |P21|) = %.3g at %.4g rad/s (1e-2..1e4 rad/s)\n",
                res, at);
    std::printf("U2 entries (row <- measurement):\n");
    print_entries(s.U2, w, meas);
    const lti::StateSpace shaped =
        analysis::minimal_realisation(lti::series(P22, s.U2), 1e-10);
    std::printf("transformed plant U2 P22 (%s <- %s), order %d:\n", join(w).c_str(),
                join(ctrl).c_str(), shaped.num_states());
    print_entries(shaped, w, ctrl);
    analysis::DesignFile f;
    f.name = o->name.empty() ? fs::path(o->out).stem().string() : o->name;
    f.model = model_name(o->model);
    f.description = "U2 (controller structure) of " + f.model + " for road inputs " + join(road) +
                    "; compose with a K1 (vsim design loopshape, compose)";
    f.comments = {
        "Written by vsim design structure (analysis.md 5.2). A structure stage: its outputs",
        "w1.. are the filtered signals K1 acts on, not model inputs; run it through",
        "vsim design compose to get a controller for the loop.",
        "road: " + join(road),
        "control: " + join(ctrl),
        "residual max |U2 P21|/(|U2||P21|): " + short_number(res)};
    f.inputs = meas;
    f.outputs = w;
    f.blocks = {{"U2", s.U2}};
    f.controller = "U2";
    write_atomic(o->out, analysis::format_design_file(f));
    std::printf("wrote %s\n", o->out.c_str());
  });
}

void add_loopshape(CLI::App* design) {
  struct Options : LinearOptions {
    std::string structure, control, weight, out, name;
    double factor = 1.0;
    int order = -1;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = design->add_subcommand(
      "loopshape",
      "McFarlane-Glover H-infinity loop shaping (controllers.md 11) of the transformed plant "
      "U2 P22 with the weight W1 (shaped plant U2 P22 W1): K_inf by SLICOT SB10ID for "
      "gamma = factor * gamma_min, K1 = W1 K_inf in positive feedback, reduced by balanced "
      "truncation; prints the achieved stability margin and writes K1.");
  add_plant_options(cmd, *o);
  cmd->add_option("--structure", o->structure,
                  "controller-structure file from vsim design structure")
      ->required();
  cmd->add_option("--control", o->control, "actuator inputs u, comma-separated")->required();
  cmd->add_option("--weight", o->weight,
                  "W1: NUM/DEN coefficients in descending powers (10,800/1,8 is 10(s+80)/(s+8); "
                  "used on every channel), a YAML block ({tf: ...}, {zpk: ...}, {ss: ...}) or a "
                  "controller file")
      ->required();
  cmd->add_option("--factor", o->factor,
                  "gamma / gamma_min (>= 1; default 1: the optimal controller, as the thesis)");
  cmd->add_option("--order", o->order, "order of K1 after balanced truncation (default: full)");
  cmd->add_option("-o,--output", o->out, "controller file to write for K1 (YAML)")->required();
  cmd->add_option("--name", o->name, "name in the file (default: the file's stem)");
  cmd->callback([o]() {
    const controllers::ParameterLookup parameters = plant_parameters(*o);
    const analysis::LoadedDesign U = analysis::read_design_file(o->structure, parameters);
    const auto ctrl = split_list(o->control);
    const lti::StateSpace L = linear_model(*o, {ctrl}, {U.inputs});
    const lti::StateSpace P22 = lti::channels(L, U.inputs, ctrl);
    const lti::StateSpace Pt =
        analysis::minimal_realisation(lti::series(P22, U.system), 1e-10);
    const lti::StateSpace W1 = analysis::parse_weight(o->weight, Pt.num_inputs(), parameters);
    const lti::StateSpace Gs = analysis::minimal_realisation(lti::series(W1, Pt), 1e-10);
    const analysis::LoopShaping r = analysis::ncf_loop_shaping(Gs, o->factor);
    lti::StateSpace K1 = lti::series(r.controller, W1);  // u = W1 K_inf w
    const int full = K1.num_states();
    double bound = 0;
    if (o->order >= 0 && o->order < K1.num_states()) {
      const auto bt = analysis::balanced_truncation(K1, o->order);
      K1 = bt.system;
      bound = bt.error_bound;
    }
    // Closed loop of the final K1 with U2 P22 (positive feedback), and for an unreduced K1 its
    // margin b(Gs, K_inf) computed directly from the closed loop.
    const bool stable =
        lti::is_stable(lti::lower_lft(Pt, K1, Pt.num_outputs(), Pt.num_inputs()));
    double final_margin = 0.0;
    if (K1.num_states() == full) final_margin = r.achieved_margin;
    std::printf("H-infinity loop shaping of U2 P22 W1 (%s), shaped plant order %d\n",
                fs::path(o->structure).filename().string().c_str(), Gs.num_states());
    std::printf("  gamma_min %.6g (maximum margin eps_max = 1/gamma_min = %.6g)\n", r.gamma_min,
                1 / r.gamma_min);
    std::printf(
        "  gamma %.6g (factor %.4g): achieved margin eps = %.6g (direct: 1/||[I;K](I-GK)^-1[I "
        "G]||_inf)\n",
        r.gamma, o->factor, r.achieved_margin);
    std::printf("  Riccati residuals X %.2g, Z %.2g\n", r.residual_X, r.residual_Z);
    std::printf("  K1 = W1 K_inf: order %d", full);
    if (K1.num_states() != full)
      std::printf(" -> %d by balanced truncation (error bound %.3g)", K1.num_states(), bound);
    else if (final_margin > 0)
      std::printf(" (not reduced; margin %.6g)", final_margin);
    std::printf("\n  closed loop K1 with U2 P22 (positive feedback): %s\n",
                stable ? "stable" : "UNSTABLE");
    if (!stable)
      throw std::runtime_error("the (reduced) K1 does not stabilise U2 P22; try a higher --order");
    const auto w = U.outputs;
    std::printf("K1 entries (actuator <- filtered signal):\n");
    print_entries(K1, ctrl, w);
    analysis::DesignFile f;
    f.name = o->name.empty() ? fs::path(o->out).stem().string() : o->name;
    f.model = U.model;
    f.description =
        "K1 = W1 K_inf (H-infinity loop shaping, positive feedback) for the structure " + U.name;
    f.comments = {
        "Written by vsim design loopshape (controllers.md 11). A stage: its inputs are the",
        "structure's outputs; vsim design compose makes K = K1 U2.",
        "weight: " + o->weight + "; gamma_min " + short_number(r.gamma_min) + ", gamma " + short_number(r.gamma) +
            ", achieved margin " + short_number(r.achieved_margin)};
    f.inputs = w;
    f.outputs = ctrl;
    f.blocks = {{"K1", K1}};
    f.controller = "K1";
    write_atomic(o->out, analysis::format_design_file(f));
    std::printf("wrote %s\n", o->out.c_str());
  });
}

void add_compose(CLI::App* design) {
  struct Options : LinearOptions {
    std::string structure, k1, road, loads, responses, out, name;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = design->add_subcommand(
      "compose",
      "K = K1 U2 (u = K1 (U2 y), positive feedback) checked against the linearised plant: "
      "closed-loop eigenvalues, road-response invariance (max relative difference from the "
      "passive responses over frequency) and the d.c. gains of the load paths, passive vs "
      "active. Writes the controller file for the loop.");
  add_plant_options(cmd, *o);
  cmd->add_option("--structure", o->structure, "controller-structure file (vsim design structure)")
      ->required();
  cmd->add_option("--k1", o->k1, "K1 file (vsim design loopshape)")->required();
  cmd->add_option("--road", o->road,
                  "road inputs whose responses must be invariant, comma-separated")
      ->required();
  cmd->add_option("--loads", o->loads, "load inputs whose d.c. gains to report, comma-separated");
  cmd->add_option("--responses", o->responses,
                  "outputs for the comparisons (default: all the model declares)");
  cmd->add_option("-o,--output", o->out, "controller file to write (YAML)")->required();
  cmd->add_option("--name", o->name, "name in the file (default: the file's stem)");
  cmd->callback([o]() {
    const controllers::ParameterLookup parameters = plant_parameters(*o);
    const analysis::LoadedDesign U = analysis::read_design_file(o->structure, parameters);
    const analysis::LoadedDesign K1 = analysis::read_design_file(o->k1, parameters);
    if (K1.inputs != U.outputs)
      throw std::runtime_error(o->k1 + ": K1's inputs (" + join(K1.inputs) +
                               ") are not the structure's outputs (" + join(U.outputs) + ")");
    const lti::StateSpace K = lti::series(U.system, K1.system);
    const auto road = split_list(o->road), loads = split_list(o->loads);
    std::vector<std::string> resp = split_list(o->responses);
    if (resp.empty()) {
      const auto v = vehicles::load_vehicle(o->model, {o->params, parse_sets(o->sets)});
      for (const auto& out : v.model->outputs) resp.push_back(out.name);
    }
    const lti::StateSpace L = linear_model(*o, {road, loads, K1.outputs}, {resp, U.inputs});
    const int ny = static_cast<int>(U.inputs.size()), nu = static_cast<int>(K1.outputs.size());
    const int nl = static_cast<int>(loads.size()), nz = static_cast<int>(resp.size());
    const analysis::CompositionCheck c =
        analysis::check_composition(L, K, static_cast<int>(road.size()), nl, nz, design_grid());
    const double maxre = c.max_real_part, worst = c.invariance, at = c.invariance_at;
    std::printf("K = K1 U2 for %s: %d states, %d measurements -> %d actuators\n",
                model_name(o->model).c_str(), K.num_states(), ny, nu);
    std::printf(
        "  closed loop (positive feedback u = K y): %d eigenvalues, largest real part %.6g -> %s\n",
        static_cast<int>(c.poles.size()), maxre, maxre < 0 ? "stable" : "UNSTABLE");
    std::printf(
        "  road-response invariance (%s -> %s): max relative difference %.3g at %.4g rad/s "
        "(1e-2..1e4 rad/s)\n",
        join(road).c_str(), join(resp).c_str(), worst, at);
    if (nl > 0) {
      std::printf("  d.c. gains of the load paths (passive -> active):\n");
      for (int i = 0; i < nz; ++i)
        for (int j = 0; j < nl; ++j) {
          if (!c.passive_dc || !c.active_dc) {
            std::printf("    %s <- %s: n/a (free integrator)\n",
                        resp[static_cast<std::size_t>(i)].c_str(),
                        loads[static_cast<std::size_t>(j)].c_str());
            continue;
          }
          const Eigen::MatrixXd& a = *c.passive_dc;
          const double pa = a(i, j), pb = (*c.active_dc)(i, j);
          std::printf("    %-12s <- %-8s %12.5g -> %12.5g",
                      resp[static_cast<std::size_t>(i)].c_str(),
                      loads[static_cast<std::size_t>(j)].c_str(), pa, pb);
          if (std::abs(pa) > 1e-14 * (a.norm() + 1e-300)) std::printf("  (x %.4g)", pb / pa);
          std::printf("\n");
        }
    }
    if (maxre >= 0)
      throw std::runtime_error(
          "K = K1 U2 does not stabilise the linearised plant; nothing written");
    analysis::DesignFile f;
    f.name = o->name.empty() ? fs::path(o->out).stem().string() : o->name;
    f.model = model_name(o->model);
    f.description = "K = K1 U2 (" + U.name + ", " + K1.name + "), positive feedback u = K y";
    f.comments = {
        "Written by vsim design compose. Closed loop with the linearised plant: largest real "
        "part " +
            short_number(maxre) + ";",
        "road-response invariance: max relative difference " + short_number(worst) + "."};
    f.inputs = U.inputs;
    f.outputs = K1.outputs;
    f.blocks = {{"U2", U.system}, {"K1", K1.system}};
    f.controller = "{series: [U2, K1]}";
    write_atomic(o->out, analysis::format_design_file(f));
    std::printf("wrote %s\n", o->out.c_str());
  });
}

}  // namespace

void add_design_command(CLI::App& app) {
  auto* design = app.add_subcommand("design", analysis_description("design"));
  design->require_subcommand(1);
  add_structure(design);
  add_loopshape(design);
  add_compose(design);
}

}  // namespace vsim::app
