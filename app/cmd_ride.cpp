// vsim ride MODEL --road iso8608:C --speed 20: ride figures (RMS, ISO 2631-1 weighted RMS)
// from the linearised model over an ISO 8608 road (docs/ride.md).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "linear_common.hpp"
#include "vsim/analysis/ride_linear.hpp"
#include "vsim/scenarios/ride_frequency.hpp"
#include "vsim/scenarios/road_input.hpp"

namespace vsim::app {

namespace {

scenarios::Iso8608 parse_road(const std::string& text) {
  try {
    return analysis::parse_iso8608_road(text);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError(std::string("--road ") + e.what());
  }
}

}  // namespace

void add_ride_command(CLI::App& app) {
  struct Options : LinearOptions {
    std::string road, out, plot;
    double speed = 0.0, n_min = 0.011, n_max = 2.83;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "ride",
      "Ride figures from the linearised model (open or closed loop) over an ISO 8608 "
      "road at constant speed: the RMS of every output, ISO 2631-1 weighted RMS (Wk, "
      "We) of accelerations, by integrating the road PSD through the frequency "
      "responses with the exact wheelbase delay; docs/ride.md");
  add_linear_options(cmd, *opt, false);
  cmd->add_option("--road", opt->road, "the road: iso8608:CLASS (A to H)")->required();
  cmd->add_option("--speed", opt->speed, "speed, m/s")->required();
  cmd->add_option("--outputs", opt->outputs, "comma-separated outputs (default: every output)");
  cmd->add_option("--n-min", opt->n_min,
                  "lowest spatial frequency of the road, cycles/m (default 0.011; 0: none)");
  cmd->add_option("--n-max", opt->n_max,
                  "highest spatial frequency of the road, cycles/m (default 2.83; inf: none, "
                  "a white road-velocity spectrum)");
  cmd->add_option("-o,--out", opt->out, "JSON file of the figures");
  cmd->add_option("--plot", opt->plot,
                  "PNG of the PSD of each output (through gnuplot; its data beside it as "
                  "FILE.csv)");
  cmd->callback([opt]() {
    scenarios::Iso8608 road = parse_road(opt->road);
    if (!(opt->speed > 0)) throw CLI::ValidationError("--speed: expected a positive speed in m/s");
    if (!(opt->n_min >= 0) || !(opt->n_max > opt->n_min))
      throw CLI::ValidationError("--n-min, --n-max: expected 0 <= n_min < n_max");
    road.n_min = opt->n_min;
    road.n_max = opt->n_max;
    scenarios::RideSpectrum spectrum;
    const analysis::RideLinear ride = analysis::ride_linear(
        linear_spec(*opt), road, opt->speed, opt->plot.empty() ? nullptr : &spectrum);
    const LinearProblem& p = ride.problem;
    const auto& wheels = ride.wheels;
    const auto& figures = ride.figures;

    std::printf(
        "%s on ISO 8608 class %c (Gd(n0) = %g m^3, n = %g .. %g cycles/m) at %g m/s%s\n",
        p.vehicle.model->name.c_str(), road.road_class, road.gd0, road.n_min, road.n_max,
        opt->speed,
        p.controller ? (", closed loop: " + p.controller->spec().name).c_str() : ", open loop");
    std::printf("  %-14s %-8s %13s %13s\n", "output", "unit", "rms", "rms_wk");
    nlohmann::ordered_json j;
    j["road"] = {{"iso8608",
                  {{"class", std::string(1, road.road_class)},
                   {"gd_n0", road.gd0},
                   {"n0", scenarios::kIso8608N0},
                   {"waviness", road.waviness},
                   {"n_min", road.n_min},
                   {"n_max", std::isfinite(road.n_max) ? nlohmann::ordered_json(road.n_max)
                                                       : nlohmann::ordered_json("inf")},
                   {"tracks", "independent left and right"}}}};
    j["speed"] = opt->speed;
    j["model"] = p.vehicle.model->name;
    j["model_file"] = opt->model;
    j["parameter_set"] = p.vehicle.active_set;
    j["controller"] =
        p.controller ? nlohmann::ordered_json(p.controller->spec().name) : nlohmann::ordered_json();
    j["operating_point"] = p.point_description;
    nlohmann::ordered_json wj;
    for (const auto& w : wheels)
      wj[w.input] = {{"x", w.x}, {"y", w.y}, {"track", w.right ? "right" : "left"}};
    j["wheels"] = wj;
    nlohmann::ordered_json outs;
    for (const auto& f : figures) {
      nlohmann::ordered_json e;
      e["unit"] = f.unit;
      e["rms"] = f.rms;
      if (f.weighted) {
        e["rms_wk"] = f.rms_wk;
        e["weighting"] = f.weighting == scenarios::Weighting::Wk ? "Wk" : "We";
        std::printf("  %-14s %-8s %13.6g %13.6g\n", f.name.c_str(), f.unit.c_str(), f.rms,
                    f.rms_wk);
      } else {
        std::printf("  %-14s %-8s %13.6g\n", f.name.c_str(), f.unit.c_str(), f.rms);
      }
      outs[f.name] = e;
    }
    j["outputs"] = outs;
    if (!opt->out.empty()) {
      write_atomic(opt->out, j.dump(2) + "\n");
      std::printf("written: %s\n", opt->out.c_str());
    }
    if (!opt->plot.empty()) {
      std::ostringstream os;
      os << "frequency_hz";
      for (const auto& f : figures) os << "," << f.name;
      os << "\n";
      char buf[40];
      for (std::size_t k = 0; k < spectrum.frequency.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.10g", spectrum.frequency[k]);
        os << buf;
        for (std::size_t o = 0; o < figures.size(); ++o) {
          std::snprintf(buf, sizeof buf, ",%.10g", spectrum.psd[o][k]);
          os << buf;
        }
        os << "\n";
      }
      const std::string csv = opt->plot + ".csv";
      write_atomic(csv, os.str());
      render::PlotOptions po;
      po.file = opt->plot;
      po.x_column = "frequency_hz";
      po.x_label = "frequency [Hz]";
      po.log_x = true;
      po.log_y = true;
      po.title = p.vehicle.model->name + ": PSD on ISO 8608 class " +
                 std::string(1, road.road_class) + " at " + short_number(opt->speed) + " m/s";
      for (const auto& f : figures) {
        po.signals.push_back(f.name);
        po.units[f.name] = f.unit.empty() ? "1/Hz" : "(" + f.unit + ")^2/Hz";
      }
      render::write_plot({{csv, p.vehicle.model->name}}, po);
      std::printf("written: %s\n         %s\n", opt->plot.c_str(), csv.c_str());
    }
  });
}

}  // namespace vsim::app
