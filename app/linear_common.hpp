// Shared by the linear-model commands (linearise, modes, freqresp, equilibrium, passivity,
// design): their options, mapped onto analysis::LinearProblemSpec, and writing files.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "vsim/analysis/linear_problem.hpp"
#include "vsim/lti/state_space.hpp"
#include "vsim/render/plot.hpp"

namespace vsim::app {

using analysis::LinearProblem;

struct LinearOptions {
  std::string model, params, at = "equilibrium";
  std::vector<std::string> sets, operating_inputs;
  std::string inputs, outputs;  ///< comma-separated; empty: all the model declares
  std::string controller;       ///< controller file: linearise the closed loop
};

/// Adds MODEL, --params, --set, --at, --input-value and (if `channels`) --inputs/--outputs.
void add_linear_options(CLI::App* cmd, LinearOptions& o, bool channels);

/// The options as a problem spec (--set parsed, channel lists split).
analysis::LinearProblemSpec linear_spec(const LinearOptions& o);

/// analysis::prepare_linear_problem(linear_spec(o)).
LinearProblem prepare_linear_problem(const LinearOptions& o);

/// Writes `text` to `path` as PATH.partial, renamed into place once complete.
void write_atomic(const std::string& path, const std::string& text);

/// Plot options for a CSV whose first column is omega_rad_s (log-scaled axis).
render::PlotOptions frequency_plot(const std::string& file, const std::string& title);

enum class LinearFormat { Json, Matlab, Csv };
LinearFormat linear_format(const std::string& format, const std::string& out_file);

/// Writes the model in `format` to `out` (a file; for CSV a prefix: out_A.csv ... out_D.csv),
/// or to standard output when `out` is empty (not for CSV).
void write_linear_model(const lti::StateSpace& L, const LinearProblem& p, LinearFormat format,
                        const std::string& out);

}  // namespace vsim::app
