// vsim: the command-line program. Thin: parses arguments and calls the libraries.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iomanip>
#include <iostream>

#include "vsim/core/element.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace {

using namespace vsim;

std::vector<std::pair<std::string, std::string>> parse_sets(const std::vector<std::string>& v) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& s : v) out.push_back(vehicles::parse_assignment(s, "--set"));
  return out;
}

const char* joint_type(const core::Body& b) {
  switch (b.joint) {
    case core::JointType::Revolute: return "revolute";
    case core::JointType::Prismatic: return "prismatic";
    case core::JointType::Fixed: return "fixed";
  }
  return "?";
}

const char* output_kind(core::OutputKind k) {
  using core::OutputKind;
  switch (k) {
    case OutputKind::JointPosition: return "joint_position";
    case OutputKind::JointVelocity: return "joint_velocity";
    case OutputKind::JointAcceleration: return "joint_acceleration";
    case OutputKind::PointPosition: return "point_position";
    case OutputKind::PointVelocity: return "point_velocity";
    case OutputKind::PointAcceleration: return "point_acceleration";
    case OutputKind::ElementQuantity: return "element";
    case OutputKind::InputValue: return "input";
  }
  return "?";
}

void print_info(const vehicles::Vehicle& v) {
  const core::Model& m = *v.model;
  std::cout << "model " << m.name << "  (" << v.file << ")\n";
  if (!v.description.empty()) std::cout << "  " << v.description << "\n";
  std::cout << "degrees of freedom: " << m.nv() << ", element states: " << m.nx()
            << ", DAE size: " << m.ny() << "\n";
  if (m.gravity.norm() > 0)
    std::cout << "gravity: " << m.gravity.transpose() << " m/s^2\n";
  else
    std::cout << "gravity: off\n";

  std::cout << "\nbodies:\n";
  for (const auto& b : m.bodies) {
    const std::string parent = b.parent >= 0 ? m.bodies[b.parent].name : "ground";
    std::cout << "  " << std::left << std::setw(16) << b.name << " mass " << std::setw(10)
              << b.mass << " parent " << std::setw(14) << parent << " joint " << std::setw(9)
              << joint_type(b) << (b.dof >= 0 ? " coordinate " + b.joint_name : "")
              << (b.virtual_link ? "  (massless link of a multi-axis joint)" : "") << "\n";
  }
  std::cout << "\ncoordinates (q):";
  for (int d = 0; d < m.nv(); ++d) std::cout << " " << m.dof_name(d);
  std::cout << "\n\nforce elements:\n";
  for (const auto& e : m.elements) {
    std::cout << "  " << std::left << std::setw(16) << e->name() << " " << std::setw(12)
              << e->type() << " quantities:";
    for (const auto& q : e->quantity_names()) std::cout << " " << q;
    std::cout << "\n";
  }
  std::cout << "\ninputs:\n";
  for (const auto& in : m.inputs)
    std::cout << "  " << std::left << std::setw(10) << in.name << " [" << in.unit << "] "
              << in.description << "\n";
  std::cout << "\noutputs:\n";
  for (const auto& o : m.outputs)
    std::cout << "  " << std::left << std::setw(12) << o.name << " [" << o.unit << "] "
              << output_kind(o.kind) << "\n";
  std::cout << "\nparameters" << (v.active_set.empty() ? "" : " (set " + v.active_set + ")")
            << ":\n";
  for (const auto& p : v.parameters)
    std::cout << "  " << std::left << std::setw(10) << p.name << " = " << std::setw(12)
              << p.value << " " << std::setw(10) << p.unit << " " << std::setw(10) << p.source
              << " " << p.doc << "\n";
  std::cout << "\nparameter sets:";
  if (v.parameter_sets.empty()) std::cout << " none";
  std::cout << "\n";
  for (const auto& s : v.parameter_sets) {
    std::cout << "  " << std::left << std::setw(10) << s.name << " " << s.doc << ":";
    for (const auto& [n, val] : s.values) std::cout << " " << n << "=" << val;
    std::cout << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "vsim: multibody vehicle simulation with active-suspension controllers in the loop.\n"
      "Models are URDF files with vsim elements; scenarios are YAML files. See docs/."};
  app.set_version_flag("--version", std::string("vsim ") + VSIM_VERSION);
  app.require_subcommand(1);

  std::string model_path, params, scenario_path, out_dir;
  std::vector<std::string> sets;

  auto* info = app.add_subcommand("info", "Describe a model: bodies, joints, DOF, inputs, "
                                          "outputs, parameters and parameter sets");
  info->add_option("MODEL", model_path, "model file (.urdf)")->required();
  info->add_option("--params", params, "parameter set to apply (e.g. soft, hard)");
  info->add_option("--set", sets, "override a parameter: name=value (repeatable)");

  auto* run = app.add_subcommand("run", "Run a scenario; writes DIR/timeseries.csv and "
                                        "DIR/summary.json");
  run->add_option("SCENARIO", scenario_path, "scenario file (.yaml)")->required();
  run->add_option("--out,-o", out_dir, "output directory (default: runs/<scenario name>)");
  run->add_option("--params", params, "parameter set, replacing the scenario's parameter_set");
  run->add_option("--set", sets,
                  "override a model parameter: name=value, applied after the scenario's "
                  "parameters (repeatable)");

  CLI11_PARSE(app, argc, argv);

  try {
    if (*info) {
      vehicles::LoadOptions lo{params, {}};
      for (const auto& [n, val] : parse_sets(sets)) lo.overrides.push_back({n, val});
      print_info(vehicles::load_vehicle(model_path, lo));
    } else if (*run) {
      const auto sc = scenarios::load_scenario(scenario_path);
      scenarios::RunOptions ro;
      ro.out_dir = out_dir;
      ro.parameter_set = params;
      ro.overrides = parse_sets(sets);
      const auto r = scenarios::run_scenario(sc, ro);
      std::printf("%s: %.6g s simulated in %.3f s wall (%ld steps, %ld rows)\n",
                  sc.name.c_str(), sc.duration, r.wall_time, r.stats.steps, r.rows);
      std::printf("  %-14s %-8s %13s %9s %13s %9s %13s\n", "signal", "unit", "min", "at [s]",
                  "max", "at [s]", "final");
      for (const auto& s : r.signals)
        std::printf("  %-14s %-8s %13.6g %9.4g %13.6g %9.4g %13.6g\n", s.name.c_str(),
                    s.unit.c_str(), s.min, s.t_min, s.max, s.t_max, s.final);
      std::printf("written: %s\n         %s\n", r.timeseries.string().c_str(),
                  r.summary.string().c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vsim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
