// Shared by vsim linearise, modes and freqresp: loading the model, choosing the operating
// point and the channels, and writing linear models.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "vsim/controllers/controller.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/render/plot.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::app {

struct LinearOptions {
  std::string model, params, at = "equilibrium";
  std::vector<std::string> sets, operating_inputs;
  std::string inputs, outputs;  ///< comma-separated; empty: all the model declares
  std::string controller;       ///< controller file: linearise the closed loop
};

/// Adds MODEL, --params, --set, --at, --input-value and (if `channels`) --inputs/--outputs.
void add_linear_options(CLI::App* cmd, LinearOptions& o, bool channels);

struct LinearProblem {
  vehicles::Vehicle vehicle;
  core::OperatingPoint point;
  std::string point_description;  ///< "equilibrium", "nominal" or the file
  std::vector<int> inputs, outputs;
  /// The controller in the loop (--controller), or null.
  std::shared_ptr<controllers::LoopController> controller;
};

LinearProblem prepare_linear_problem(const LinearOptions& o);
core::LinearModel linearise(const LinearProblem& p);

/// Writes `text` to `path` as PATH.partial, renamed into place once complete.
void write_atomic(const std::string& path, const std::string& text);

/// Plot options for a CSV whose first column is omega_rad_s (log-scaled axis).
render::PlotOptions frequency_plot(const std::string& file, const std::string& title);

enum class LinearFormat { Json, Matlab, Csv };
LinearFormat linear_format(const std::string& format, const std::string& out_file);

/// Writes the model in `format` to `out` (a file; for CSV a prefix: out_A.csv ... out_D.csv),
/// or to standard output when `out` is empty (not for CSV).
void write_linear_model(const core::LinearModel& L, const LinearProblem& p, LinearFormat format,
                        const std::string& out);

}  // namespace vsim::app
