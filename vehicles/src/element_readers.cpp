// The readers of the core force elements and declarations: points, inputs, the description,
// struts (with the Sharp actuator), springs, line forces, moments and gravity
// (docs/file-formats.md).
#include "readers.hpp"
#include "vsim/core/elements.hpp"

namespace vsim::vehicles {

using core::Vec3;

namespace {

// frame="world" (default) or "body": the frame a direction is fixed in.
bool frame_is_body(const Reader& r) {
  const std::string f = r.str("frame", "world");
  if (f != "world" && f != "body") r.fail_attr("frame", "world or body");
  return f == "body";
}

// A load's magnitude gain * input + constant (core::LineForce, core::Moment).
template <class Params>
void read_magnitude(const BuildContext& ctx, const Reader& r, Params& p) {
  p.input = ctx.input_ref(r, "input");
  p.gain = r.number("gain", 1.0);
  p.constant = r.number("constant", 0.0);
  if (p.input < 0 && !r.has("constant")) r.fail("expected an 'input' or a 'constant' attribute");
}

}  // namespace

void read_point(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"name", "link", "xyz"});
  core::Point p;
  p.name = r.str("name");
  if (ctx.model().find_point(p.name) >= 0) r.fail("point '" + p.name + "' is declared twice");
  p.body = ctx.link_body(r, "link");
  p.position = r.vec3("xyz");
  ctx.model().points.push_back(p);
}

void read_input(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"name", "unit", "doc"});
  core::Input in{r.str("name"), r.str("unit", ""), r.str("doc", "")};
  if (ctx.model().find_input(in.name) >= 0) r.fail("input '" + in.name + "' is declared twice");
  ctx.model().inputs.push_back(in);
}

void read_description(BuildContext& ctx, const XMLElement* e) {
  ctx.reader(e).allow({});
  if (e->GetText()) ctx.vehicle.description = e->GetText();
}

void read_strut(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"name", "point1", "point2", "stiffness", "damping", "free_length", "preload", "actuator",
           "wn", "delta", "stroke", "rate_limit", "force_input"});
  core::Strut::Params p;
  const std::string name = ctx.element_name(r);
  p.point1 = ctx.point_ref(r, "point1");
  p.point2 = ctx.point_ref(r, "point2");
  if (p.point1 == p.point2) r.fail_attr("point2", "a point different from point1");
  p.stiffness = r.nonnegative("stiffness");
  p.damping = r.nonnegative("damping", 0.0);
  if (r.has("free_length")) p.free_length = r.positive("free_length");
  p.preload = ctx.read_preload(r);
  p.actuator_input = ctx.input_ref(r, "actuator");
  if (p.actuator_input >= 0) {
    p.wn = r.positive("wn");
    p.delta = r.positive("delta");
    if (r.has("stroke")) p.stroke = r.positive("stroke");
    if (r.has("rate_limit")) p.rate_limit = r.positive("rate_limit");
  } else if (r.has("wn") || r.has("delta") || r.has("stroke") || r.has("rate_limit")) {
    r.fail(
        "'wn', 'delta', 'stroke' and 'rate_limit' belong to the Sharp actuator; give "
        "'actuator' (its command input) or remove them");
  }
  p.force_input = ctx.input_ref(r, "force_input");
  ctx.add_element(r, std::make_unique<core::Strut>(name, p));
}

void read_spring(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"name", "point", "direction", "stiffness", "damping", "preload", "road", "lift_off"});
  core::PointSpring::Params p;
  const std::string name = ctx.element_name(r);
  p.point = ctx.point_ref(r, "point");
  p.direction = r.unit_vector("direction", Vec3::UnitZ());
  p.law.stiffness = r.nonnegative("stiffness");
  p.law.damping = r.nonnegative("damping", 0.0);
  p.law.preload = ctx.read_preload(r);
  p.road_input = ctx.input_ref(r, "road");
  p.law.lift_off = r.boolean("lift_off", false);
  ctx.add_element(r, std::make_unique<core::PointSpring>(name, p));
}

void read_line_force(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"name", "point", "direction", "frame", "input", "gain", "constant"});
  core::LineForce::Params p;
  const std::string name = ctx.element_name(r);
  p.point = ctx.point_ref(r, "point");
  p.direction = r.unit_vector("direction");
  p.body_frame = frame_is_body(r);
  read_magnitude(ctx, r, p);
  ctx.add_element(r, std::make_unique<core::LineForce>(name, p));
}

void read_moment(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"name", "link", "reaction_link", "axis", "frame", "input", "gain", "constant"});
  core::Moment::Params p;
  const std::string name = ctx.element_name(r);
  p.body1 = ctx.link_body(r, "link");
  if (p.body1 < 0) r.fail_attr("link", "a moving link (not the ground)");
  p.body2 = r.has("reaction_link") ? ctx.link_body(r, "reaction_link") : -1;
  if (p.body2 == p.body1 && p.body1 >= 0) r.fail_attr("reaction_link", "a link other than 'link'");
  p.axis = r.unit_vector("axis");
  p.body_frame = frame_is_body(r);
  read_magnitude(ctx, r, p);
  ctx.add_element(r, std::make_unique<core::Moment>(name, p));
}

void read_gravity(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"xyz"});
  ctx.model().gravity = r.vec3("xyz");
}

}  // namespace vsim::vehicles
