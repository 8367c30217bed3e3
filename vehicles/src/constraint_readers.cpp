// The readers of the constraints (docs/file-formats.md): loops (position constraints between
// points of two links), rolling wheels and speed constraints (velocity constraints A(q) v = 0).
#include <cmath>

#include "readers.hpp"

namespace vsim::vehicles {

using core::Vec3;

namespace {

// frame="world" (default) or frame="link NAME": the body whose axes carry the direction.
int direction_frame(const BuildContext& ctx, const Reader& r) {
  const std::string f = r.str("frame", "world");
  if (f == "world") return -1;
  if (f.rfind("link ", 0) == 0) {
    const std::string ln = f.substr(5);
    auto it = ctx.body_of.find(ln);
    if (it == ctx.body_of.end())
      r.fail_attr(
          "frame", "world or \"link NAME\" with NAME a declared link (links: " + [&] {
            std::string l;
            for (auto& n : ctx.link_names()) l += (l.empty() ? "" : ", ") + n;
            return l;
          }() + ")");
    return it->second;
  }
  r.fail_attr("frame", "world or \"link NAME\"");
}

// direction="x y z" in frame="world" or "link NAME".
template <class Constraint>
void read_direction(const BuildContext& ctx, const Reader& r, Constraint& c) {
  c.direction = r.unit_vector("direction");
  c.frame_body = direction_frame(ctx, r);
}

// Appends c with the coordinates its dependent="..." prefers (position or speed constraint).
template <class Constraint>
void add_constraint(BuildContext& ctx, const Reader& r, std::vector<Constraint>& list,
                    const Constraint& c, bool position) {
  ctx.read_dependents(r, position, static_cast<int>(list.size()));
  list.push_back(c);
}

}  // namespace

void read_loop(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"name", "point1", "point2", "direction", "frame", "dependent"});
  core::PositionConstraint c;
  c.name = ctx.constraint_name(r);
  c.point1 = ctx.point_ref(r, "point1");
  c.point2 = ctx.point_ref(r, "point2");
  if (c.point1 == c.point2) r.fail_attr("point2", "a point different from point1");
  const auto& pts = ctx.model().points;
  if (pts[c.point1].body == pts[c.point2].body)
    r.fail("point1 and point2 are on the same link; a loop joins points of two links");
  read_direction(ctx, r, c);
  add_constraint(ctx, r, ctx.model().position_constraints, c, true);
}

void read_rolling(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"name", "wheel_link", "centre_point", "radius", "forward", "up", "dependent"});
  core::SpeedConstraint c;
  c.name = ctx.constraint_name(r);
  const int wheel = ctx.link_body(r, "wheel_link");
  if (wheel < 0) r.fail_attr("wheel_link", "a moving link (not the ground)");
  c.point = ctx.point_ref(r, "centre_point");
  if (ctx.model().points[c.point].body != wheel)
    r.fail_attr("centre_point", "a point on link '" + r.str("wheel_link") + "'");
  const double radius = r.positive("radius");
  const Vec3 forward = r.unit_vector("forward", Vec3::UnitX());
  const Vec3 up = r.unit_vector("up", Vec3::UnitZ());
  if (std::fabs(forward.dot(up)) > 1e-9)
    r.fail_attr("up", "a direction perpendicular to 'forward'");
  c.direction = forward;
  c.offset = -radius * up;
  auto& list = ctx.model().speed_constraints;
  if (r.has("dependent")) {
    ctx.read_dependents(r, false, static_cast<int>(list.size()));
  } else {
    // The wheel's own spin coordinate, as AutoSim's rolling constraints make rq(wheel)
    // dependent; resolved after finalize like an explicit dependent="...".
    const auto& b = ctx.model().bodies[static_cast<std::size_t>(wheel)];
    if (b.joint != core::JointType::Fixed)
      ctx.add_dependents(r, false, static_cast<int>(list.size()), {b.joint_name}, c.name);
  }
  list.push_back(c);
}

void read_speed_constraint(BuildContext& ctx, const XMLElement* e) {
  Reader r(ctx.file(), e);
  r.allow({"name", "point", "direction", "frame", "offset", "dependent"});
  core::SpeedConstraint c;
  c.name = ctx.constraint_name(r);
  c.point = ctx.point_ref(r, "point");
  if (ctx.model().points[c.point].body < 0)
    r.fail_attr("point", "a point on a moving link (a ground point has no velocity)");
  read_direction(ctx, r, c);
  c.offset = r.vec3("offset", Vec3::Zero());
  add_constraint(ctx, r, ctx.model().speed_constraints, c, false);
}

}  // namespace vsim::vehicles
