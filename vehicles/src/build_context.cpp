// What the readers share (build_context.hpp): references by name, the names and lines of what
// they added, and the work left for after Model::finalize.
#include "vsim/vehicles/build_context.hpp"

#include <sstream>

#include "vsim/core/equilibrium.hpp"

namespace vsim::vehicles {
namespace {

template <class Seq>
std::vector<std::string> names(const Seq& seq) {
  std::vector<std::string> v;
  for (auto& x : seq) v.push_back(x.name);
  return v;
}

}  // namespace

std::vector<std::string> BuildContext::link_names() const {
  std::vector<std::string> v;
  for (auto& [n, b] : body_of) v.push_back(n);
  return v;
}

int BuildContext::link_body(const Reader& r, const char* attr) const {
  const std::string n = r.str(attr);
  auto it = body_of.find(n);
  if (it == body_of.end()) r.fail_name(attr, "link", link_names());
  return it->second;
}

int BuildContext::point_ref(const Reader& r, const char* attr) const {
  const int p = model().find_point(r.str(attr));
  if (p < 0) r.fail_name(attr, "point", names(model().points));
  return p;
}

int BuildContext::input_ref(const Reader& r, const char* attr) const {
  if (!r.has(attr)) return -1;
  const int i = model().find_input(r.str(attr));
  if (i < 0) r.fail_name(attr, "input (vsim:input)", names(model().inputs));
  return i;
}

std::string BuildContext::element_name(const Reader& r) {
  const std::string n = r.str("name");
  claim_name(r, n);
  return n;
}

void BuildContext::claim_name(const Reader& r, const std::string& name) {
  if (!element_names_.insert(name).second) r.fail("an element named '" + name + "' already exists");
}

std::string BuildContext::constraint_name(const Reader& r) {
  const std::string n = element_name(r);
  add_constraint_line(r, n);
  return n;
}

void BuildContext::add_constraint_line(const Reader& r, const std::string& name) {
  constraint_line_[name] = {r.line(), r.tag()};
}

void BuildContext::add_element(const Reader& r, std::unique_ptr<core::ForceElement> element) {
  model().elements.push_back(std::move(element));
  element_line_.push_back({r.line(), r.tag()});
}

double BuildContext::read_preload(const Reader& r) {
  if (r.str("preload", "") == "auto") {
    auto_preload_.push_back(static_cast<int>(model().elements.size()));
    auto_preload_line_.push_back(r.line());
    return 0.0;
  }
  return r.number("preload", 0.0);
}

void BuildContext::read_dependents(const Reader& r, bool position, int index) {
  if (!r.has("dependent")) return;
  std::istringstream is(r.str("dependent"));
  std::vector<std::string> coords;
  for (std::string w; is >> w;) coords.push_back(w);
  add_dependents(r, position, index, std::move(coords), r.str("name"));
}

void BuildContext::add_dependents(const Reader& r, bool position, int index,
                                  std::vector<std::string> coords, const std::string& element) {
  pending_dependents_.push_back({position, index, std::move(coords), r.line(), r.tag(), element});
}

std::string BuildContext::where_of(const core::Error& err) const {
  const core::Model& m = model();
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
        const std::string& n = m.bodies[i].joint_name;
        auto it = joint_line.find(n);
        if (it == joint_line.end() && n.find('.') != std::string::npos)
          it = joint_line.find(n.substr(0, n.find('.')));
        if (it != joint_line.end()) return at(it->second, "joint", it->first);
      }
      break;
    case core::Error::Part::None:
      break;
  }
  return "";
}

void BuildContext::resolve_dependents() {
  core::Model& m = model();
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
    auto& dependent =
        pd.position ? m.position_constraints[static_cast<std::size_t>(pd.index)].preferred_dependent
                    : m.speed_constraints[static_cast<std::size_t>(pd.index)].preferred_dependent;
    dependent = dofs;
  }
}

void BuildContext::choose_auto_preloads() {
  if (auto_preload_.empty()) return;
  try {
    vehicle.auto_preloads = core::preload_to_nominal(model(), auto_preload_);
  } catch (const core::Error& err) {
    throw LoadError(file_ + ":" + std::to_string(auto_preload_line_.front()) + ": " + err.what());
  }
}

}  // namespace vsim::vehicles
