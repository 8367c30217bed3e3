// vsim linearise MODEL: a linear state-space model for control design.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "linear_common.hpp"

namespace vsim::app {

void add_linearise_command(CLI::App& app) {
  struct Options : LinearOptions {
    std::string format, out;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "linearise",
      "Linearise a model about an operating point: dx/dt = A x + B u, y = C x + D u, with named "
      "states, inputs and outputs, as JSON, MATLAB/Octave (.m, AutoSim's MatrixA..MatrixD) or "
      "CSV (one file per matrix). With --controller FILE: the closed loop of model and controller "
      "(controller states appended, commanded inputs removed)");
  cmd->alias("linearize");
  add_linear_options(cmd, *opt, true);
  cmd->add_option("--format", opt->format,
                  "json, matlab or csv (default: from the -o extension, else json)");
  cmd->add_option("-o,--out", opt->out,
                  "output file (default: standard output); for csv a prefix for PREFIX_A.csv ... "
                  "PREFIX_D.csv");
  cmd->callback([opt]() {
    const LinearFormat f = linear_format(opt->format, opt->out);
    const LinearProblem p = prepare_linear_problem(*opt);
    const lti::StateSpace L = analysis::linearise(p);
    write_linear_model(L, p, f, opt->out);
    if (!opt->out.empty())
      std::fprintf(stderr, "vsim: linear model of %s (%zu states, %zu inputs, %zu outputs) "
                           "written to %s\n",
                   p.vehicle.model->name.c_str(), L.states.size(), p.inputs.size(),
                   p.outputs.size(), opt->out.c_str());
  });
}

}  // namespace vsim::app
