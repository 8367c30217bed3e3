#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <initializer_list>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "vsim/core/elements.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/core/signal.hpp"
#include "vsim/tyres/elements.hpp"
#include "vsim/tyres/tyre.hpp"
#include "vsim/files/expression.hpp"
#include "vsim/files/xml_reader.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::vehicles {

using core::Vec3;
using files::evaluate_expression;
using files::ExpressionError;
using files::format_number;
using files::NameLookup;
using files::parse_number;
using files::substitute_expressions;
using tinyxml2::XMLElement;

const Parameter* Vehicle::find_parameter(const std::string& name) const {
  for (const auto& p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

std::pair<std::string, std::string> parse_assignment(const std::string& text,
                                                     const std::string& what) {
  auto trim = [](std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    std::size_t b = 0;
    while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    return s.substr(b);
  };
  const auto eq = text.find('=');
  const std::string name = eq == std::string::npos ? "" : trim(text.substr(0, eq));
  const std::string value = eq == std::string::npos ? "" : trim(text.substr(eq + 1));
  if (name.empty() || value.empty())
    throw LoadError(what + " \"" + text + "\": expected name=value");
  return {name, value};
}

namespace {

constexpr const char* kPrefix = "vsim:";

bool is_vsim(const XMLElement* e, const char* tag) {
  return std::string(e->Name()) == std::string(kPrefix) + tag;
}

using Reader = files::XmlReader<LoadError>;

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

std::vector<const XMLElement*> children(const XMLElement* parent, const char* name = nullptr) {
  std::vector<const XMLElement*> out;
  for (auto* c = parent->FirstChildElement(name); c; c = c->NextSiblingElement(name))
    out.push_back(c);
  return out;
}

class Builder {
 public:
  Builder(std::string file, const LoadOptions& opts) : file_(std::move(file)), opts_(opts) {}

  Vehicle build(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
      throw LoadError(file_ + ":" + std::to_string(doc.ErrorLineNum()) +
                      ": malformed XML: " + (doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
    XMLElement* robot = doc.RootElement();
    if (!robot || std::string(robot->Name()) != "robot")
      throw LoadError(file_ + ":" + std::to_string(robot ? robot->GetLineNum() : 1) +
                      ": expected the root element <robot>");
    vehicle_.file = file_;
    vehicle_.model = std::make_unique<core::Model>();
    core::Model& m = *vehicle_.model;
    m.name = robot->Attribute("name") ? robot->Attribute("name") : "";
    if (auto* d = robot->FirstChildElement("vsim:description")) {
      Reader(file_, d).allow({});
      if (d->GetText()) vehicle_.description = d->GetText();
    }

    check_placement(robot, true);
    for (const char* single : {"vsim:gravity", "vsim:description"}) {
      const auto found = children(robot, single);
      if (found.size() > 1) Reader(file_, found[1]).fail("may appear only once per model");
    }
    read_parameters(robot);
    substitute(robot);
    validate_urdf(robot);
    build_tree(robot, doc);
    for (auto* e : children(robot)) {
      if (is_vsim(e, "point")) read_point(e);
      else if (is_vsim(e, "input")) read_input(e);
    }
    for (auto* e : children(robot)) {
      const std::string tag = e->Name();
      if (tag.rfind(kPrefix, 0) != 0) continue;  // URDF, read by urdfdom
      const ElementKind* kind = find_kind(tag.substr(std::string(kPrefix).size()));
      if (!kind)
        Reader(file_, e).fail("unknown vsim element; expected one of " + element_kind_list());
      if (kind->read) (this->*kind->read)(e);
    }
    try {
      m.finalize();
    } catch (const core::Error& err) {
      throw LoadError(file_ + where_of(m, err) + ": " + err.what());
    }
    resolve_dependents();
    if (!auto_preload_.empty()) {
      try {
        vehicle_.auto_preloads = core::preload_to_nominal(m, auto_preload_);
      } catch (const core::Error& err) {
        throw LoadError(file_ + ":" + std::to_string(auto_preload_line_.front()) + ": " + err.what());
      }
    }
    for (auto* e : children(robot, "vsim:output")) read_output(e);
    return std::move(vehicle_);
  }

 private:
  // vsim elements belong directly under <robot> (vsim:set under vsim:parameter_set); anywhere
  // else they would be silently ignored, so they are errors.
  void check_placement(const XMLElement* e, bool top) {
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string n = c->Name();
      const bool vsim = n.rfind(kPrefix, 0) == 0;
      const bool ok = top || (is_vsim(e, "parameter_set") && n == "vsim:set");
      if (vsim && !ok)
        Reader(file_, c).fail("vsim elements must be direct children of <robot>" +
                              std::string(is_vsim(c, "set") ? " (vsim:set belongs in a vsim:parameter_set)" : ""));
      if (top && n == "vsim:set")
        Reader(file_, c).fail("vsim:set belongs inside a vsim:parameter_set");
      check_placement(c, false);
    }
  }

  // --- parameters -----------------------------------------------------------------------
  void read_parameters(XMLElement* robot) {
    std::vector<std::pair<const XMLElement*, std::string>> decls;  // element, default expr
    std::set<std::string> names;
    for (auto* e : children(robot, "vsim:parameter")) {
      Reader r(file_, e);
      r.allow({"name", "value", "unit", "doc", "min", "max"});
      const std::string name = r.str("name");
      bool identifier = std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_';
      for (char c : name) identifier = identifier && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
      if (!identifier)
        r.fail_attr("name", "a name of letters, digits and '_' not starting with a digit");
      if (name == "pi") r.fail_attr("name", "a name other than 'pi' (the constant)");
      if (!names.insert(name).second) r.fail("parameter '" + name + "' is declared twice");
      decls.push_back({e, r.str("value")});
    }
    std::map<std::string, int> set_lines;  // "set/name" -> line of its vsim:set
    for (auto* e : children(robot, "vsim:parameter_set")) {
      Reader r(file_, e);
      r.allow({"name", "doc"});
      ParameterSet set{r.str("name"), r.str("doc", ""), {}};
      for (auto& other : vehicle_.parameter_sets)
        if (other.name == set.name) r.fail("parameter set '" + set.name + "' is declared twice");
      for (auto* s : children(e, "vsim:set")) {
        Reader rs(file_, s);
        rs.allow({"name", "value"});
        const std::string n = rs.str("name");
        if (!names.count(n)) rs.fail_name("name", "parameter", names);
        if (set_lines.count(set.name + "/" + n))
          rs.fail("parameter '" + n + "' is set twice in parameter set '" + set.name +
                  "' (first on line " + std::to_string(set_lines[set.name + "/" + n]) + ")");
        set.values.push_back({n, rs.str("value")});
        set_lines[set.name + "/" + n] = rs.line();
      }
      vehicle_.parameter_sets.push_back(std::move(set));
    }
    struct Choice {
      std::string expr, source;
      int line = 0;  ///< line of the vsim:set it came from, 0 for overrides
    };
    std::map<std::string, Choice> chosen;
    if (!opts_.parameter_set.empty()) {
      const ParameterSet* set = nullptr;
      for (auto& s : vehicle_.parameter_sets)
        if (s.name == opts_.parameter_set) set = &s;
      if (!set) {
        std::string list;
        for (auto& s : vehicle_.parameter_sets) list += (list.empty() ? "" : ", ") + s.name;
        throw LoadError(file_ + ": unknown parameter set '" + opts_.parameter_set +
                        "'; this model has: " + (list.empty() ? "none" : list));
      }
      for (auto& [n, v] : set->values) chosen[n] = {v, "set " + set->name, set_lines[set->name + "/" + n]};
      vehicle_.active_set = set->name;
    }
    for (const auto& o : opts_.overrides) {
      const std::string origin = o.origin.empty() ? "--set " + o.name + "=" + o.value : o.origin;
      if (!names.count(o.name)) {
        std::string list;
        for (auto& s : names) list += (list.empty() ? "" : ", ") + s;
        if (o.origin.empty())
          throw LoadError(file_ + ": " + origin + ": unknown parameter '" + o.name +
                          "'; this model has: " + list);
        throw LoadError(origin + ": unknown parameter '" + o.name + "' of model " + file_ +
                        "; this model has: " + list);
      }
      chosen[o.name] = {o.value, origin, 0};
    }
    // Evaluate in declaration order; a parameter may use the ones declared before it.
    for (auto& [e, dflt] : decls) {
      Reader r(file_, e);
      Parameter p;
      p.name = r.str("name");
      p.unit = r.str("unit", "");
      p.doc = r.str("doc", "");
      p.line = r.line();
      std::string expr = dflt;
      p.source = "default";
      int set_line = 0;
      if (auto it = chosen.find(p.name); it != chosen.end()) {
        expr = it->second.expr;
        p.source = it->second.source;
        set_line = it->second.line;
      }
      try {
        p.value = evaluate_expression(expr, lookup());
      } catch (const ExpressionError& err) {
        if (set_line > 0)
          throw LoadError(file_ + ":" + std::to_string(set_line) + ": <vsim:set name=\"" +
                          p.name + "\"> (from " + p.source + "): attribute 'value': " + err.what());
        r.fail(std::string(p.source == "default" ? "attribute 'value'" : "value (from " + p.source + ")") +
               ": " + err.what());
      }
      if (set_line > 0) {  // a set value out of range is reported where it is written
        const std::string at = file_ + ":" + std::to_string(set_line) + ": <vsim:set name=\"" +
                               p.name + "\">: value " + format_number(p.value) + " (from " +
                               p.source + ") is ";
        const std::string decl = " of the parameter declared on line " + std::to_string(r.line());
        if (r.has("min") && p.value < r.number("min"))
          throw LoadError(at + "below the minimum " + r.str("min") + decl);
        if (r.has("max") && p.value > r.number("max"))
          throw LoadError(at + "above the maximum " + r.str("max") + decl);
      }
      if (r.has("min") && p.value < r.number("min"))
        r.fail("value " + format_number(p.value) + (p.source == "default" ? "" : " (from " + p.source + ")") +
               " is below the minimum " + r.str("min"));
      if (r.has("max") && p.value > r.number("max"))
        r.fail("value " + format_number(p.value) + (p.source == "default" ? "" : " (from " + p.source + ")") +
               " is above the maximum " + r.str("max"));
      values_[p.name] = p.value;
      vehicle_.parameters.push_back(p);
    }
  }

  NameLookup lookup() const {
    return [this](const std::string& n) -> std::optional<double> {
      auto it = values_.find(n);
      if (it == values_.end()) return std::nullopt;
      return it->second;
    };
  }

  void substitute(XMLElement* e) {
    if (!is_vsim(e, "parameter") && !is_vsim(e, "set")) {
      for (auto* a = e->FirstAttribute(); a; a = a->Next()) {
        const std::string v = a->Value();
        if (v.find("${") == std::string::npos) continue;
        try {
          e->SetAttribute(a->Name(), substitute_expressions(v, lookup()).c_str());
        } catch (const ExpressionError& err) {
          Reader(file_, e).fail("attribute '" + std::string(a->Name()) + "': " + err.what());
        }
      }
    }
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) substitute(c);
  }

  // --- URDF part ------------------------------------------------------------------------
  void validate_urdf(const XMLElement* robot) {
    std::set<std::string> link_names;
    for (auto* l : children(robot, "link")) {
      Reader r(file_, l);
      const std::string n = r.str("name");
      if (!link_names.insert(n).second) r.fail("link '" + n + "' is declared twice");
      link_line_[n] = r.line();
      if (auto* in = l->FirstChildElement("inertial")) {
        auto* mass = in->FirstChildElement("mass");
        if (!mass) Reader(file_, in).fail("expected a <mass value=...> element");
        const double mv = Reader(file_, mass).nonnegative("value");
        auto* I = in->FirstChildElement("inertia");
        if (!I) Reader(file_, in).fail("expected an <inertia ixx=... /> element");
        Reader ri(file_, I);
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
                  format_number(ev[0]) + ", " + format_number(ev[1]) + ", " +
                  format_number(ev[2]) + " must be non-negative and satisfy the triangle inequality");
        (void)mv;
      }
    }
    static const std::set<std::string> types = {"fixed", "revolute", "continuous",
                                                "prismatic", "planar", "floating"};
    std::set<std::string> joint_names;
    for (auto* j : children(robot, "joint")) {
      Reader r(file_, j);
      const std::string n = r.str("name");
      if (!joint_names.insert(n).second) r.fail("joint '" + n + "' is declared twice");
      joint_line_[n] = r.line();
      const std::string t = r.str("type");
      if (!types.count(t))
        r.fail_attr("type", "one of fixed, revolute, continuous, prismatic, planar, floating");
      std::string parent_link;
      for (const char* tag : {"parent", "child"}) {
        auto* pc = j->FirstChildElement(tag);
        if (!pc) r.fail(std::string("expected a <") + tag + " link=\"...\"/> element");
        Reader rp(file_, pc);
        const std::string ln = rp.str("link");
        if (!link_names.count(ln)) rp.fail_name("link", "link", link_names);
        if (std::string(tag) == "parent") {
          parent_link = ln;
          continue;
        }
        if (ln == parent_link) r.fail("its child link '" + ln + "' is also its parent");
        if (auto it = child_of_.find(ln); it != child_of_.end())
          rp.fail("link '" + ln + "' is already the child of joint '" + it->second.first +
                  "' (line " + std::to_string(it->second.second) +
                  "); a link has one parent joint");
        child_of_[ln] = {n, r.line()};
      }
      if (auto* ax = j->FirstChildElement("axis")) Reader(file_, ax).unit_vector("xyz");
      if (auto* o = j->FirstChildElement("origin")) {
        Reader ro(file_, o);
        ro.vec3("xyz", Vec3::Zero());
        ro.vec3("rpy", Vec3::Zero());
      }
      joint_order_.push_back(n);
    }
  }

  void build_tree(XMLElement* robot, tinyxml2::XMLDocument& doc) {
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
        if (joint_line_.count(n)) line = joint_line_[n];
        else if (link_line_.count(n)) line = link_line_[n];
      }
      throw LoadError(file_ + ":" + std::to_string(line) + ": invalid URDF: " +
                      (msg.empty() ? "urdfdom rejected the model" : msg));
    }
    core::Model& m = *vehicle_.model;
    auto root = urdf->getRoot();
    ground_ = root->name;
    if (root->inertial && root->inertial->mass > 0)
      throw LoadError(file_ + ":" + std::to_string(link_line_[ground_]) + ": <link name=\"" +
                      ground_ +
                      "\">: the root link is the ground (fixed to the world); it must not have "
                      "mass. Add a link for the ground, e.g. <link name=\"world\"/>, as parent");
    body_of_[ground_] = -1;
    // Place joints in document order, parents first.
    std::vector<std::string> pending = joint_order_;
    while (!pending.empty()) {
      std::vector<std::string> next;
      for (const auto& jn : pending) {
        auto joint = urdf->getJoint(jn);
        if (!body_of_.count(joint->parent_link_name)) {
          next.push_back(jn);
          continue;
        }
        add_joint(*joint, *urdf->getLink(joint->child_link_name));
      }
      if (next.size() == pending.size())
        throw LoadError(file_ + ":" + std::to_string(joint_line_[next.front()]) +
                        ": joint '" + next.front() + "' is not connected to the root link '" +
                        ground_ + "'");
      pending = std::move(next);
    }
    for (auto& [name, link] : urdf->links_)
      if (name != ground_ && !body_of_.count(name))
        throw LoadError(file_ + ":" + std::to_string(link_line_[name]) + ": link '" + name +
                        "' is not connected to the tree");
    for (auto& [name, link] : urdf->links_) read_visuals(*link);
    (void)m;
  }

  // URDF <visual> elements, kept for the renderer. Mesh files are relative to the model file.
  void read_visuals(const urdf::Link& link) {
    for (const auto& v : link.visual_array) {
      if (!v || !v->geometry) continue;
      Visual vis;
      vis.link = link.name;
      vis.body = link.name == ground_ ? -1 : body_of_.at(link.name);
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
            throw LoadError(file_ + ":" + std::to_string(link_line_[link.name]) + ": <link name=\"" +
                            link.name + "\">: mesh filename \"" + m.filename +
                            "\": expected a path relative to the model file or file://PATH "
                            "(package:// URLs are not resolved)");
          std::filesystem::path mp(f);
          vis.mesh = mp.is_absolute() ? mp : std::filesystem::path(file_).parent_path() / mp;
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
      vehicle_.visuals.push_back(std::move(vis));
    }
  }

  static core::Transform pose_of(const urdf::Pose& p) {
    double r, pi, y;
    p.rotation.getRPY(r, pi, y);
    return {core::rpy_rotation({r, pi, y}), {p.position.x, p.position.y, p.position.z}};
  }

  int add_body(const std::string& name, int parent, core::JointType type,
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
    vehicle_.model->bodies.push_back(b);
    return static_cast<int>(vehicle_.model->bodies.size()) - 1;
  }

  void add_joint(const urdf::Joint& j, const urdf::Link& child) {
    using core::JointType;
    const int parent = body_of_.at(j.parent_link_name);
    const core::Transform X = pose_of(j.parent_to_joint_origin_transform);
    Vec3 axis(j.axis.x, j.axis.y, j.axis.z);
    if (axis.norm() < 1e-12) axis = Vec3::UnitX();
    axis.normalize();
    int body = -1;
    const std::string& n = j.name;
    switch (j.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        body = add_body(child.name, parent, JointType::Revolute, n, X, axis, false);
        break;
      case urdf::Joint::PRISMATIC:
        body = add_body(child.name, parent, JointType::Prismatic, n, X, axis, false);
        break;
      case urdf::Joint::FIXED:
        body = add_body(child.name, parent, JointType::Fixed, "", X, axis, false);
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
        int b = add_body(n + "/t1", parent, JointType::Prismatic, n + ".t1", X, t1, true);
        b = add_body(n + "/t2", b, JointType::Prismatic, n + ".t2", {}, t2, true);
        body = add_body(child.name, b, JointType::Revolute, n + ".r", {}, axis, false);
        break;
      }
      case urdf::Joint::FLOATING: {
        // x, y, z translations, then yaw (z), pitch (y), roll (x) intrinsic rotations (ISO 8855
        // Tait-Bryan order). Singular at pitch = +-90 degrees.
        int b = add_body(n + "/x", parent, JointType::Prismatic, n + ".x", X, Vec3::UnitX(), true);
        b = add_body(n + "/y", b, JointType::Prismatic, n + ".y", {}, Vec3::UnitY(), true);
        b = add_body(n + "/z", b, JointType::Prismatic, n + ".z", {}, Vec3::UnitZ(), true);
        b = add_body(n + "/yaw", b, JointType::Revolute, n + ".yaw", {}, Vec3::UnitZ(), true);
        b = add_body(n + "/pitch", b, JointType::Revolute, n + ".pitch", {}, Vec3::UnitY(), true);
        body = add_body(child.name, b, JointType::Revolute, n + ".roll", {}, Vec3::UnitX(), false);
        break;
      }
      default:
        throw LoadError(file_ + ":" + std::to_string(joint_line_[n]) + ": joint '" + n +
                        "' has an unsupported type");
    }
    core::Body& b = vehicle_.model->bodies[body];
    if (child.inertial) {
      const core::Transform Ti = pose_of(child.inertial->origin);
      const auto& in = *child.inertial;
      core::Mat3 I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      b.mass = in.mass;
      b.com = Ti.p;
      b.inertia = Ti.R * I * Ti.R.transpose();
    }
    body_of_[child.name] = body;
  }

  // --- vsim elements ----------------------------------------------------------------------
  std::vector<std::string> names_of_links() const {
    std::vector<std::string> v;
    for (auto& [n, b] : body_of_) v.push_back(n);
    return v;
  }
  int link_body(const Reader& r, const char* attr) const {
    const std::string n = r.str(attr);
    auto it = body_of_.find(n);
    if (it == body_of_.end()) r.fail_name(attr, "link", names_of_links());
    return it->second;
  }
  template <class Seq>
  static std::vector<std::string> names(const Seq& seq) {
    std::vector<std::string> v;
    for (auto& x : seq) v.push_back(x.name);
    return v;
  }
  int point_ref(const Reader& r, const char* attr) const {
    const auto& m = *vehicle_.model;
    const int p = m.find_point(r.str(attr));
    if (p < 0) r.fail_name(attr, "point", names(m.points));
    return p;
  }
  int input_ref(const Reader& r, const char* attr) const {
    if (!r.has(attr)) return -1;
    const auto& m = *vehicle_.model;
    const int i = m.find_input(r.str(attr));
    if (i < 0) r.fail_name(attr, "input (vsim:input)", names(m.inputs));
    return i;
  }
  std::string element_name(const Reader& r) {
    const std::string n = r.str("name");
    if (!element_names_.insert(n).second) r.fail("an element named '" + n + "' already exists");
    return n;
  }

  void read_point(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"name", "link", "xyz"});
    core::Point p;
    p.name = r.str("name");
    if (vehicle_.model->find_point(p.name) >= 0) r.fail("point '" + p.name + "' is declared twice");
    p.body = link_body(r, "link");
    p.position = r.vec3("xyz");
    vehicle_.model->points.push_back(p);
  }

  void read_input(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"name", "unit", "doc"});
    core::Input in{r.str("name"), r.str("unit", ""), r.str("doc", "")};
    if (vehicle_.model->find_input(in.name) >= 0) r.fail("input '" + in.name + "' is declared twice");
    vehicle_.model->inputs.push_back(in);
  }

  void add_element(const Reader& r, std::unique_ptr<core::ForceElement> el) {
    (void)r;
    vehicle_.model->elements.push_back(std::move(el));
    element_line_.push_back({r.line(), r.tag()});
  }

  void read_strut(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"name", "point1", "point2", "stiffness", "damping", "free_length", "preload",
             "actuator", "wn", "delta", "stroke", "rate_limit", "force_input"});
    core::Strut::Params p;
    const std::string name = element_name(r);
    p.point1 = point_ref(r, "point1");
    p.point2 = point_ref(r, "point2");
    if (p.point1 == p.point2) r.fail_attr("point2", "a point different from point1");
    p.stiffness = r.nonnegative("stiffness");
    p.damping = r.nonnegative("damping", 0.0);
    if (r.has("free_length")) p.free_length = r.positive("free_length");
    p.preload = read_preload(r);
    p.actuator_input = input_ref(r, "actuator");
    if (p.actuator_input >= 0) {
      p.wn = r.positive("wn");
      p.delta = r.positive("delta");
      if (r.has("stroke")) p.stroke = r.positive("stroke");
      if (r.has("rate_limit")) p.rate_limit = r.positive("rate_limit");
    } else if (r.has("wn") || r.has("delta") || r.has("stroke") || r.has("rate_limit")) {
      r.fail("'wn', 'delta', 'stroke' and 'rate_limit' belong to the Sharp actuator; give "
             "'actuator' (its command input) or remove them");
    }
    p.force_input = input_ref(r, "force_input");
    add_element(r, std::make_unique<core::Strut>(name, p));
  }

  // preload="auto": chosen after finalize so that the nominal geometry is in equilibrium.
  double read_preload(const Reader& r) {
    if (r.str("preload", "") == "auto") {
      auto_preload_.push_back(static_cast<int>(vehicle_.model->elements.size()));
      auto_preload_line_.push_back(r.line());
      return 0.0;
    }
    return r.number("preload", 0.0);
  }

  void read_spring(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"name", "point", "direction", "stiffness", "damping", "preload", "road", "lift_off"});
    core::PointSpring::Params p;
    const std::string name = element_name(r);
    p.point = point_ref(r, "point");
    p.direction = r.unit_vector("direction", Vec3::UnitZ());
    p.stiffness = r.nonnegative("stiffness");
    p.damping = r.nonnegative("damping", 0.0);
    p.preload = read_preload(r);
    p.road_input = input_ref(r, "road");
    p.lift_off = r.boolean("lift_off", false);
    add_element(r, std::make_unique<core::PointSpring>(name, p));
  }

  bool frame_is_body(const Reader& r) const {
    const std::string f = r.str("frame", "world");
    if (f != "world" && f != "body") r.fail_attr("frame", "world or body");
    return f == "body";
  }

  void read_line_force(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"name", "point", "direction", "frame", "input", "gain", "constant"});
    core::LineForce::Params p;
    const std::string name = element_name(r);
    p.point = point_ref(r, "point");
    p.direction = r.unit_vector("direction");
    p.body_frame = frame_is_body(r);
    p.input = input_ref(r, "input");
    p.gain = r.number("gain", 1.0);
    p.constant = r.number("constant", 0.0);
    if (p.input < 0 && !r.has("constant")) r.fail("expected an 'input' or a 'constant' attribute");
    add_element(r, std::make_unique<core::LineForce>(name, p));
  }

  void read_moment(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"name", "link", "reaction_link", "axis", "frame", "input", "gain", "constant"});
    core::Moment::Params p;
    const std::string name = element_name(r);
    p.body1 = link_body(r, "link");
    if (p.body1 < 0) r.fail_attr("link", "a moving link (not the ground)");
    p.body2 = r.has("reaction_link") ? link_body(r, "reaction_link") : -1;
    if (p.body2 == p.body1 && p.body1 >= 0) r.fail_attr("reaction_link", "a link other than 'link'");
    p.axis = r.unit_vector("axis");
    p.body_frame = frame_is_body(r);
    p.input = input_ref(r, "input");
    p.gain = r.number("gain", 1.0);
    p.constant = r.number("constant", 0.0);
    if (p.input < 0 && !r.has("constant")) r.fail("expected an 'input' or a 'constant' attribute");
    add_element(r, std::make_unique<core::Moment>(name, p));
  }

  // --- tyres and wheel torques (tyres/) ---------------------------------------------------
  // The wheel link must turn on a single revolute/continuous joint: its spin.
  int wheel_link(const Reader& r, const char* attr) const {
    const int b = link_body(r, attr);
    if (b < 0) r.fail_attr(attr, "a moving wheel link (not the ground)");
    if (vehicle_.model->bodies[static_cast<std::size_t>(b)].joint != core::JointType::Revolute)
      r.fail_attr(attr, "a wheel link on a revolute or continuous joint (its spin)");
    return b;
  }

  // "x y; x y; ...": a piecewise-linear gate table (repeated x = step; ends held).
  core::PiecewiseLinear gate_table(const Reader& r, const char* attr) const {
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
      auto x = parse_number(a), y = parse_number(b);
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

  // The wheel centre: a declared point on the wheel link, or the wheel link's origin.
  int wheel_centre(const Reader& r, int wheel, const std::string& elem) {
    auto& m = *vehicle_.model;
    if (r.has("centre")) {
      const int p = point_ref(r, "centre");
      if (m.points[static_cast<std::size_t>(p)].body != wheel)
        r.fail_attr("centre", "a point on link '" + r.str("wheel") + "'");
      return p;
    }
    core::Point p{elem + ".centre", wheel, Vec3::Zero()};
    if (m.find_point(p.name) >= 0) r.fail("point '" + p.name + "' already exists");
    m.points.push_back(p);
    return static_cast<int>(m.points.size()) - 1;
  }

  void read_tyre(const XMLElement* e) {
    Reader r(file_, e);
    const std::string type = r.str("type");
    if (type == "rolling")
      r.allow({"name", "wheel", "centre", "type", "radius", "kt", "ct", "road", "preload", "up",
               "forward", "dependent", "lift_off"});
    else if (type == "rigid")
      r.allow({"name", "wheel", "centre", "type", "radius", "up", "forward", "dependent"});
    else if (type == "magic_formula")
      r.allow({"name", "wheel", "centre", "type", "model", "radius", "kt", "ct", "road", "preload",
               "up", "forward", "relaxation_length", "low_speed", "lift_off", "lateral",
               "relaxation_length_y", "pressure", "pressure_change", "moments", "limits",
               "equations", "alpha_star", "turn_slip"});
    else
      r.fail_attr("type",
                  "rolling (rigid disc rolling without slip on a compliant virtual "
                  "road), rigid (rigid wheel, no slip) or magic_formula");
    auto& m = *vehicle_.model;
    const int wheel = wheel_link(r, "wheel");
    const Vec3 up = r.unit_vector("up", Vec3::UnitZ());
    const Vec3 forward = r.unit_vector("forward", Vec3::UnitX());
    if (std::fabs(forward.dot(up)) > 1e-9)
      r.fail_attr("forward", "a direction perpendicular to 'up'");
    const std::string name = type == "magic_formula" ? element_name(r) : r.str("name");
    const int centre = wheel_centre(r, wheel, name);

    std::shared_ptr<const tyres::TyreModel> characteristic;
    if (type == "magic_formula") {
      std::string spec = r.str("model");
      if (spec != "mf1987") {
        std::filesystem::path p(spec);
        if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
        spec = p.string();
      }
      // .tir options (docs/tyres.md, "Options"); the characteristic checks their values.
      tyres::TyreOptions topt;
      if (r.has("pressure")) topt.pressure = r.positive("pressure");
      if (r.has("limits")) topt.limits = r.str("limits");
      if (r.has("equations")) topt.equations = r.str("equations");
      if (r.has("alpha_star")) topt.alpha_star = r.str("alpha_star");
      topt.turn_slip = r.boolean("turn_slip", false);
      try {
        characteristic = tyres::make_tyre(spec, topt);
      } catch (const std::exception& err) {
        r.fail("attribute 'model': " + std::string(err.what()));
      }
      for (const auto& w : characteristic->warnings()) std::cerr << w << "\n";
    }
    double radius = 0.0;
    if (r.has("radius"))
      radius = r.positive("radius");
    else if (characteristic && characteristic->unloaded_radius() > 0)
      radius = characteristic->unloaded_radius();
    else
      r.fail_attr("radius", "the wheel radius (m), a positive number" +
                                std::string(type == "magic_formula"
                                                ? " (this tyre characteristic defines none)"
                                                : ""));
    tyres::ContactGeometry cg{centre, radius, up, -1};
    tyres::VerticalLaw law;
    if (type != "rigid") {
      cg.road_input = input_ref(r, "road");
      law.stiffness = r.positive("kt");
      law.damping = r.nonnegative("ct", 0.0);
      law.lift_off = r.boolean("lift_off", true);
    }

    // No slip (T2): the contact point r below the centre has no velocity along forward.
    auto no_slip = [&](const std::string& cname) {
      if (!element_names_.insert(cname).second)
        r.fail("an element named '" + cname + "' already exists");
      constraint_line_[cname] = {r.line(), r.tag()};
      core::SpeedConstraint c;
      c.name = cname;
      c.point = centre;
      c.direction = forward;
      c.offset = -radius * up;
      auto& list = m.speed_constraints;
      if (r.has("dependent")) {
        read_dependents(r, false, static_cast<int>(list.size()));
      } else {
        const auto& b = m.bodies[static_cast<std::size_t>(wheel)];
        pending_dependents_.push_back(
            {false, static_cast<int>(list.size()), {b.joint_name}, r.line(), r.tag(), cname});
      }
      list.push_back(c);
    };

    if (type == "rolling") {
      // Element and constraint under the tyre's name: the constraint as NAME.no_slip.
      if (!element_names_.insert(name).second)
        r.fail("an element named '" + name + "' already exists");
      tyres::VerticalContact::Params p{cg, law};
      p.law.preload = read_preload(r);
      add_element(r, std::make_unique<tyres::VerticalContact>(name, p));
      no_slip(name + ".no_slip");
    } else if (type == "rigid") {
      if (!element_names_.insert(name).second)
        r.fail("an element named '" + name + "' already exists");
      // Rigid wheel (T4): the centre keeps its nominal height above the flat road.
      // A ground point; the constraint holds up.(centre - ground) at its nominal value.
      if (m.find_point(name + ".ground") >= 0) r.fail("point '" + name + ".ground' already exists");
      m.points.push_back(core::Point{name + ".ground", -1, Vec3::Zero()});
      const std::string hname = name + ".height";
      constraint_line_[hname] = {r.line(), r.tag()};
      core::PositionConstraint pc;
      pc.name = hname;
      pc.point1 = static_cast<int>(m.points.size()) - 1;
      pc.point2 = centre;
      pc.direction = up;
      m.position_constraints.push_back(pc);
      no_slip(name + ".no_slip");
    } else {
      tyres::SlipRelaxationTyre::Params p;
      p.contact = cg;
      p.law = law;
      p.law.preload = read_preload(r);
      p.model = characteristic;
      p.axis = m.bodies[static_cast<std::size_t>(wheel)].axis;
      p.forward = forward;
      p.relaxation_length = r.has("relaxation_length") ? r.positive("relaxation_length") : 0.0;
      p.low_speed = r.positive("low_speed", 1.0);
      p.lateral = r.boolean("lateral", false);
      if (!p.lateral && r.has("relaxation_length_y"))
        r.fail("'relaxation_length_y' needs lateral=\"true\"");
      p.relaxation_length_y =
          r.has("relaxation_length_y") ? r.positive("relaxation_length_y") : 0.0;
      p.pressure_input = input_ref(r, "pressure_change");
      if (p.pressure_input >= 0 && !(characteristic->inflation_pressure() > 0))
        r.fail_attr("pressure_change",
                    "a tyre characteristic with an inflation pressure dependence (a .tir file "
                    "with [OPERATING_CONDITIONS] NOMPRES; '" +
                        r.str("model") + "' has none)");
      p.moments = r.boolean("moments", false);
      if (p.moments && characteristic->type() == "mf1987")
        r.fail_attr("moments", "false with model=\"mf1987\" (it has no moments; a .tir file has)");
      add_element(r, std::make_unique<tyres::SlipRelaxationTyre>(name, p));
    }
  }

  void read_wheel_torque(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"name", "wheel", "reaction", "brake_reaction", "outboard", "drive", "drive_gain",
             "brake", "brake_gain", "brake_stick_angle", "drive_spin_gate", "drive_speed_gate",
             "brake_spin_gate", "brake_speed_gate", "forward", "up"});
    tyres::WheelTorque::Params p;
    const std::string name = element_name(r);
    p.wheel_body = wheel_link(r, "wheel");
    p.reaction_body = link_body(r, "reaction");
    if (p.reaction_body == p.wheel_body) r.fail_attr("reaction", "a link other than 'wheel'");
    if (r.has("brake_reaction")) {
      p.brake_reaction_body = link_body(r, "brake_reaction");
      if (p.brake_reaction_body == p.wheel_body)
        r.fail_attr("brake_reaction", "a link other than 'wheel'");
      p.outboard = r.number("outboard", 1.0);
      if (!(p.outboard >= 0 && p.outboard <= 1))
        r.fail_attr("outboard",
                    "a number from 0 (brake reaction on 'reaction') to 1 (on 'brake_reaction')");
    } else if (r.has("outboard")) {
      r.fail(
          "'outboard' needs 'brake_reaction' (the link that takes the outboard brake's reaction)");
    }
    p.axis = vehicle_.model->bodies[static_cast<std::size_t>(p.wheel_body)].axis;
    p.up = r.unit_vector("up", Vec3::UnitZ());
    p.forward = r.unit_vector("forward", Vec3::UnitX());
    if (std::fabs(p.forward.dot(p.up)) > 1e-9)
      r.fail_attr("forward", "a direction perpendicular to 'up'");
    p.drive_input = input_ref(r, "drive");
    p.brake_input = input_ref(r, "brake");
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
    add_element(r, std::make_unique<tyres::WheelTorque>(name, p));
  }

  // --- constraints ---------------------------------------------------------------------
  std::string constraint_name(const Reader& r) {
    const std::string n = r.str("name");
    if (!element_names_.insert(n).second) r.fail("an element named '" + n + "' already exists");
    constraint_line_[n] = {r.line(), r.tag()};
    return n;
  }
  // frame="world" (default) or frame="link NAME": the body whose axes carry the direction.
  int direction_frame(const Reader& r) const {
    const std::string f = r.str("frame", "world");
    if (f == "world") return -1;
    if (f.rfind("link ", 0) == 0) {
      const std::string ln = f.substr(5);
      auto it = body_of_.find(ln);
      if (it == body_of_.end())
        r.fail_attr("frame", "world or \"link NAME\" with NAME a declared link (links: " +
                                 [&] {
                                   std::string l;
                                   for (auto& n : names_of_links()) l += (l.empty() ? "" : ", ") + n;
                                   return l;
                                 }() +
                                 ")");
      return it->second;
    }
    r.fail_attr("frame", "world or \"link NAME\"");
  }
  // dependent="joint_a joint_b": coordinates to make dependent first; resolved after finalize.
  void read_dependents(const Reader& r, bool position, int index) {
    if (!r.has("dependent")) return;
    std::istringstream is(r.str("dependent"));
    std::vector<std::string> names_list;
    for (std::string w; is >> w;) names_list.push_back(w);
    pending_dependents_.push_back({position, index, names_list, r.line(), r.tag(), r.str("name")});
  }
  // ":LINE: <tag name=\"...\">" of the part of the model a core error is about, from the part
  // and index core gives (Model::finalize); "" when the error is about the model as a whole.
  std::string where_of(const core::Model& m, const core::Error& err) const {
    const auto i = static_cast<std::size_t>(err.index());
    auto at = [](int line, const std::string& tag, const std::string& name) {
      return ":" + std::to_string(line) + ": <" + tag + " name=\"" + name + "\">";
    };
    auto constraint = [&](const std::string& name) {
      const auto it = constraint_line_.find(name);
      return it == constraint_line_.end() ? std::string()
                                          : at(it->second.first, it->second.second, name);
    };
    switch (err.part()) {
      case core::Error::Part::Element:
        if (i < element_line_.size() && i < m.elements.size())
          return at(element_line_[i].first, element_line_[i].second, m.elements[i]->name());
        break;
      case core::Error::Part::PositionConstraint:
        if (i < m.position_constraints.size()) return constraint(m.position_constraints[i].name);
        break;
      case core::Error::Part::SpeedConstraint:
        if (i < m.speed_constraints.size()) return constraint(m.speed_constraints[i].name);
        break;
      case core::Error::Part::Body:
        if (i < m.bodies.size()) {
          // A joint with several coordinates names them "<joint>.<axis>".
          std::string n = m.bodies[i].joint_name;
          auto it = joint_line_.find(n);
          if (it == joint_line_.end() && n.find('.') != std::string::npos)
            it = joint_line_.find(n.substr(0, n.find('.')));
          if (it != joint_line_.end()) return at(it->second, "joint", it->first);
        }
        break;
      case core::Error::Part::None:
        break;
    }
    return "";
  }

  // Every vsim element of a model file, in the order the "expected one of" message lists them,
  // with its reader in the element pass (none for those read in their own pass: parameters and
  // sets first, points and inputs before the elements that use them, outputs last).
  struct ElementKind {
    const char* tag;  // without the "vsim:" prefix
    void (Builder::*read)(const XMLElement*);
  };
  static const std::vector<ElementKind>& element_kinds() {
    static const std::vector<ElementKind> kinds = {
        {"parameter", nullptr},
        {"parameter_set", nullptr},
        {"point", nullptr},
        {"input", nullptr},
        {"strut", &Builder::read_strut},
        {"spring", &Builder::read_spring},
        {"line_force", &Builder::read_line_force},
        {"moment", &Builder::read_moment},
        {"loop", &Builder::read_loop},
        {"rolling", &Builder::read_rolling},
        {"speed_constraint", &Builder::read_speed_constraint},
        {"tyre", &Builder::read_tyre},
        {"wheel_torque", &Builder::read_wheel_torque},
        {"gravity", &Builder::read_gravity},
        {"output", nullptr},
        {"description", nullptr}};
    return kinds;
  }
  static const ElementKind* find_kind(const std::string& tag) {
    for (const auto& k : element_kinds())
      if (tag == k.tag) return &k;
    return nullptr;
  }
  /// "vsim:parameter, vsim:parameter_set, ...": the list the unknown-element error gives.
  static std::string element_kind_list() {
    std::string list;
    for (const auto& k : element_kinds())
      list += (list.empty() ? "" : ", ") + std::string(kPrefix) + k.tag;
    return list;
  }

  void read_gravity(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"xyz"});
    vehicle_.model->gravity = r.vec3("xyz");
  }

  void resolve_dependents() {
    core::Model& m = *vehicle_.model;
    for (const auto& pd : pending_dependents_) {
      std::vector<int> dofs;
      for (const auto& n : pd.names) {
        const int d = m.find_dof(n);
        if (d < 0) {
          std::string coords;
          for (int i = 0; i < m.nv(); ++i) coords += (coords.empty() ? "" : ", ") + m.dof_name(i);
          throw LoadError(file_ + ":" + std::to_string(pd.line) + ": <" + pd.tag + " name=\"" +
                          pd.element + "\">: attribute 'dependent': '" + n +
                          "' is not a joint coordinate (coordinates: " + coords + ")");
        }
        dofs.push_back(d);
      }
      if (pd.position) m.position_constraints[static_cast<std::size_t>(pd.index)].preferred_dependent = dofs;
      else m.speed_constraints[static_cast<std::size_t>(pd.index)].preferred_dependent = dofs;
    }
  }

  void read_loop(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"name", "point1", "point2", "direction", "frame", "dependent"});
    core::PositionConstraint c;
    c.name = constraint_name(r);
    c.point1 = point_ref(r, "point1");
    c.point2 = point_ref(r, "point2");
    if (c.point1 == c.point2) r.fail_attr("point2", "a point different from point1");
    const auto& pts = vehicle_.model->points;
    if (pts[c.point1].body == pts[c.point2].body)
      r.fail("point1 and point2 are on the same link; a loop joins points of two links");
    c.direction = r.unit_vector("direction");
    c.frame_body = direction_frame(r);
    auto& list = vehicle_.model->position_constraints;
    read_dependents(r, true, static_cast<int>(list.size()));
    list.push_back(c);
  }

  void read_rolling(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"name", "wheel_link", "centre_point", "radius", "forward", "up", "dependent"});
    core::SpeedConstraint c;
    c.name = constraint_name(r);
    const int wheel = link_body(r, "wheel_link");
    if (wheel < 0) r.fail_attr("wheel_link", "a moving link (not the ground)");
    c.point = point_ref(r, "centre_point");
    if (vehicle_.model->points[c.point].body != wheel)
      r.fail_attr("centre_point", "a point on link '" + r.str("wheel_link") + "'");
    const double radius = r.positive("radius");
    const Vec3 forward = r.unit_vector("forward", Vec3::UnitX());
    const Vec3 up = r.unit_vector("up", Vec3::UnitZ());
    if (std::fabs(forward.dot(up)) > 1e-9)
      r.fail_attr("up", "a direction perpendicular to 'forward'");
    c.direction = forward;
    c.offset = -radius * up;
    auto& list = vehicle_.model->speed_constraints;
    if (r.has("dependent")) {
      read_dependents(r, false, static_cast<int>(list.size()));
    } else {
      // The wheel's own spin coordinate, as AutoSim's rolling constraints make rq(wheel)
      // dependent; resolved after finalize like an explicit dependent="...".
      const auto& b = vehicle_.model->bodies[static_cast<std::size_t>(wheel)];
      if (b.joint != core::JointType::Fixed)
        pending_dependents_.push_back({false, static_cast<int>(list.size()), {b.joint_name},
                                       r.line(), r.tag(), c.name});
    }
    list.push_back(c);
  }

  void read_speed_constraint(const XMLElement* e) {
    Reader r(file_, e);
    r.allow({"name", "point", "direction", "frame", "offset", "dependent"});
    core::SpeedConstraint c;
    c.name = constraint_name(r);
    c.point = point_ref(r, "point");
    if (vehicle_.model->points[c.point].body < 0)
      r.fail_attr("point", "a point on a moving link (a ground point has no velocity)");
    c.direction = r.unit_vector("direction");
    c.frame_body = direction_frame(r);
    c.offset = r.vec3("offset", Vec3::Zero());
    auto& list = vehicle_.model->speed_constraints;
    read_dependents(r, false, static_cast<int>(list.size()));
    list.push_back(c);
  }

  void read_output(const XMLElement* e) {
    using core::OutputKind;
    Reader r(file_, e);
    r.allow({"name", "type", "unit", "gain", "joint", "joints", "point", "direction", "element",
             "quantity", "input"});
    core::Model& m = *vehicle_.model;
    core::Output o;
    o.name = r.str("name");
    if (m.find_output(o.name) >= 0) r.fail("output '" + o.name + "' is declared twice");
    o.unit = r.str("unit", "");
    o.gain = r.number("gain", 1.0);
    const std::string type = r.str("type");
    auto dof_ref = [&]() {
      const int d = m.find_dof(r.str("joint"));
      if (d < 0) {
        std::vector<std::string> coords;
        for (int i = 0; i < m.nv(); ++i) coords.push_back(m.dof_name(i));
        r.fail_name("joint", "joint coordinate", coords);
      }
      return d;
    };
    // Attributes of the other output types would be silently ignored.
    if (type == "joint_sum") r.allow({"name", "type", "unit", "gain", "joints"});
    else if (type.rfind("joint_", 0) == 0) r.allow({"name", "type", "unit", "gain", "joint"});
    else if (type.rfind("point_", 0) == 0)
      r.allow({"name", "type", "unit", "gain", "point", "direction"});
    else if (type == "element") r.allow({"name", "type", "unit", "gain", "element", "quantity"});
    else if (type == "input") r.allow({"name", "type", "unit", "gain", "input"});
    if (type == "joint_position" || type == "joint_velocity" || type == "joint_acceleration") {
      o.kind = type == "joint_position"   ? OutputKind::JointPosition
               : type == "joint_velocity" ? OutputKind::JointVelocity
                                          : OutputKind::JointAcceleration;
      o.index = dof_ref();
    } else if (type == "joint_sum") {
      o.kind = OutputKind::JointSum;
      std::istringstream is(r.str("joints"));
      std::vector<std::string> coords;
      for (int i = 0; i < m.nv(); ++i) coords.push_back(m.dof_name(i));
      for (std::string w; is >> w;) {
        const int d = m.find_dof(w);
        if (d < 0) r.fail_name("joints", "joint coordinate (space-separated list)", coords);
        o.indices.push_back(d);
      }
    } else if (type == "point_position" || type == "point_velocity" ||
               type == "point_acceleration") {
      o.kind = type == "point_position"   ? OutputKind::PointPosition
               : type == "point_velocity" ? OutputKind::PointVelocity
                                          : OutputKind::PointAcceleration;
      o.index = point_ref(r, "point");
      o.direction = r.unit_vector("direction", Vec3::UnitZ());
    } else if (type == "element") {
      o.kind = OutputKind::ElementQuantity;
      const std::string en = r.str("element");
      o.index = m.find_element(en);
      if (o.index < 0) {
        std::vector<std::string> el;
        for (auto& x : m.elements) el.push_back(x->name());
        r.fail_name("element", "element", el);
      }
      const auto q = m.elements[o.index]->quantity_names();
      const std::string qn = r.str("quantity", q.front());
      auto it = std::find(q.begin(), q.end(), qn);
      if (it == q.end()) r.fail_name("quantity", "quantity of this element", q);
      o.quantity = static_cast<int>(it - q.begin());
    } else if (type == "input") {
      o.kind = OutputKind::InputValue;
      o.index = input_ref(r, "input");
      if (o.index < 0) r.fail_attr("input", "the name of a declared input");
    } else {
      r.fail_attr("type",
                  "one of joint_position, joint_velocity, joint_acceleration, joint_sum, "
                  "point_position, "
                  "point_velocity, point_acceleration, element, input");
    }
    m.outputs.push_back(o);
  }

  std::string file_;
  const LoadOptions& opts_;
  Vehicle vehicle_;
  std::map<std::string, double> values_;
  std::map<std::string, int> link_line_, joint_line_, body_of_;
  std::map<std::string, std::pair<std::string, int>> child_of_;  // link -> joint, line
  std::vector<int> auto_preload_, auto_preload_line_;  // elements with preload auto
  std::vector<std::string> joint_order_;
  std::set<std::string> element_names_;
  std::vector<std::pair<int, std::string>> element_line_;  // line, tag
  std::map<std::string, std::pair<int, std::string>> constraint_line_;  // name -> line, tag
  struct PendingDependent {
    bool position;
    int index;
    std::vector<std::string> names;
    int line;
    std::string tag, element;
  };
  std::vector<PendingDependent> pending_dependents_;
  std::string ground_;
};

}  // namespace

Vehicle load_vehicle_from_string(const std::string& xml, const std::string& display_name,
                                 const LoadOptions& options) {
  return Builder(display_name, options).build(xml);
}

Vehicle load_vehicle(const std::filesystem::path& file, const LoadOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError(file.string() + ": cannot open the model file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_vehicle_from_string(ss.str(), file.string(), options);
}

}  // namespace vsim::vehicles
