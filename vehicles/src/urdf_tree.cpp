// The URDF part of a model file: links and joints checked (names, inertia, joint types,
// one parent per link) with file:line errors, parsed by urdfdom (its log captured into one
// error), and turned into the body tree; multi-axis joints become chains of single-axis joints
// through massless links (docs/decisions.md). Visuals are kept for the renderer.
#include <map>
#include <mutex>
#include <set>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>

#include "readers.hpp"
#include "vsim/files/expression.hpp"

namespace vsim::vehicles {

using core::Vec3;
using files::format_number;

namespace {

// Captures urdfdom's console_bridge messages so they end up in our single error.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors = true;
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
  bool errors = false;
};

core::Transform pose_of(const urdf::Pose& p) {
  double r, pi, y;
  p.rotation.getRPY(r, pi, y);
  return {core::rpy_rotation({r, pi, y}), {p.position.x, p.position.y, p.position.z}};
}

// Checks the links and joints before urdfdom sees them (urdfdom only logs what it rejects, without
// a line); returns the joints in document order.
std::vector<std::string> validate_urdf(BuildContext& ctx, const XMLElement* robot) {
  std::map<std::string, std::pair<std::string, int>> child_of;  // link -> joint, line
  std::vector<std::string> joint_order;
  std::set<std::string> link_names;
  for (auto* l : children(robot, "link")) {
    Reader r(ctx.file(), l);
    const std::string n = r.str("name");
    if (!link_names.insert(n).second) r.fail("link '" + n + "' is declared twice");
    ctx.link_line[n] = r.line();
    if (auto* in = l->FirstChildElement("inertial")) {
      auto* mass = in->FirstChildElement("mass");
      if (!mass) Reader(ctx.file(), in).fail("expected a <mass value=...> element");
      const double mv = Reader(ctx.file(), mass).nonnegative("value");
      auto* I = in->FirstChildElement("inertia");
      if (!I) Reader(ctx.file(), in).fail("expected an <inertia ixx=... /> element");
      Reader ri(ctx.file(), I);
      // URDF requires all six entries.
      const double ixx = ri.nonnegative("ixx"), iyy = ri.nonnegative("iyy"),
                   izz = ri.nonnegative("izz");
      const double ixy = ri.number("ixy"), ixz = ri.number("ixz"), iyz = ri.number("iyz");
      core::Mat3 Im;
      Im << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
      const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<core::Mat3>(Im).eigenvalues();
      const double tol = 1e-9 * std::max(1.0, ev.cwiseAbs().maxCoeff());
      if (ev.minCoeff() < -tol || ev[0] + ev[1] < ev[2] - tol)
        ri.fail("the inertia matrix is not physical: its principal moments " +
                format_number(ev[0]) + ", " + format_number(ev[1]) + ", " + format_number(ev[2]) +
                " must be non-negative and satisfy the triangle inequality");
      (void)mv;
    }
  }
  static const std::set<std::string> types = {"fixed",     "revolute", "continuous",
                                              "prismatic", "planar",   "floating"};
  std::set<std::string> joint_names;
  for (auto* j : children(robot, "joint")) {
    Reader r(ctx.file(), j);
    const std::string n = r.str("name");
    if (!joint_names.insert(n).second) r.fail("joint '" + n + "' is declared twice");
    ctx.joint_line[n] = r.line();
    const std::string t = r.str("type");
    if (!types.count(t))
      r.fail_attr("type", "one of fixed, revolute, continuous, prismatic, planar, floating");
    std::string parent_link;
    for (const char* tag : {"parent", "child"}) {
      auto* pc = j->FirstChildElement(tag);
      if (!pc) r.fail(std::string("expected a <") + tag + " link=\"...\"/> element");
      Reader rp(ctx.file(), pc);
      const std::string ln = rp.str("link");
      if (!link_names.count(ln)) rp.fail_name("link", "link", link_names);
      if (std::string(tag) == "parent") {
        parent_link = ln;
        continue;
      }
      if (ln == parent_link) r.fail("its child link '" + ln + "' is also its parent");
      if (auto it = child_of.find(ln); it != child_of.end())
        rp.fail("link '" + ln + "' is already the child of joint '" + it->second.first +
                "' (line " + std::to_string(it->second.second) + "); a link has one parent joint");
      child_of[ln] = {n, r.line()};
    }
    if (auto* ax = j->FirstChildElement("axis")) Reader(ctx.file(), ax).unit_vector("xyz");
    if (auto* o = j->FirstChildElement("origin")) {
      Reader ro(ctx.file(), o);
      ro.vec3("xyz", Vec3::Zero());
      ro.vec3("rpy", Vec3::Zero());
    }
    joint_order.push_back(n);
  }
  return joint_order;
}

// URDF <visual> elements, kept for the renderer. Mesh files are relative to the model file.
void read_visuals(BuildContext& ctx, const urdf::Link& link) {
  for (const auto& v : link.visual_array) {
    if (!v || !v->geometry) continue;
    Visual vis;
    vis.link = link.name;
    vis.body = link.name == ctx.ground ? -1 : ctx.body_of.at(link.name);
    vis.origin = pose_of(v->origin);
    switch (v->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*v->geometry);
        vis.shape = Visual::Shape::Box;
        vis.size = {b.dim.x, b.dim.y, b.dim.z};
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*v->geometry);
        vis.shape = Visual::Shape::Cylinder;
        vis.radius = c.radius;
        vis.length = c.length;
        break;
      }
      case urdf::Geometry::SPHERE:
        vis.shape = Visual::Shape::Sphere;
        vis.radius = static_cast<const urdf::Sphere&>(*v->geometry).radius;
        break;
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*v->geometry);
        vis.shape = Visual::Shape::Mesh;
        std::string f = m.filename;
        if (f.rfind("file://", 0) == 0) f = f.substr(7);
        if (f.find("://") != std::string::npos)
          throw LoadError(ctx.file() + ":" + std::to_string(ctx.link_line[link.name]) +
                          ": <link name=\"" + link.name + "\">: mesh filename \"" + m.filename +
                          "\": expected a path relative to the model file or file://PATH "
                          "(package:// URLs are not resolved)");
        std::filesystem::path mp(f);
        vis.mesh = mp.is_absolute() ? mp : std::filesystem::path(ctx.file()).parent_path() / mp;
        vis.scale = {m.scale.x, m.scale.y, m.scale.z};
        break;
      }
    }
    if (v->material && (v->material->color.r != 0 || v->material->color.g != 0 ||
                        v->material->color.b != 0 || v->material->color.a != 0)) {
      vis.has_color = true;
      vis.rgba[0] = v->material->color.r;
      vis.rgba[1] = v->material->color.g;
      vis.rgba[2] = v->material->color.b;
      vis.rgba[3] = v->material->color.a;
    }
    ctx.vehicle.visuals.push_back(std::move(vis));
  }
}

int add_body(BuildContext& ctx, const std::string& name, int parent, core::JointType type,
             const std::string& coord, const core::Transform& X_tree, const Vec3& axis,
             bool virtual_link) {
  core::Body b;
  b.name = name;
  b.parent = parent;
  b.joint = type;
  b.joint_name = coord;
  b.X_tree = X_tree;
  b.axis = axis;
  b.virtual_link = virtual_link;
  ctx.model().bodies.push_back(b);
  return static_cast<int>(ctx.model().bodies.size()) - 1;
}

void add_joint(BuildContext& ctx, const urdf::Joint& j, const urdf::Link& child) {
  using core::JointType;
  const int parent = ctx.body_of.at(j.parent_link_name);
  const core::Transform X = pose_of(j.parent_to_joint_origin_transform);
  Vec3 axis(j.axis.x, j.axis.y, j.axis.z);
  if (axis.norm() < 1e-12) axis = Vec3::UnitX();
  axis.normalize();
  int body = -1;
  const std::string& n = j.name;
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      body = add_body(ctx, child.name, parent, JointType::Revolute, n, X, axis, false);
      break;
    case urdf::Joint::PRISMATIC:
      body = add_body(ctx, child.name, parent, JointType::Prismatic, n, X, axis, false);
      break;
    case urdf::Joint::FIXED:
      body = add_body(ctx, child.name, parent, JointType::Fixed, "", X, axis, false);
      break;
    case urdf::Joint::PLANAR: {
      // Two translations in the plane normal to the axis, then the rotation about it: t1
      // along the first of the joint frame's x, y, z axes that is not parallel to the axis,
      // t2 along the next one, both projected into the plane (axis y: t1 = x, t2 = z).
      Vec3 t1 = Vec3::Zero(), t2 = Vec3::Zero();
      for (int k = 0; k < 3; ++k) {
        const Vec3 e = Vec3::Unit(k);
        const Vec3 in_plane = e - axis * axis.dot(e);
        if (in_plane.norm() < 1e-6) continue;
        if (t1.isZero()) {
          t1 = in_plane.normalized();
        } else if (t2.isZero()) {
          const Vec3 rest = in_plane - t1 * t1.dot(in_plane);
          if (rest.norm() > 1e-6) t2 = rest.normalized();  // else only rounding is left
        }
      }
      int b = add_body(ctx, n + "/t1", parent, JointType::Prismatic, n + ".t1", X, t1, true);
      b = add_body(ctx, n + "/t2", b, JointType::Prismatic, n + ".t2", {}, t2, true);
      body = add_body(ctx, child.name, b, JointType::Revolute, n + ".r", {}, axis, false);
      break;
    }
    case urdf::Joint::FLOATING: {
      // x, y, z translations, then yaw (z), pitch (y), roll (x) intrinsic rotations (ISO 8855
      // Tait-Bryan order). Singular at pitch = +-90 degrees.
      int b =
          add_body(ctx, n + "/x", parent, JointType::Prismatic, n + ".x", X, Vec3::UnitX(), true);
      b = add_body(ctx, n + "/y", b, JointType::Prismatic, n + ".y", {}, Vec3::UnitY(), true);
      b = add_body(ctx, n + "/z", b, JointType::Prismatic, n + ".z", {}, Vec3::UnitZ(), true);
      b = add_body(ctx, n + "/yaw", b, JointType::Revolute, n + ".yaw", {}, Vec3::UnitZ(), true);
      b = add_body(ctx, n + "/pitch", b, JointType::Revolute, n + ".pitch", {}, Vec3::UnitY(),
                   true);
      body =
          add_body(ctx, child.name, b, JointType::Revolute, n + ".roll", {}, Vec3::UnitX(), false);
      break;
    }
    default:
      throw LoadError(ctx.file() + ":" + std::to_string(ctx.joint_line[n]) + ": joint '" + n +
                      "' has an unsupported type");
  }
  core::Body& b = ctx.model().bodies[body];
  if (child.inertial) {
    const core::Transform Ti = pose_of(child.inertial->origin);
    const auto& in = *child.inertial;
    core::Mat3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    b.mass = in.mass;
    b.com = Ti.p;
    b.inertia = Ti.R * I * Ti.R.transpose();
  }
  ctx.body_of[child.name] = body;
}

void build_tree(BuildContext& ctx, const XMLElement* robot, const tinyxml2::XMLDocument& doc,
                const std::vector<std::string>& joint_order) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  CaptureHandler capture;
  // console_bridge's output handler is one per process: models loaded on several threads
  // (vsim sweep -j N) take turns here, so each captures only its own messages.
  static std::mutex console_mutex;
  std::unique_lock<std::mutex> console_lock(console_mutex);
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDF(printer.CStr());
  } catch (const std::exception& e) {
    capture.messages += e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  console_lock.unlock();
  if (!urdf || capture.errors) {
    // Locate the element urdfdom complains about: its messages name it in [brackets].
    int line = robot->GetLineNum();
    const auto& msg = capture.messages;
    if (auto a = msg.find('['), b = msg.find(']'); a != std::string::npos && b > a) {
      const std::string n = msg.substr(a + 1, b - a - 1);
      if (ctx.joint_line.count(n))
        line = ctx.joint_line[n];
      else if (ctx.link_line.count(n))
        line = ctx.link_line[n];
    }
    throw LoadError(ctx.file() + ":" + std::to_string(line) +
                    ": invalid URDF: " + (msg.empty() ? "urdfdom rejected the model" : msg));
  }
  auto root = urdf->getRoot();
  ctx.ground = root->name;
  if (root->inertial && root->inertial->mass > 0)
    throw LoadError(ctx.file() + ":" + std::to_string(ctx.link_line[ctx.ground]) +
                    ": <link name=\"" + ctx.ground +
                    "\">: the root link is the ground (fixed to the world); it must not have "
                    "mass. Add a link for the ground, e.g. <link name=\"world\"/>, as parent");
  ctx.body_of[ctx.ground] = -1;
  // Place joints in document order, parents first.
  std::vector<std::string> pending = joint_order;
  while (!pending.empty()) {
    std::vector<std::string> next;
    for (const auto& jn : pending) {
      auto joint = urdf->getJoint(jn);
      if (!ctx.body_of.count(joint->parent_link_name)) {
        next.push_back(jn);
        continue;
      }
      add_joint(ctx, *joint, *urdf->getLink(joint->child_link_name));
    }
    if (next.size() == pending.size())
      throw LoadError(ctx.file() + ":" + std::to_string(ctx.joint_line[next.front()]) +
                      ": joint '" + next.front() + "' is not connected to the root link '" +
                      ctx.ground + "'");
    pending = std::move(next);
  }
  for (auto& [name, link] : urdf->links_)
    if (name != ctx.ground && !ctx.body_of.count(name))
      throw LoadError(ctx.file() + ":" + std::to_string(ctx.link_line[name]) + ": link '" + name +
                      "' is not connected to the tree");
  for (auto& [name, link] : urdf->links_) read_visuals(ctx, *link);
}

}  // namespace

void read_urdf_tree(BuildContext& ctx, const XMLElement* robot, const tinyxml2::XMLDocument& doc) {
  build_tree(ctx, robot, doc, validate_urdf(ctx, robot));
}

}  // namespace vsim::vehicles
