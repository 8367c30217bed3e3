// Parameters (docs/file-formats.md, "Parameters"): vsim:parameter declarations, vsim:parameter_set
// values, the chosen set and overrides, evaluated in declaration order; then ${...} in every
// attribute of the file replaced by its value.
#include <cctype>
#include <map>
#include <set>

#include "readers.hpp"
#include "vsim/files/expression.hpp"

namespace vsim::vehicles {

using files::evaluate_expression;
using files::ExpressionError;
using files::format_number;
using files::NameLookup;
using files::substitute_expressions;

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

NameLookup lookup(const BuildContext& ctx) {
  return [&ctx](const std::string& n) -> std::optional<double> {
    auto it = ctx.parameter_values.find(n);
    if (it == ctx.parameter_values.end()) return std::nullopt;
    return it->second;
  };
}

void substitute(const BuildContext& ctx, XMLElement* e) {
  const std::string tag = e->Name();
  if (tag != "vsim:parameter" && tag != "vsim:set") {
    for (auto* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string v = a->Value();
      if (v.find("${") == std::string::npos) continue;
      try {
        e->SetAttribute(a->Name(), substitute_expressions(v, lookup(ctx)).c_str());
      } catch (const ExpressionError& err) {
        Reader(ctx.file(), e).fail("attribute '" + std::string(a->Name()) + "': " + err.what());
      }
    }
  }
  for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) substitute(ctx, c);
}

}  // namespace

void read_parameters(BuildContext& ctx, const XMLElement* robot) {
  std::vector<std::pair<const XMLElement*, std::string>> decls;  // element, default expr
  std::set<std::string> names;
  for (auto* e : children(robot, "vsim:parameter")) {
    Reader r(ctx.file(), e);
    r.allow({"name", "value", "unit", "doc", "min", "max"});
    const std::string name = r.str("name");
    bool identifier = std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_';
    for (char c : name)
      identifier = identifier && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!identifier)
      r.fail_attr("name", "a name of letters, digits and '_' not starting with a digit");
    if (name == "pi") r.fail_attr("name", "a name other than 'pi' (the constant)");
    if (!names.insert(name).second) r.fail("parameter '" + name + "' is declared twice");
    decls.push_back({e, r.str("value")});
  }
  std::map<std::string, int> set_lines;  // "set/name" -> line of its vsim:set
  for (auto* e : children(robot, "vsim:parameter_set")) {
    Reader r(ctx.file(), e);
    r.allow({"name", "doc"});
    ParameterSet set{r.str("name"), r.str("doc", ""), {}};
    for (auto& other : ctx.vehicle.parameter_sets)
      if (other.name == set.name) r.fail("parameter set '" + set.name + "' is declared twice");
    for (auto* s : children(e, "vsim:set")) {
      Reader rs(ctx.file(), s);
      rs.allow({"name", "value"});
      const std::string n = rs.str("name");
      if (!names.count(n)) rs.fail_name("name", "parameter", names);
      if (set_lines.count(set.name + "/" + n))
        rs.fail("parameter '" + n + "' is set twice in parameter set '" + set.name +
                "' (first on line " + std::to_string(set_lines[set.name + "/" + n]) + ")");
      set.values.push_back({n, rs.str("value")});
      set_lines[set.name + "/" + n] = rs.line();
    }
    ctx.vehicle.parameter_sets.push_back(std::move(set));
  }
  struct Choice {
    std::string expr, source;
    int line = 0;  ///< line of the vsim:set it came from, 0 for overrides
  };
  std::map<std::string, Choice> chosen;
  if (!ctx.options().parameter_set.empty()) {
    const ParameterSet* set = nullptr;
    for (auto& s : ctx.vehicle.parameter_sets)
      if (s.name == ctx.options().parameter_set) set = &s;
    if (!set) {
      std::string list;
      for (auto& s : ctx.vehicle.parameter_sets) list += (list.empty() ? "" : ", ") + s.name;
      const std::string& origin = ctx.options().parameter_set_origin;
      throw LoadError((origin.empty() ? ctx.file() : origin) + ": unknown parameter set '" +
                      ctx.options().parameter_set + "'" +
                      (origin.empty() ? "" : " of model " + ctx.file()) +
                      "; this model has: " + (list.empty() ? "none" : list));
    }
    for (auto& [n, v] : set->values)
      chosen[n] = {v, "set " + set->name, set_lines[set->name + "/" + n]};
    ctx.vehicle.active_set = set->name;
  }
  for (const auto& o : ctx.options().overrides) {
    const std::string origin = o.origin.empty() ? "--set " + o.name + "=" + o.value : o.origin;
    if (!names.count(o.name)) {
      std::string list;
      for (auto& s : names) list += (list.empty() ? "" : ", ") + s;
      if (o.origin.empty())
        throw LoadError(ctx.file() + ": " + origin + ": unknown parameter '" + o.name +
                        "'; this model has: " + list);
      throw LoadError(origin + ": unknown parameter '" + o.name + "' of model " + ctx.file() +
                      "; this model has: " + list);
    }
    chosen[o.name] = {o.value, origin, 0};
  }
  // Evaluate in declaration order; a parameter may use the ones declared before it.
  for (auto& [e, dflt] : decls) {
    Reader r(ctx.file(), e);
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
      p.value = evaluate_expression(expr, lookup(ctx));
    } catch (const ExpressionError& err) {
      if (set_line > 0)
        throw LoadError(ctx.file() + ":" + std::to_string(set_line) + ": <vsim:set name=\"" +
                        p.name + "\"> (from " + p.source + "): attribute 'value': " + err.what());
      r.fail(std::string(p.source == "default" ? "attribute 'value'"
                                               : "value (from " + p.source + ")") +
             ": " + err.what());
    }
    if (set_line > 0) {  // a set value out of range is reported where it is written
      const std::string at = ctx.file() + ":" + std::to_string(set_line) + ": <vsim:set name=\"" +
                             p.name + "\">: value " + format_number(p.value) + " (from " +
                             p.source + ") is ";
      const std::string decl = " of the parameter declared on line " + std::to_string(r.line());
      if (r.has("min") && p.value < r.number("min"))
        throw LoadError(at + "below the minimum " + r.str("min") + decl);
      if (r.has("max") && p.value > r.number("max"))
        throw LoadError(at + "above the maximum " + r.str("max") + decl);
    }
    if (r.has("min") && p.value < r.number("min"))
      r.fail("value " + format_number(p.value) +
             (p.source == "default" ? "" : " (from " + p.source + ")") + " is below the minimum " +
             r.str("min"));
    if (r.has("max") && p.value > r.number("max"))
      r.fail("value " + format_number(p.value) +
             (p.source == "default" ? "" : " (from " + p.source + ")") + " is above the maximum " +
             r.str("max"));
    ctx.parameter_values[p.name] = p.value;
    ctx.vehicle.parameters.push_back(p);
  }
}

void substitute_parameters(BuildContext& ctx, XMLElement* robot) {
  substitute(ctx, robot);
}

}  // namespace vsim::vehicles
