// vsim tyre TYRE --fz ... --slip ...: tyre characteristic curves as CSV (and a PNG plot).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "linear_common.hpp"
#include "render_common.hpp"
#include "vsim/render/plot.hpp"
#include "vsim/tyres/magic_formula.hpp"
#include "vsim/tyres/tyre.hpp"

namespace vsim::app {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxRows = 1000000;

double parse_number(const std::string& text, const std::string& option) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v))
    throw CLI::ValidationError(option + ": expected a number, found '" + text + "'");
  return v;
}

// "FROM:TO:STEP" (TO included when the steps land on it) or "A[,B...]".
std::vector<double> parse_values(const std::string& text, const std::string& option) {
  std::vector<double> v;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
    if (parts.size() != 3 || text.back() == ':')
      throw CLI::ValidationError(option + ": expected FROM:TO:STEP, found '" + text + "'");
    const double from = parse_number(parts[0], option), to = parse_number(parts[1], option),
                 step = parse_number(parts[2], option);
    if (step == 0.0 || (to - from) * step < 0.0)
      throw CLI::ValidationError(
          option + ": STEP must be non-zero and lead from FROM to TO, found '" + text + "'");
    const double n = std::floor((to - from) / step + 1e-9);
    if (n + 1.0 > static_cast<double>(kMaxRows))
      throw CLI::ValidationError(option + ": '" + text + "' gives more than " +
                                 std::to_string(kMaxRows) + " values");
    for (long i = 0; i <= static_cast<long>(n); ++i)
      v.push_back(from + static_cast<double>(i) * step);
    return v;
  }
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ',');) v.push_back(parse_number(p, option));
  if (v.empty() || text.back() == ',')
    throw CLI::ValidationError(option + ": expected A[,B...] or FROM:TO:STEP, found '" + text +
                               "'");
  return v;
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x + 0.0);  // + 0.0: no "-0"
  return buf;
}

}  // namespace

void add_tyre_command(CLI::App& app) {
  struct Options {
    std::string tyre, fz, slip, slip_angle = "0", out, plot;
    double camber = 0.0, speed = 10.0;
    tyres::TyreOptions tyre_options;
    bool check = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "tyre",
      "Print tyre characteristic curves as CSV with the columns fz,slip,slip_angle,fx,fy,mz,mx,my: "
      "one row per load, slip angle and slip. Units SI, ISO/TYDEX W-axes (docs/tyres.md): fz in "
      "N, slip is the longitudinal slip RATIO (not percent; positive when driving), slip_angle in "
      "rad (positive gives a negative, rightward fy), fx and fy in N, mz (aligning), mx "
      "(overturning) and my (rolling resistance) in N m");
  cmd->add_option("TYRE", opt->tyre,
                  "the built-in 'mf1987' (the thesis's 1987 Magic Formula) or a .tir file "
                  "(Magic Formula 5.2 or 6.1, SI units)")
      ->required();
  cmd->add_option("--fz", opt->fz, "vertical loads, N: A[,B...] or FROM:TO:STEP")->required();
  cmd->add_option("--slip", opt->slip,
                  "longitudinal slip ratios (-; 0.1 = 10 %): FROM:TO:STEP or A[,B...]")
      ->required();
  cmd->add_option("--slip-angle", opt->slip_angle,
                  "slip angles, rad: FROM:TO:STEP or A[,B...] (default 0)");
  cmd->add_option("--camber", opt->camber, "inclination angle, rad (default 0)");
  cmd->add_option("--speed", opt->speed,
                  "forward speed of the wheel, m/s (default 10; only its sign matters to the "
                  "Magic Formula's aligning moment)");
  cmd->add_option("--pressure", opt->tyre_options.pressure,
                  "inflation pressure, Pa (default: the file's INFLPRES)");
  cmd->add_option("--limits", opt->tyre_options.limits,
                  "the file's validity ranges: clip (default; inputs outside are evaluated at "
                  "the limit, as MF-Tyre does), warn (clip and say so) or off")
      ->check(CLI::IsMember({"clip", "warn", "off"}));
  cmd->add_option("--equations", opt->tyre_options.equations,
                  "mf-tyre (default: TNO MF-Tyre's equations) or book (Pacejka's book, 3rd ed.; "
                  "docs/tyres.md tables the differences)")
      ->check(CLI::IsMember({"mf-tyre", "book"}));
  cmd->add_option("--alpha-star", opt->tyre_options.alpha_star,
                  "tan (alpha* = tan alpha, gamma* = sin gamma, the book's 4.E3/4.E4) or plain "
                  "(MF-Tyre; the default except for --equations book with MF 6.x)")
      ->check(CLI::IsMember({"tan", "plain"}));
  cmd->add_flag("--turn-slip", opt->tyre_options.turn_slip,
                "evaluate with turn slip (refused: turn slip is not modelled)");
  cmd->add_flag("--check", opt->check,
                "also list on standard error what the file gave (keys used, accepted without "
                "being modelled, defaulted) and which rows the validity ranges clip");
  cmd->add_option("-o,--output", opt->out, "CSV file (default: standard output)");
  cmd->add_option("--plot", opt->plot,
                  "also write a PNG of the curves (through gnuplot): fx (and fy, mz for .tir "
                  "tyres) against the slip, or against the slip angle when only one slip is "
                  "given; one curve per load and slip angle (or slip)");
  cmd->callback([opt]() {
    const std::vector<double> fzs = parse_values(opt->fz, "--fz");
    const std::vector<double> slips = parse_values(opt->slip, "--slip");
    const std::vector<double> angles = parse_values(opt->slip_angle, "--slip-angle");
    if (!std::isfinite(opt->camber)) throw CLI::ValidationError("--camber: expected a number");
    if (!std::isfinite(opt->speed)) throw CLI::ValidationError("--speed: expected a number");
    if (fzs.size() * slips.size() * angles.size() > kMaxRows)
      throw CLI::ValidationError("--fz, --slip, --slip-angle: more than " +
                                 std::to_string(kMaxRows) + " rows");
    const auto tyre = tyres::make_tyre(opt->tyre, opt->tyre_options);  // file errors: exit 1
    for (const auto& w : tyre->warnings()) std::cerr << w << "\n";
    const auto* mf = dynamic_cast<const tyres::MagicFormulaTyre*>(tyre.get());
    if (opt->check) std::cerr << (mf ? mf->check_report() : opt->tyre + ": built-in\n");
    std::size_t n_clipped = 0;

    // Rows in the order fz, slip angle, slip; each (fz, angle) or (fz, slip) is one curve.
    const bool over_slip = slips.size() > 1 || angles.size() == 1;
    std::ostringstream csv;
    csv << "fz,slip,slip_angle,fx,fy,mz,mx,my\n";
    struct Curve {
      std::string label;
      std::ostringstream rows;
    };
    std::vector<std::unique_ptr<Curve>> curves;
    for (double fz : fzs) {
      const auto& outer = over_slip ? angles : slips;
      const auto& inner = over_slip ? slips : angles;
      for (double o : outer) {
        auto c = std::make_unique<Curve>();
        c->label = "fz " + fmt(fz) + " N, " +
                   (over_slip ? "slip angle " + fmt(o) + " rad" : "slip " + fmt(o));
        for (double i : inner) {
          tyres::SlipInput in;
          in.fz = fz;
          in.kappa = over_slip ? i : o;
          in.alpha = over_slip ? o : i;
          in.gamma = opt->camber;
          in.vx = opt->speed;
          const tyres::TyreForces f = tyre->forces(in);
          // No silent NaN: a non-finite force or moment (e.g. from a coefficient of 1e308) is
          // an error naming the first one and the row.
          for (const auto& [name, value] : {std::pair<const char*, double>{"fx", f.fx},
                                            {"fy", f.fy},
                                            {"mz", f.mz},
                                            {"mx", f.mx},
                                            {"my", f.my}})
            if (!std::isfinite(value))
              throw std::runtime_error(opt->tyre + ": " + name + " is not finite (" + fmt(value) +
                                       ") at fz " + fmt(in.fz) + " N, slip " + fmt(in.kappa) +
                                       ", slip_angle " + fmt(in.alpha) +
                                       " rad: check the file's coefficients");
          const std::string row = fmt(in.fz) + "," + fmt(in.kappa) + "," + fmt(in.alpha) + "," +
                                  fmt(f.fx) + "," + fmt(f.fy) + "," + fmt(f.mz) + "," + fmt(f.mx) +
                                  "," + fmt(f.my) + "\n";
          if (opt->check && mf) {
            const auto clipped = mf->clipped(in);
            if (!clipped.empty() && n_clipped++ < 20) {
              std::cerr << "  would clip at fz " << fmt(in.fz) << ", slip " << fmt(in.kappa)
                        << ", slip_angle " << fmt(in.alpha) << ":";
              for (const auto& what : clipped) std::cerr << " " << what << ";";
              std::cerr << "\n";
            }
          }
          csv << row;
          c->rows << fmt(over_slip ? in.kappa : in.alpha) << "," << fmt(f.fx) << "," << fmt(f.fy)
                  << "," << fmt(f.mz) << "\n";
        }
        curves.push_back(std::move(c));
      }
    }
    if (opt->check && mf)
      std::cerr << "  " << n_clipped << " row(s) outside the validity ranges"
                << (n_clipped > 20 ? " (the first 20 listed)" : "") << "\n";
    if (opt->out.empty())
      std::cout << csv.str();
    else
      write_atomic(opt->out, csv.str());

    if (!opt->plot.empty()) {
      // One small CSV per curve (the plotter overlays files), in a private temporary directory.
      std::string templ = (fs::temp_directory_path() / "vsim-tyre-XXXXXX").string();
      if (!mkdtemp(templ.data()))
        throw std::runtime_error("--plot: cannot create a temporary directory");
      const fs::path dir = templ;
      struct Cleanup {
        fs::path d;
        ~Cleanup() {
          std::error_code ec;
          fs::remove_all(d, ec);
        }
      } cleanup{dir};
      const std::string x = over_slip ? "slip" : "slip_angle";
      std::vector<render::PlotRun> runs;
      for (std::size_t k = 0; k < curves.size(); ++k) {
        const fs::path file = dir / ("curve" + std::to_string(k) + ".csv");
        std::ofstream f(file);
        f << x << ",fx,fy,mz\n" << curves[k]->rows.str();
        if (!f) throw std::runtime_error("--plot: cannot write " + file.string());
        runs.push_back({file, curves[k]->label});
      }
      render::PlotOptions po;
      po.file = opt->plot;
      po.x_column = x;
      po.x_label = over_slip ? "slip ratio [-]" : "slip angle [rad]";
      po.title = std::string(tyre->source()) + " (" + std::string(tyre->type()) + ")";
      po.signals = {"fx"};
      if (tyre->type() != "mf1987") po.signals = {"fx", "fy", "mz"};
      po.units = {{"fx", "N"}, {"fy", "N"}, {"mz", "N m"}};
      render::write_plot(runs, po);
      std::fprintf(stderr, "written: %s\n", opt->plot.c_str());
    }
  });
}

}  // namespace vsim::app
