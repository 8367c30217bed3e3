#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "road_section.hpp"
#include "vsim/files/text.hpp"
#include "vsim/files/yaml_reader.hpp"
#include "vsim/scenarios/scenario.hpp"

namespace vsim::scenarios {
namespace {

// Reads YAML nodes with errors of the form FILE:LINE: key 'a.b': expected ..., found ...
using Reader = files::YamlReader<ScenarioError>;

core::PiecewiseLinear read_signal(const Reader& r, const YAML::Node& spec, const std::string& key,
                                  double duration, std::string& kind) {
  if (spec.IsScalar()) {  // shorthand: a constant
    kind = "constant";
    return core::PiecewiseLinear(r.number(spec, key));
  }
  r.mapping(spec, key, {"constant", "step", "ramp", "table"});
  if (spec.size() != 1) r.fail(spec, key, "expected exactly one of constant, step, ramp, table");
  const auto kv = *spec.begin();
  kind = kv.first.Scalar();
  const YAML::Node& v = kv.second;
  const std::string k = key + "." + kind;
  try {
    if (kind == "constant") return core::PiecewiseLinear(r.number(v, k));
    if (kind == "step") {
      r.mapping(v, k, {"time", "value", "initial"}, {"time", "value"});
      const double t = r.nonnegative(v["time"], k + ".time");
      const double before = v["initial"] ? r.number(v["initial"], k + ".initial") : 0.0;
      return core::PiecewiseLinear({{t, before}, {t, r.number(v["value"], k + ".value")}});
    }
    if (kind == "ramp") {
      r.mapping(v, k, {"start", "slope", "end", "initial"}, {"start", "slope"});
      const double t0 = r.nonnegative(v["start"], k + ".start");
      const double slope = r.number(v["slope"], k + ".slope");
      const double t1 = v["end"] ? r.number(v["end"], k + ".end") : std::max(duration, t0);
      if (t1 < t0) r.expected(v["end"], k + ".end", "a time not before start");
      const double y0 = v["initial"] ? r.number(v["initial"], k + ".initial") : 0.0;
      if (t1 == t0) return core::PiecewiseLinear(y0);
      return core::PiecewiseLinear({{t0, y0}, {t1, y0 + slope * (t1 - t0)}});
    }
    // table
    if (!v.IsSequence() || v.size() == 0) r.expected(v, k, "a list of [time, value] rows");
    std::vector<std::pair<double, double>> rows;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const YAML::Node& row = v[i];
      const std::string rk = k + "[" + std::to_string(i) + "]";
      if (!row.IsSequence() || row.size() != 2) r.expected(row, rk, "a [time, value] pair");
      rows.emplace_back(r.number(row[0], rk), r.number(row[1], rk));
      if (i > 0 && rows[i].first < rows[i - 1].first)
        r.fail(row, rk,
               "time " + row[0].Scalar() +
                   " is before the previous row's; table times "
                   "must not decrease");
      if (i > 1 && rows[i].first == rows[i - 2].first)
        r.fail(row, rk,
               "time " + row[0].Scalar() +
                   " appears a third time; a repeated time is "
                   "one step, so a time may appear at most twice");
    }
    return core::PiecewiseLinear(std::move(rows));
  } catch (const core::Error& e) {
    r.fail(v, k, e.what());
  }
}

void read_parameters(const Reader& r, const YAML::Node& p, const std::string& key,
                     std::vector<std::pair<std::string, std::string>>& out,
                     std::vector<int>& lines) {
  if (!p.IsMap()) r.expected(p, key, "a mapping of parameter names to values");
  r.unique_keys(p, key);
  for (const auto& kv : p) {
    const std::string k = kv.first.Scalar();
    if (!kv.second.IsScalar()) r.expected(kv.second, key + "." + k, "a number or expression");
    out.emplace_back(k, kv.second.Scalar());
    lines.push_back(kv.first.Mark().line + 1);
  }
}

std::vector<std::string> string_list(const Reader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) r.expected(n, key, "a non-empty list of signal names");
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n.size(); ++i)
    v.push_back(r.string(n[i], key + "[" + std::to_string(i) + "]"));
  return v;
}

int positive_int(const Reader& r, const YAML::Node& n, const std::string& key, int max) {
  const double v = r.number(n, key);
  if (v != std::floor(v) || v < 1 || v > max)
    r.expected(n, key, "an integer from 1 to " + std::to_string(max));
  return static_cast<int>(v);
}

// "WxH", e.g. 1280x720; both even (H.264 with 4:2:0 chroma needs even sizes).
void read_size(const Reader& r, const YAML::Node& n, const std::string& key, int& w, int& h) {
  const std::string t = r.string(n, key);
  int a = 0, b = 0;
  char x = 0, extra = 0;
  if (std::sscanf(t.c_str(), "%d%c%d%c", &a, &x, &b, &extra) != 3 || x != 'x' || a < 16 || b < 16 ||
      a > 8192 || b > 8192 || a % 2 || b % 2)
    r.expected(n, key, "WIDTHxHEIGHT with even numbers from 16 to 8192, e.g. 1280x720");
  w = a;
  h = b;
}

void read_render(const Reader& r, const YAML::Node& n, RenderSpec& spec) {
  r.mapping(n, "render",
            {"camera", "fps", "size", "exaggerate", "signals", "angles", "video", "frames"});
  spec.present = true;
  spec.line = n.Mark().line + 1;
  if (n["camera"]) {
    spec.camera = r.string(n["camera"], "render.camera");
    const auto& names = camera_names();
    if (std::find(names.begin(), names.end(), spec.camera) == names.end())
      r.expected(n["camera"], "render.camera", "one of side, rear, three-quarter, follow");
  }
  if (n["fps"]) spec.fps = positive_int(r, n["fps"], "render.fps", 240);
  if (n["size"]) read_size(r, n["size"], "render.size", spec.width, spec.height);
  if (n["exaggerate"]) spec.exaggerate = r.positive(n["exaggerate"], "render.exaggerate");
  if (n["signals"]) spec.signals = string_list(r, n["signals"], "render.signals");
  if (n["angles"]) {
    const std::string a = r.string(n["angles"], "render.angles");
    if (a != "deg" && a != "rad") r.expected(n["angles"], "render.angles", "deg or rad");
    spec.degrees = a == "deg";
  }
  if (n["video"]) spec.video = r.string(n["video"], "render.video");
  if (n["frames"]) spec.frames = r.string(n["frames"], "render.frames");
}

// `when:` (docs/file-formats.md#events).
void read_events(const Reader& r, const YAML::Node& w, double duration,
                 std::vector<EventSpec>& out) {
  if (!w.IsSequence() || w.size() == 0) r.expected(w, "when", "a list of events");
  for (std::size_t i = 0; i < w.size(); ++i) {
    const std::string k = "when[" + std::to_string(i) + "]";
    const YAML::Node& n = w[i];
    r.mapping(n, k,
              {"signal", "above", "below", "crosses", "after", "repeat", "stop", "start", "replace",
               "end", "controller"});
    EventSpec e;
    e.line = n.Mark().line + 1;
    int conditions = 0;
    for (const auto& [key, kind] :
         {std::pair{"above", EventSpec::Kind::Above}, std::pair{"below", EventSpec::Kind::Below},
          std::pair{"crosses", EventSpec::Kind::Crosses}})
      if (n[key]) {
        ++conditions;
        e.kind = kind;
        e.value = r.number(n[key], k + "." + key);
      }
    if (conditions > 1) r.fail(n, k, "expected one of above, below, crosses, not several");
    if (n["signal"]) {
      e.signal = r.string(n["signal"], k + ".signal");
      e.signal_line = n["signal"].Mark().line + 1;
      if (conditions == 0)
        r.fail(n, k, "a signal trigger needs one of above, below, crosses (a threshold)");
    } else if (conditions == 1) {
      r.fail(n, k, "expected 'signal' (the signal that above, below or crosses tests)");
    } else if (!n["after"]) {
      r.fail(n, k, "expected a trigger: signal with above, below or crosses, or after (a time)");
    }
    if (n["after"]) {
      e.after = r.nonnegative(n["after"], k + ".after");
      if (e.after > duration) r.expected(n["after"], k + ".after", "a time within the duration");
    }
    if (n["repeat"]) {
      const auto& v = n["repeat"];
      if (!v.IsScalar() || (v.Scalar() != "true" && v.Scalar() != "false"))
        r.expected(v, k + ".repeat", "true or false");
      e.repeat = v.Scalar() == "true";
      if (e.repeat && e.signal.empty())
        r.fail(v, k + ".repeat", "a time trigger fires once; repeat needs a signal trigger");
    }
    if (auto st = n["stop"]) {
      if (st.IsScalar()) {
        e.stop.push_back(r.string(st, k + ".stop"));
      } else {
        if (!st.IsSequence() || st.size() == 0)
          r.expected(st, k + ".stop", "an input name or a list of input names");
        for (std::size_t j = 0; j < st.size(); ++j)
          e.stop.push_back(r.string(st[j], k + ".stop[" + std::to_string(j) + "]"));
      }
    }
    for (const char* part : {"start", "replace"}) {
      auto m = n[part];
      if (!m) continue;
      const std::string pk = k + "." + part;
      if (!m.IsMap() || m.size() == 0) r.expected(m, pk, "a mapping of input names to signals");
      r.unique_keys(m, pk);
      for (const auto& kv : m) {
        InputSpec spec;
        spec.name = kv.first.Scalar();
        spec.line = kv.first.Mark().line + 1;
        spec.signal = read_signal(r, kv.second, pk + "." + spec.name, duration, spec.kind);
        (std::string(part) == "start" ? e.start : e.replace).push_back(std::move(spec));
      }
    }
    if (auto en = n["end"]) {
      if (!en.IsScalar() || en.Scalar() != "true") r.expected(en, k + ".end", "true");
      e.end = true;
    }
    if (auto c = n["controller"]) {
      const std::string v = c.IsScalar() ? c.Scalar() : "";
      // YAML 1.1 reads a bare on/off as a boolean; yaml-cpp keeps the text.
      if (v != "on" && v != "off") r.expected(c, k + ".controller", "on or off");
      e.controller = v == "on" ? 1 : 0;
    }
    if (e.stop.empty() && e.start.empty() && e.replace.empty() && !e.end && e.controller < 0)
      r.fail(n, k, "expected an action: stop, start, replace, end or controller");
    out.push_back(std::move(e));
  }
}

}  // namespace

Scenario load_scenario_from_string(const std::string& text, const std::string& display_name,
                                   const std::filesystem::path& base_dir) {
  Reader r(display_name);
  const YAML::Node root = files::YamlReader<ScenarioError>::load_text(text, display_name);
  if (!root.IsMap()) throw ScenarioError(display_name + ":1: expected a mapping of scenario keys");
  r.mapping(root, "",
            {"name", "description", "model", "parameter_set", "parameters", "duration", "output",
             "inputs", "solver", "initial", "label", "render", "plots", "compare", "controller",
             "allow_other_model", "road", "metrics", "when"},
            {"model", "duration"});
  Scenario s;
  s.file = display_name;
  s.name = root["name"] ? r.string(root["name"], "name")
                        : std::filesystem::path(display_name).stem().string();
  if (root["description"]) s.description = r.string(root["description"], "description");
  const std::filesystem::path model = r.string(root["model"], "model");
  s.model_line = root["model"].Mark().line + 1;
  s.model = model.is_absolute() ? model : base_dir / model;
  if (root["parameter_set"]) {
    s.parameter_set = r.string(root["parameter_set"], "parameter_set");
    s.parameter_set_origin =
        r.file() + ":" + std::to_string(r.line_of(root["parameter_set"])) + ": key 'parameter_set'";
  }
  if (auto p = root["parameters"])
    read_parameters(r, p, "parameters", s.parameters, s.parameter_lines);
  s.label = root["label"] ? r.string(root["label"], "label")
                          : (s.parameter_set.empty() ? "default" : s.parameter_set);
  if (auto c = root["compare"]) {
    r.mapping(c, "compare", {"label", "parameter_set", "parameters", "controller"}, {"label"});
    s.compare.present = true;
    s.compare.line = c.Mark().line + 1;
    s.compare.label = r.string(c["label"], "compare.label");
    const auto& l = s.compare.label;
    if (l == "." || l == ".." || l.find_first_of("/\\") != std::string::npos)
      r.expected(c["label"], "compare.label", "a name usable as a directory name");
    if (c["parameter_set"]) {
      s.compare.parameter_set = r.string(c["parameter_set"], "compare.parameter_set");
      s.compare.parameter_set_origin = r.file() + ":" +
                                       std::to_string(r.line_of(c["parameter_set"])) +
                                       ": key 'compare.parameter_set'";
    }
    if (auto p = c["parameters"])
      read_parameters(r, p, "compare.parameters", s.compare.parameters, s.compare.parameter_lines);
    if (c["controller"]) {
      s.compare.controller_set = true;
      const std::string v = r.string(c["controller"], "compare.controller");
      if (v != "none") {
        const std::filesystem::path f = v;
        s.compare.controller = f.is_absolute() ? f : base_dir / f;
      }
    }
  }
  if (auto c = root["controller"]) {
    const std::string v = r.string(c, "controller");
    s.controller_line = c.Mark().line + 1;
    if (v != "none") {
      const std::filesystem::path f = v;
      s.controller = f.is_absolute() ? f : base_dir / f;
    }
  }
  if (auto a = root["allow_other_model"]) {
    if (!a.IsScalar() || (a.Scalar() != "true" && a.Scalar() != "false"))
      r.expected(a, "allow_other_model", "true or false");
    s.allow_other_model = a.Scalar() == "true";
  }
  if (auto rn = root["render"]) read_render(r, rn, s.render);
  if (auto rd = root["road"]) read_road_section(r, rd, base_dir, s.road);
  if (auto m = root["metrics"]) read_metrics_section(r, m, s.metrics);
  if (auto pl = root["plots"]) {
    if (!pl.IsSequence()) r.expected(pl, "plots", "a list of plots");
    for (std::size_t i = 0; i < pl.size(); ++i) {
      const std::string k = "plots[" + std::to_string(i) + "]";
      const YAML::Node& n = pl[i];
      r.mapping(n, k, {"file", "signals", "title", "size", "kind", "from", "segment"},
                {"file", "signals"});
      PlotSpec ps;
      ps.line = n.Mark().line + 1;
      ps.file = r.string(n["file"], k + ".file");
      ps.signals = string_list(r, n["signals"], k + ".signals");
      if (n["title"]) ps.title = r.string(n["title"], k + ".title");
      if (n["size"]) read_size(r, n["size"], k + ".size", ps.width, ps.height);
      if (n["kind"]) {
        const std::string kind = r.string(n["kind"], k + ".kind");
        if (kind == "psd")
          ps.kind = PlotSpec::Kind::Psd;
        else if (kind != "time")
          r.expected(n["kind"], k + ".kind", "time or psd");
      }
      for (const char* key : {"from", "segment"})
        if (n[key] && ps.kind != PlotSpec::Kind::Psd)
          r.fail(n[key], k + "." + key,
                 "is a key of PSD plots only (kind: psd); a time plot shows the whole run");
      if (n["from"]) ps.from = r.nonnegative(n["from"], k + ".from");
      if (n["segment"]) ps.segment = r.positive(n["segment"], k + ".segment");
      s.plots.push_back(std::move(ps));
    }
  }
  s.duration = r.positive(root["duration"], "duration");

  s.output_dt = s.duration / 1000.0;
  if (auto o = root["output"]) {
    r.mapping(o, "output", {"dt", "signals"});
    if (o["dt"]) s.output_dt = r.positive(o["dt"], "output.dt");
    if (auto sig = o["signals"]) {
      if (!sig.IsSequence()) r.expected(sig, "output.signals", "a list of signal names");
      s.signals_line = sig.Mark().line + 1;
      std::map<std::string, std::size_t> seen;
      for (std::size_t i = 0; i < sig.size(); ++i) {
        const std::string key = "output.signals[" + std::to_string(i) + "]";
        s.signals.push_back(r.string(sig[i], key));
        if (const auto [at, fresh] = seen.emplace(s.signals.back(), i); !fresh)
          r.fail(sig[i], key,
                 "'" + s.signals.back() + "' is listed twice (first as output.signals[" +
                     std::to_string(at->second) + "])");
      }
    }
  }
  if (s.output_dt > s.duration)
    r.expected(root["output"]["dt"], "output.dt", "at most the duration");
  if (s.duration / s.output_dt > 1e8)
    r.fail(root["output"], "output.dt", "would write more than 1e8 rows; choose a larger dt");

  if (auto in = root["inputs"]) {
    if (!in.IsMap()) r.expected(in, "inputs", "a mapping of input names to signals");
    r.unique_keys(in, "inputs");
    s.inputs_line = in.Mark().line + 1;
    for (const auto& kv : in) {
      InputSpec spec;
      spec.name = kv.first.Scalar();
      spec.line = kv.first.Mark().line + 1;
      spec.signal = read_signal(r, kv.second, "inputs." + spec.name, s.duration, spec.kind);
      s.inputs.push_back(std::move(spec));
    }
  }
  if (auto so = root["solver"]) {
    r.mapping(so, "solver",
              {"rtol", "atol", "max_step", "initial_step", "max_order", "jacobian", "newton_matrix",
               "linear_solver", "formulation", "newton_convergence", "max_steps", "max_wall_time",
               "min_step"});
    // The bounds of a run (docs/reliability.md).
    if (so["max_steps"]) {
      const double m = r.number(so["max_steps"], "solver.max_steps");
      if (m != std::floor(m) || m < 1 || m > 1e12)
        r.expected(so["max_steps"], "solver.max_steps", "an integer from 1 to 1e12");
      s.solver.max_steps = static_cast<long>(m);
    }
    if (so["max_wall_time"])
      s.solver.max_wall_time = r.positive(so["max_wall_time"], "solver.max_wall_time");
    if (so["min_step"]) s.solver.min_step = r.positive(so["min_step"], "solver.min_step");
    if (so["rtol"]) {
      // Below ~100 eps IDA cannot meet it (its first step came out 0 and it stopped with a
      // misleading tstop message); 1 or more asks for no accuracy at all.
      s.solver.rtol = r.number(so["rtol"], "solver.rtol");
      if (!(s.solver.rtol >= 1e-14 && s.solver.rtol < 1))
        r.expected(so["rtol"], "solver.rtol", "a relative tolerance from 1e-14 to below 1");
    }
    if (so["atol"]) s.solver.atol = r.positive(so["atol"], "solver.atol");
    if (so["max_step"]) s.solver.max_step = r.positive(so["max_step"], "solver.max_step");
    if (so["initial_step"])
      s.solver.initial_step = r.positive(so["initial_step"], "solver.initial_step");
    if (so["max_order"]) {
      const double o = r.number(so["max_order"], "solver.max_order");
      if (o != std::floor(o) || o < 1 || o > 5)
        r.expected(so["max_order"], "solver.max_order", "an integer from 1 to 5");
      s.solver.max_order = static_cast<int>(o);
    }
    if (so["jacobian"]) {
      const std::string j = r.string(so["jacobian"], "solver.jacobian");
      if (j != "analytic" && j != "finite_difference")
        r.expected(so["jacobian"], "solver.jacobian", "analytic or finite_difference");
      s.solver.analytic_jacobian = j == "analytic";
    }
    if (so["newton_matrix"]) {
      const std::string j = r.string(so["newton_matrix"], "solver.newton_matrix");
      if (j != "analytic" && j != "difference")
        r.expected(so["newton_matrix"], "solver.newton_matrix", "analytic or difference");
      s.solver.newton_matrix =
          j == "analytic" ? core::NewtonMatrix::Analytic : core::NewtonMatrix::Difference;
    }
    if (so["newton_convergence"])
      s.solver.newton_convergence =
          r.positive(so["newton_convergence"], "solver.newton_convergence");
    if (so["formulation"]) {
      const std::string j = r.string(so["formulation"], "solver.formulation");
      if (j != "ggl" && j != "minimal")
        r.expected(so["formulation"], "solver.formulation", "ggl or minimal");
      s.solver.formulation = j == "ggl" ? core::Formulation::Ggl : core::Formulation::Minimal;
    }
    if (so["linear_solver"]) {
      const std::string j = r.string(so["linear_solver"], "solver.linear_solver");
      if (j != "structured" && j != "eigen" && j != "sundials")
        r.expected(so["linear_solver"], "solver.linear_solver", "structured, eigen or sundials");
      s.solver.linear_solver = j == "structured" ? core::LinearSolver::Structured
                               : j == "eigen"    ? core::LinearSolver::EigenDense
                                                 : core::LinearSolver::SundialsDense;
    }
  }
  if (auto w = root["when"]) read_events(r, w, s.duration, s.events);
  if (auto init = root["initial"]) {
    s.initial_line = init.Mark().line + 1;
    if (init.IsScalar()) {
      if (init.Scalar() != "rest" && init.Scalar() != "nominal" && init.Scalar() != "equilibrium")
        r.expected(init, "initial",
                   "'rest' or 'nominal' (the nominal configuration at rest), 'equilibrium' (the "
                   "static equilibrium for the inputs at t = 0) or a mapping with "
                   "positions/velocities");
      s.initial_equilibrium = init.Scalar() == "equilibrium";
    } else {
      r.mapping(init, "initial", {"positions", "velocities"});
      for (const char* part : {"positions", "velocities"}) {
        auto n = init[part];
        if (!n) continue;
        const std::string k = std::string("initial.") + part;
        if (!n.IsMap()) r.expected(n, k, "a mapping of coordinate names to values");
        r.unique_keys(n, k);
        const bool pos = std::string(part) == "positions";
        auto& dst = pos ? s.initial_positions : s.initial_velocities;
        auto& lines = pos ? s.initial_position_lines : s.initial_velocity_lines;
        for (const auto& kv : n) {
          dst[kv.first.Scalar()] = r.number(kv.second, k + "." + kv.first.Scalar());
          lines[kv.first.Scalar()] = kv.first.Mark().line + 1;
        }
      }
    }
  }
  return s;
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::string text;
  try {
    text = files::read_text_file(file, "scenario file");
  } catch (const files::FileError& e) {
    throw ScenarioError(e.what());
  }
  return load_scenario_from_string(text, file.string(), file.parent_path());
}

}  // namespace vsim::scenarios
