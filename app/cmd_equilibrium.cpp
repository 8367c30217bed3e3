// vsim equilibrium MODEL: the static equilibrium for constant inputs.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "linear_common.hpp"
#include "vsim/core/dae.hpp"

namespace vsim::app {

void add_equilibrium_command(CLI::App& app) {
  struct Options : LinearOptions {
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "equilibrium",
      "Static equilibrium for constant inputs (gravity as the model says): Newton on the "
      "constrained static equations; prints the coordinates and writes them as a YAML file "
      "usable with 'vsim linearise --at FILE' (scenarios use 'initial: equilibrium')");
  cmd->add_option("MODEL", opt->model, "model file (.urdf)")->required();
  cmd->add_option("--params", opt->params, "parameter set to apply (e.g. soft, hard)");
  cmd->add_option("--set", opt->sets, "override a parameter: name=value (repeatable)");
  cmd->add_option("--input-value", opt->operating_inputs,
                  "constant value of an input: name=value (repeatable; default 0)");
  cmd->add_option("-o,--out", opt->out, "YAML file for the equilibrium state");
  cmd->callback([opt]() {
    opt->at = "equilibrium";
    const LinearProblem p = prepare_linear_problem(*opt);
    const core::Model& m = *p.vehicle.model;
    Eigen::VectorXd yp(m.ny());
    core::MultibodyDae dae(m);
    dae.consistent_rates(p.point.y.data(), p.point.u, yp.data());
    const double residual = yp.segment(m.nv(), m.nv()).norm();
    const auto [g, gv] = dae.constraint_violation(p.point.y.data());
    std::ostringstream os;
    os << "# Static equilibrium of " << m.name << " (" << p.vehicle.file << ")"
       << (p.vehicle.active_set.empty() ? "" : ", parameter set " + p.vehicle.active_set)
       << ", written by vsim " << VSIM_VERSION << "\npositions:\n";
    char buf[64];
    for (int d = 0; d < m.nv(); ++d) {
      std::snprintf(buf, sizeof buf, "%.17g", p.point.y[d] + 0.0);
      os << "  " << m.dof_name(d) << ": " << buf << "\n";
    }
    if (p.point.u.any()) {  // only non-zero inputs; an empty mapping would read as null
      os << "inputs:\n";
      for (std::size_t i = 0; i < m.inputs.size(); ++i)
        if (p.point.u[static_cast<Eigen::Index>(i)] != 0.0) {
          std::snprintf(buf, sizeof buf, "%.17g", p.point.u[static_cast<Eigen::Index>(i)]);
          os << "  " << m.inputs[i].name << ": " << buf << "\n";
        }
    }
    std::printf("static equilibrium of %s: |accelerations| = %.3g, |g| = %.3g m, |Gv| = %.3g m/s\n",
                m.name.c_str(), residual, g, gv);
    for (int d = 0; d < m.nv(); ++d)
      std::printf("  %-16s %.10g\n", m.dof_name(d).c_str(), p.point.y[d]);
    if (!opt->out.empty()) {
      write_atomic(opt->out, os.str());
      std::printf("written: %s\n", opt->out.c_str());
    }
  });
}

}  // namespace vsim::app
