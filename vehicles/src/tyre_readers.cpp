// The readers of the tyres/ elements (docs/file-formats.md, "vsim:tyre", "vsim:wheel_torque").
// A vsim:tyre is read by the function of its type (the table below, which also writes the
// "expected" message of the type attribute); what every type shares, the wheel, the contact
// geometry and the vertical law, is read once.
#include <cmath>
#include <iostream>
#include <sstream>

#include "readers.hpp"
#include "vsim/files/expression.hpp"
#include "vsim/tyres/elements.hpp"
#include "vsim/tyres/tyre.hpp"

namespace vsim::vehicles {

using core::Vec3;

namespace {

// The wheel link must turn on a single revolute/continuous joint: its spin.
int wheel_link(const BuildContext& ctx, const Reader& r, const char* attr) {
  const int b = ctx.link_body(r, attr);
  if (b < 0) r.fail_attr(attr, "a moving wheel link (not the ground)");
  if (ctx.model().bodies[static_cast<std::size_t>(b)].joint != core::JointType::Revolute)
    r.fail_attr(attr, "a wheel link on a revolute or continuous joint (its spin)");
  return b;
}

// "x y; x y; ...": a piecewise-linear gate table (repeated x = step; ends held).
core::PiecewiseLinear gate_table(const Reader& r, const char* attr) {
  const std::string text = r.str(attr);
  const std::string expected =
      "a table \"x y; x y; ...\" of numbers with non-decreasing x (a repeated x is a step)";
  std::vector<std::pair<double, double>> rows;
  std::istringstream rows_in(text);
  for (std::string row; std::getline(rows_in, row, ';');) {
    std::istringstream is(row);
    std::string a, b, extra;
    if (!(is >> a)) continue;
    if (!(is >> b) || (is >> extra)) r.fail_attr(attr, expected);
    auto x = files::parse_number(a), y = files::parse_number(b);
    if (!x || !y) r.fail_attr(attr, expected);
    rows.push_back({*x, *y});
  }
  if (rows.empty()) r.fail_attr(attr, expected);
  try {
    return core::PiecewiseLinear(rows);
  } catch (const core::Error& err) {
    r.fail_attr(attr, expected + " (" + err.what() + ")");
  }
}

// What every tyre type reads first: its name, the wheel, the road's up and forward directions
// and the wheel centre (a declared point on the wheel link, or the wheel link's origin).
struct Wheel {
  std::string name;
  int body = -1, centre = -1;
  Vec3 up, forward;
};

Wheel read_wheel(BuildContext& ctx, const Reader& r) {
  Wheel w;
  w.body = wheel_link(ctx, r, "wheel");
  w.up = r.unit_vector("up", Vec3::UnitZ());
  w.forward = r.unit_vector("forward", Vec3::UnitX());
  if (std::fabs(w.forward.dot(w.up)) > 1e-9)
    r.fail_attr("forward", "a direction perpendicular to 'up'");
  w.name = ctx.element_name(r);
  auto& m = ctx.model();
  if (r.has("centre")) {
    w.centre = ctx.point_ref(r, "centre");
    if (m.points[static_cast<std::size_t>(w.centre)].body != w.body)
      r.fail_attr("centre", "a point on link '" + r.str("wheel") + "'");
    return w;
  }
  core::Point p{w.name + ".centre", w.body, Vec3::Zero()};
  if (m.find_point(p.name) >= 0) r.fail("point '" + p.name + "' already exists");
  m.points.push_back(p);
  w.centre = static_cast<int>(m.points.size()) - 1;
  return w;
}

// The radius: the attribute, else the characteristic's unloaded radius (if it defines one).
double read_radius(const Reader& r, const tyres::TyreModel* characteristic) {
  if (r.has("radius")) return r.positive("radius");
  if (characteristic && characteristic->unloaded_radius() > 0)
    return characteristic->unloaded_radius();
  r.fail_attr("radius",
              "the wheel radius (m), a positive number" +
                  std::string(characteristic ? " (this tyre characteristic defines none)" : ""));
}

// The compliant tyres' contact: geometry, road input and the vertical law with its preload.
struct Contact {
  tyres::ContactGeometry geometry;
  core::ContactLaw law;
};

Contact read_contact(BuildContext& ctx, const Reader& r, const Wheel& w, double radius) {
  Contact c{{w.centre, radius, w.up, ctx.input_ref(r, "road")}, {}};
  c.law.stiffness = r.positive("kt");
  c.law.damping = r.nonnegative("ct", 0.0);
  c.law.lift_off = r.boolean("lift_off", true);
  c.law.preload = ctx.read_preload(r);
  return c;
}

// No slip (T2): the contact point `radius` below the centre has no velocity along forward; the
// constraint is NAME.no_slip and makes the wheel's spin dependent unless dependent="..." says
// otherwise.
void add_no_slip(BuildContext& ctx, const Reader& r, const Wheel& w, double radius) {
  auto& m = ctx.model();
  core::SpeedConstraint c;
  c.name = w.name + ".no_slip";
  ctx.claim_name(r, c.name);
  ctx.add_constraint_line(r, c.name);
  c.point = w.centre;
  c.direction = w.forward;
  c.offset = -radius * w.up;
  const int index = static_cast<int>(m.speed_constraints.size());
  if (r.has("dependent"))
    ctx.read_dependents(r, false, index);
  else
    ctx.add_dependents(r, false, index, {m.bodies[static_cast<std::size_t>(w.body)].joint_name},
                       c.name);
  m.speed_constraints.push_back(c);
}

// type="rolling" (T3): a rigid disc rolling without slip on a compliant virtual road.
void read_rolling_tyre(BuildContext& ctx, const Reader& r) {
  r.allow({"name", "wheel", "centre", "type", "radius", "kt", "ct", "road", "preload", "up",
           "forward", "dependent", "lift_off"});
  const Wheel w = read_wheel(ctx, r);
  const double radius = read_radius(r, nullptr);
  const Contact c = read_contact(ctx, r, w, radius);
  ctx.add_element(r, std::make_unique<tyres::VerticalContact>(
                         w.name, tyres::VerticalContact::Params{c.geometry, c.law}));
  add_no_slip(ctx, r, w, radius);
}

// type="rigid" (T4): the centre keeps its nominal height above the flat road (a position
// constraint NAME.height between a ground point NAME.ground and the centre, along up), and
// the wheel rolls without slip.
void read_rigid_tyre(BuildContext& ctx, const Reader& r) {
  r.allow({"name", "wheel", "centre", "type", "radius", "up", "forward", "dependent"});
  const Wheel w = read_wheel(ctx, r);
  const double radius = read_radius(r, nullptr);
  auto& m = ctx.model();
  if (m.find_point(w.name + ".ground") >= 0) r.fail("point '" + w.name + ".ground' already exists");
  m.points.push_back(core::Point{w.name + ".ground", -1, Vec3::Zero()});
  core::PositionConstraint pc;
  pc.name = w.name + ".height";
  ctx.add_constraint_line(r, pc.name);
  pc.point1 = static_cast<int>(m.points.size()) - 1;
  pc.point2 = w.centre;
  pc.direction = w.up;
  m.position_constraints.push_back(pc);
  add_no_slip(ctx, r, w, radius);
}

// type="magic_formula" (T5): a tyre characteristic (mf1987 or a .tir file, relative to the
// model file) at the contact patch, with slip relaxation.
void read_magic_formula_tyre(BuildContext& ctx, const Reader& r) {
  r.allow({"name",
           "wheel",
           "centre",
           "type",
           "model",
           "radius",
           "kt",
           "ct",
           "road",
           "preload",
           "up",
           "forward",
           "relaxation_length",
           "low_speed",
           "lift_off",
           "lateral",
           "relaxation_length_y",
           "pressure",
           "pressure_change",
           "moments",
           "limits",
           "equations",
           "alpha_star",
           "turn_slip"});
  const Wheel w = read_wheel(ctx, r);
  std::string spec = r.str("model");
  if (spec != "mf1987") {
    std::filesystem::path p(spec);
    if (p.is_relative()) p = std::filesystem::path(ctx.file()).parent_path() / p;
    spec = p.string();
  }
  // .tir options (docs/tyres.md, "Options"); the characteristic checks their values.
  tyres::TyreOptions topt;
  if (r.has("pressure")) topt.pressure = r.positive("pressure");
  if (r.has("limits")) topt.limits = r.str("limits");
  if (r.has("equations")) topt.equations = r.str("equations");
  if (r.has("alpha_star")) topt.alpha_star = r.str("alpha_star");
  topt.turn_slip = r.boolean("turn_slip", false);
  std::shared_ptr<const tyres::TyreModel> characteristic;
  try {
    characteristic = tyres::make_tyre(spec, topt);
  } catch (const std::exception& err) {
    r.fail("attribute 'model': " + std::string(err.what()));
  }
  for (const auto& warning : characteristic->warnings()) std::cerr << warning << "\n";
  const double radius = read_radius(r, characteristic.get());
  const Contact c = read_contact(ctx, r, w, radius);

  tyres::SlipRelaxationTyre::Params p;
  p.contact = c.geometry;
  p.law = c.law;
  p.model = characteristic;
  p.axis = ctx.model().bodies[static_cast<std::size_t>(w.body)].axis;
  p.forward = w.forward;
  p.relaxation_length = r.has("relaxation_length") ? r.positive("relaxation_length") : 0.0;
  p.low_speed = r.positive("low_speed", 1.0);
  p.lateral = r.boolean("lateral", false);
  if (!p.lateral && r.has("relaxation_length_y"))
    r.fail("'relaxation_length_y' needs lateral=\"true\"");
  p.relaxation_length_y = r.has("relaxation_length_y") ? r.positive("relaxation_length_y") : 0.0;
  p.pressure_input = ctx.input_ref(r, "pressure_change");
  if (p.pressure_input >= 0 && !(characteristic->inflation_pressure() > 0))
    r.fail_attr("pressure_change",
                "a tyre characteristic with an inflation pressure dependence (a .tir file "
                "with [OPERATING_CONDITIONS] NOMPRES; '" +
                    r.str("model") + "' has none)");
  p.moments = r.boolean("moments", false);
  if (p.moments && characteristic->type() == "mf1987")
    r.fail_attr("moments", "false with model=\"mf1987\" (it has no moments; a .tir file has)");
  ctx.add_element(r, std::make_unique<tyres::SlipRelaxationTyre>(w.name, p));
}

struct TyreType {
  const char* type;
  const char* description;  // for the "expected" message; may be empty
  void (*read)(BuildContext&, const Reader&);
};

constexpr TyreType kTyreTypes[] = {
    {"rolling", "rigid disc rolling without slip on a compliant virtual road", read_rolling_tyre},
    {"rigid", "rigid wheel, no slip", read_rigid_tyre},
    {"magic_formula", "", read_magic_formula_tyre},
};

// "rolling (...), rigid (...) or magic_formula".
std::string tyre_type_list() {
  std::string list;
  const std::size_t n = std::size(kTyreTypes);
  for (std::size_t i = 0; i < n; ++i) {
    const TyreType& t = kTyreTypes[i];
    list += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + t.type;
    if (*t.description) list += std::string(" (") + t.description + ")";
  }
  return list;
}

}  // namespace

void read_tyre(BuildContext& ctx, const XMLElement* e) {
  const Reader r = ctx.reader(e);
  const std::string type = r.str("type");
  for (const TyreType& t : kTyreTypes)
    if (type == t.type) return t.read(ctx, r);
  r.fail_attr("type", tyre_type_list());
}

void read_wheel_torque(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"name", "wheel", "reaction", "brake_reaction", "outboard", "drive", "drive_gain",
           "brake", "brake_gain", "brake_stick_angle", "drive_spin_gate", "drive_speed_gate",
           "brake_spin_gate", "brake_speed_gate", "forward", "up"});
  tyres::WheelTorque::Params p;
  const std::string name = ctx.element_name(r);
  p.wheel_body = wheel_link(ctx, r, "wheel");
  p.reaction_body = ctx.link_body(r, "reaction");
  if (p.reaction_body == p.wheel_body) r.fail_attr("reaction", "a link other than 'wheel'");
  if (r.has("brake_reaction")) {
    p.brake_reaction_body = ctx.link_body(r, "brake_reaction");
    if (p.brake_reaction_body == p.wheel_body)
      r.fail_attr("brake_reaction", "a link other than 'wheel'");
    p.outboard = r.number("outboard", 1.0);
    if (!(p.outboard >= 0 && p.outboard <= 1))
      r.fail_attr("outboard",
                  "a number from 0 (brake reaction on 'reaction') to 1 (on 'brake_reaction')");
  } else if (r.has("outboard")) {
    r.fail("'outboard' needs 'brake_reaction' (the link that takes the outboard brake's reaction)");
  }
  p.axis = ctx.model().bodies[static_cast<std::size_t>(p.wheel_body)].axis;
  p.up = r.unit_vector("up", Vec3::UnitZ());
  p.forward = r.unit_vector("forward", Vec3::UnitX());
  if (std::fabs(p.forward.dot(p.up)) > 1e-9)
    r.fail_attr("forward", "a direction perpendicular to 'up'");
  p.drive_input = ctx.input_ref(r, "drive");
  p.brake_input = ctx.input_ref(r, "brake");
  if (p.drive_input < 0 && p.brake_input < 0)
    r.fail("expected a 'drive' or a 'brake' attribute (the name of an input)");
  for (const char* a : {"drive_gain", "drive_spin_gate", "drive_speed_gate"})
    if (p.drive_input < 0 && r.has(a)) r.fail("'" + std::string(a) + "' needs 'drive'");
  for (const char* a : {"brake_gain", "brake_spin_gate", "brake_speed_gate", "brake_stick_angle"})
    if (p.brake_input < 0 && r.has(a)) r.fail("'" + std::string(a) + "' needs 'brake'");
  p.drive_gain = r.number("drive_gain", 1.0);
  p.brake_gain = r.number("brake_gain", 1.0);
  p.brake_stick_angle = r.positive("brake_stick_angle", 1e-3);
  if ((p.has_drive_spin = r.has("drive_spin_gate")))
    p.drive_spin_gate = gate_table(r, "drive_spin_gate");
  if ((p.has_drive_speed = r.has("drive_speed_gate")))
    p.drive_speed_gate = gate_table(r, "drive_speed_gate");
  if ((p.has_brake_spin = r.has("brake_spin_gate")))
    p.brake_spin_gate = gate_table(r, "brake_spin_gate");
  if ((p.has_brake_speed = r.has("brake_speed_gate")))
    p.brake_speed_gate = gate_table(r, "brake_speed_gate");
  ctx.add_element(r, std::make_unique<tyres::WheelTorque>(name, p));
}

}  // namespace vsim::vehicles
