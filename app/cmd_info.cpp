// vsim info MODEL: what a model contains.
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "vsim/core/element.hpp"

namespace vsim::app {
namespace {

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
    case OutputKind::JointSum: return "joint_sum";
    case OutputKind::PointPosition: return "point_position";
    case OutputKind::PointVelocity: return "point_velocity";
    case OutputKind::PointAcceleration: return "point_acceleration";
    case OutputKind::ElementQuantity: return "element";
    case OutputKind::InputValue: return "input";
    case OutputKind::Combination: return "combination";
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
  if (m.constrained()) {
    std::cout << "\nconstraints (" << m.num_position_constraints() << " position, "
              << m.num_speed_constraints() << " speed; minimal coordinates: "
              << m.nv() - m.num_position_constraints() << " positions, "
              << m.nv() - m.num_position_constraints() - m.num_speed_constraints()
              << " speeds):\n";
    for (const auto& c : m.position_constraints)
      std::cout << "  " << std::left << std::setw(16) << c.name << " position  points "
                << m.points[static_cast<std::size_t>(c.point1)].name << " - "
                << m.points[static_cast<std::size_t>(c.point2)].name << " along ("
                << c.direction.transpose() << ")"
                << (c.frame_body >= 0 ? " of " + m.bodies[static_cast<std::size_t>(c.frame_body)].name : " (world)")
                << "\n";
    for (const auto& c : m.speed_constraints)
      std::cout << "  " << std::left << std::setw(16) << c.name << " speed     point "
                << m.points[static_cast<std::size_t>(c.point)].name << " + ("
                << (c.offset.array() + 0.0).transpose() << ") along ("
                << (c.direction.array() + 0.0).transpose() << ")\n";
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
    std::cout << "  " << std::left << std::setw(10) << p.name << " = " << std::setprecision(10) << std::setw(12)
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

void add_info_command(CLI::App& app) {
  struct Options {
    std::string model, params;
    std::vector<std::string> sets;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("info", "Describe a model: bodies, joints, DOF, inputs, "
                                         "outputs, parameters and parameter sets");
  cmd->add_option("MODEL", opt->model, "model file (.urdf)")->required();
  cmd->add_option("--params", opt->params, "parameter set to apply (e.g. soft, hard)");
  cmd->add_option("--set", opt->sets, "override a parameter: name=value (repeatable)");
  cmd->callback([opt]() {
    vehicles::LoadOptions lo{opt->params, parse_sets(opt->sets)};
    print_info(vehicles::load_vehicle(opt->model, lo));
  });
}

}  // namespace vsim::app
