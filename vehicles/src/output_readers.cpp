// The reader of vsim:output (docs/file-formats.md, "Outputs"): named signals of joint
// coordinates, points, element quantities and inputs. Read after Model::finalize, when the
// coordinates and the elements' quantities have their indices.
#include <algorithm>
#include <sstream>

#include "readers.hpp"
#include "vsim/files/expression.hpp"

namespace vsim::vehicles {

using core::Vec3;

void read_output(BuildContext& ctx, const XMLElement* e) {
  using core::OutputKind;
  Reader r(ctx.file(), e);
  r.allow({"name", "type", "unit", "gain", "joint", "joints", "point", "direction", "element",
           "quantity", "input", "outputs", "coefficients"});
  core::Model& m = ctx.model();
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
  if (type == "joint_sum")
    r.allow({"name", "type", "unit", "gain", "joints"});
  else if (type.rfind("joint_", 0) == 0)
    r.allow({"name", "type", "unit", "gain", "joint"});
  else if (type.rfind("point_", 0) == 0)
    r.allow({"name", "type", "unit", "gain", "point", "direction"});
  else if (type == "element")
    r.allow({"name", "type", "unit", "gain", "element", "quantity"});
  else if (type == "input")
    r.allow({"name", "type", "unit", "gain", "input"});
  else if (type == "combination")
    r.allow({"name", "type", "unit", "gain", "outputs", "coefficients"});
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
  } else if (type == "point_position" || type == "point_velocity" || type == "point_acceleration") {
    o.kind = type == "point_position"   ? OutputKind::PointPosition
             : type == "point_velocity" ? OutputKind::PointVelocity
                                        : OutputKind::PointAcceleration;
    o.index = ctx.point_ref(r, "point");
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
    o.index = ctx.input_ref(r, "input");
    if (o.index < 0) r.fail_attr("input", "the name of a declared input");
  } else if (type == "combination") {
    // A linear combination of outputs declared before this one (so no cycles), e.g. the warp
    // angle of the corners: outputs="zu1 zu2 zu3 zu4" coefficients="${1/(2*tf)} ...".
    o.kind = OutputKind::Combination;
    std::vector<std::string> earlier;
    for (const auto& x : m.outputs) earlier.push_back(x.name);
    std::istringstream is(r.str("outputs"));
    for (std::string w; is >> w;) {
      const int k = m.find_output(w);
      if (k < 0)
        r.fail_name("outputs", "output declared before this one (space-separated list)", earlier);
      o.indices.push_back(k);
    }
    std::istringstream cs(r.str("coefficients"));
    for (std::string w; cs >> w;) {
      const auto c = files::parse_number(w.c_str());
      if (!c) r.fail_attr("coefficients", "numbers separated by spaces, one per output");
      o.coefficients.push_back(*c);
    }
    if (o.coefficients.size() != o.indices.size())
      r.fail_attr("coefficients", std::to_string(o.indices.size()) +
                                      " numbers separated by spaces, one per output in 'outputs'");
  } else {
    r.fail_attr("type",
                "one of joint_position, joint_velocity, joint_acceleration, joint_sum, "
                "point_position, "
                "point_velocity, point_acceleration, element, input, combination");
  }
  m.outputs.push_back(o);
}

}  // namespace vsim::vehicles
