// The sweep file reader, the expansion into cases and the sampling (docs/sweeps.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <set>

#include "vsim/analysis/ride_linear.hpp"
#include "vsim/files/yaml_reader.hpp"
#include "vsim/scenarios/sweep.hpp"

namespace vsim::scenarios {

namespace fs = std::filesystem;
using Reader = files::YamlReader<SweepError>;

// ---------------------------------------------------------------------------------------------
// Random numbers

namespace {
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}
}  // namespace

SweepRng::SweepRng(std::uint64_t seed) {
  for (auto& s : s_) s = splitmix64(seed);
}

std::uint64_t SweepRng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double SweepRng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53 + 0x1.0p-54;
}

std::uint64_t SweepRng::below(std::uint64_t n) {
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  for (;;) {
    const std::uint64_t x = next();
    if (x < limit) return x % n;
  }
}

double normal_quantile(double u) {
  // P. J. Acklam, "An algorithm for computing the inverse normal cumulative distribution
  // function" (2003): rational approximations, relative error 1.15e-9, then one Halley step.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  if (!(u > 0.0 && u < 1.0)) return u == 0.0 ? -HUGE_VAL : u == 1.0 ? HUGE_VAL : std::nan("");
  constexpr double low = 0.02425;
  double x;
  if (u < low) {
    const double q = std::sqrt(-2 * std::log(u));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (u <= 1 - low) {
    const double q = u - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  } else {
    const double q = std::sqrt(-2 * std::log1p(-u));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  // Halley: e = Phi(x) - u with Phi(x) = erfc(-x/sqrt 2)/2.
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - u;
  const double g = e * std::sqrt(2 * std::numbers::pi) * std::exp(x * x / 2);
  return x - g / (1 + x * g / 2);
}

double SweepParameter::quantile(double u) const {
  switch (kind) {
    case Kind::Values: {
      const auto n = values.size();
      const auto i =
          std::min<std::size_t>(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1);
      return values[i];
    }
    case Kind::Range:
      return from + u * (to - from);
    case Kind::LogRange:
      return from * std::pow(to / from, u);
    case Kind::Random:
      switch (distribution) {
        case Distribution::Uniform:
          return from + u * (to - from);
        case Distribution::Normal:
          return mean + std * normal_quantile(u);
        case Distribution::Lognormal:
          return std::exp(mean + std * normal_quantile(u));
      }
  }
  return 0.0;
}

std::string format_value(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// ---------------------------------------------------------------------------------------------
// The reader

namespace {

std::vector<double> points(double from, double to, int steps, bool log) {
  std::vector<double> v(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const double f = steps == 1 ? 0.0 : static_cast<double>(i) / (steps - 1);
    v[static_cast<std::size_t>(i)] = log ? from * std::pow(to / from, f) : from + f * (to - from);
  }
  if (steps > 1) v.back() = to;  // exactly the bound written
  return v;
}

int positive_int(const Reader& r, const YAML::Node& n, const std::string& key, long max) {
  const double v = r.number(n, key);
  if (!(v >= 1) || v != std::floor(v) || v > static_cast<double>(max))
    r.expected(n, key, "a whole number from 1 to " + std::to_string(max));
  return static_cast<int>(v);
}

std::vector<std::string> string_list(const Reader& r, const YAML::Node& n, const std::string& key) {
  std::vector<std::string> out;
  if (n.IsScalar()) return {r.string(n, key)};
  if (!n.IsSequence() || n.size() == 0) r.expected(n, key, "a name or a list of names");
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(r.string(n[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

SweepParameter read_parameter(const Reader& r, const std::string& name, const YAML::Node& n) {
  const std::string key = "parameters." + name;
  SweepParameter p;
  p.name = name;
  p.line = Reader::line_of(n);
  const std::set<std::string> kinds = {"values", "range", "log_range", "random"};
  if (!n.IsMap() || n.size() != 1 || !kinds.count(n.begin()->first.Scalar()))
    r.fail(n, key,
           "expected a mapping with one of: values: [...], range: {from, to, steps}, "
           "log_range: {from, to, steps}, random: {distribution, ...}; found " +
               (n.IsMap() && n.size() > 0 ? "keys " +
                                                [&] {
                                                  std::string s;
                                                  for (const auto& kv : n)
                                                    s +=
                                                        (s.empty() ? "" : ", ") + kv.first.Scalar();
                                                  return s;
                                                }()
                                          : Reader::found(n)));
  const std::string kind = n.begin()->first.Scalar();
  const YAML::Node v = n.begin()->second;
  const std::string k = key + "." + kind;
  if (kind == "values") {
    p.kind = SweepParameter::Kind::Values;
    if (!v.IsSequence() || v.size() == 0) r.expected(v, k, "a non-empty list of numbers");
    for (std::size_t i = 0; i < v.size(); ++i)
      p.values.push_back(r.number(v[i], k + "[" + std::to_string(i) + "]"));
  } else if (kind == "range" || kind == "log_range") {
    const bool log = kind == "log_range";
    p.kind = log ? SweepParameter::Kind::LogRange : SweepParameter::Kind::Range;
    r.mapping(v, k, {"from", "to", "steps"}, {"from", "to"});
    p.from = log ? r.positive(v["from"], k + ".from") : r.number(v["from"], k + ".from");
    p.to = log ? r.positive(v["to"], k + ".to") : r.number(v["to"], k + ".to");
    if (v["steps"]) {
      p.steps = positive_int(r, v["steps"], k + ".steps", 1000000);
      p.values = points(p.from, p.to, p.steps, log);
    }
  } else {
    p.kind = SweepParameter::Kind::Random;
    if (!v.IsMap()) r.expected(v, k, "a mapping {distribution: uniform|normal|lognormal, ...}");
    if (!v["distribution"]) r.fail(v, k, "missing required key 'distribution'");
    const std::string dist = r.string(v["distribution"], k + ".distribution");
    if (dist == "uniform") {
      p.distribution = SweepParameter::Distribution::Uniform;
      r.mapping(v, k, {"distribution", "from", "to"}, {"from", "to"});
      p.from = r.number(v["from"], k + ".from");
      p.to = r.number(v["to"], k + ".to");
      if (!(p.to > p.from)) r.fail(v["to"], k + ".to", "expected a number above from");
    } else if (dist == "normal") {
      p.distribution = SweepParameter::Distribution::Normal;
      r.mapping(v, k, {"distribution", "mean", "std"}, {"mean", "std"});
      p.mean = r.number(v["mean"], k + ".mean");
      p.std = r.positive(v["std"], k + ".std");
    } else if (dist == "lognormal") {
      p.distribution = SweepParameter::Distribution::Lognormal;
      r.mapping(v, k, {"distribution", "mu", "sigma"}, {"mu", "sigma"});
      p.mean = r.number(v["mu"], k + ".mu");
      p.std = r.positive(v["sigma"], k + ".sigma");
    } else {
      r.expected(v["distribution"], k + ".distribution", "uniform, normal or lognormal");
    }
  }
  return p;
}

LineariseCase read_linearise(const Reader& r, const YAML::Node& n, const fs::path& base) {
  r.mapping(n, "linearise",
            {"model", "parameter_set", "at", "input_values", "inputs", "outputs", "controller"},
            {"model"});
  LineariseCase l;
  const auto resolve = [&](const std::string& f) { return (base / f).lexically_normal().string(); };
  l.model = resolve(r.string(n["model"], "linearise.model"));
  if (n["parameter_set"]) l.parameter_set = r.string(n["parameter_set"], "linearise.parameter_set");
  if (n["at"]) {
    l.at = r.string(n["at"], "linearise.at");
    if (l.at != "equilibrium" && l.at != "nominal") l.at = resolve(l.at);
  }
  if (const auto iv = n["input_values"]) {
    if (!iv.IsMap()) r.expected(iv, "linearise.input_values", "a mapping {input: value}");
    r.unique_keys(iv, "linearise.input_values");
    for (const auto& kv : iv) {
      const std::string name = kv.first.Scalar();
      l.operating_inputs.push_back(
          name + "=" + format_value(r.number(kv.second, "linearise.input_values." + name)));
    }
  }
  if (n["inputs"]) l.inputs = string_list(r, n["inputs"], "linearise.inputs");
  if (n["outputs"]) l.outputs = string_list(r, n["outputs"], "linearise.outputs");
  if (n["controller"]) {
    const std::string c = r.string(n["controller"], "linearise.controller");
    if (c != "none") l.controller = resolve(c);
  }
  return l;
}

RideCase read_ride(const Reader& r, const YAML::Node& n, const fs::path& base) {
  r.mapping(n, "ride",
            {"model", "road", "speed", "parameter_set", "at", "input_values", "outputs",
             "controller", "n_min", "n_max"},
            {"model", "road", "speed"});
  RideCase c;
  const auto resolve = [&](const std::string& f) { return (base / f).lexically_normal().string(); };
  c.model = resolve(r.string(n["model"], "ride.model"));
  c.road = r.string(n["road"], "ride.road");
  try {
    (void)analysis::parse_iso8608_road(c.road);
  } catch (const std::invalid_argument&) {
    r.expected(n["road"], "ride.road", "iso8608:CLASS with CLASS A to H, e.g. iso8608:C");
  }
  c.speed = r.positive(n["speed"], "ride.speed");
  if (n["parameter_set"]) c.parameter_set = r.string(n["parameter_set"], "ride.parameter_set");
  if (n["at"]) {
    c.at = r.string(n["at"], "ride.at");
    if (c.at != "equilibrium" && c.at != "nominal") c.at = resolve(c.at);
  }
  if (const auto iv = n["input_values"]) {
    if (!iv.IsMap()) r.expected(iv, "ride.input_values", "a mapping {input: value}");
    r.unique_keys(iv, "ride.input_values");
    for (const auto& kv : iv) {
      const std::string name = kv.first.Scalar();
      c.operating_inputs.push_back(name + "=" +
                                   format_value(r.number(kv.second, "ride.input_values." + name)));
    }
  }
  if (n["outputs"]) c.outputs = string_list(r, n["outputs"], "ride.outputs");
  if (n["controller"]) {
    const std::string k = r.string(n["controller"], "ride.controller");
    if (k != "none") c.controller = resolve(k);
  }
  if (n["n_min"]) c.n_min = r.nonnegative(n["n_min"], "ride.n_min");
  if (const auto nm = n["n_max"]) {
    // inf (or YAML's .inf): no upper band limit, a white road-velocity spectrum (vsim ride).
    c.n_max = nm.IsScalar() && (nm.Scalar() == "inf" || nm.Scalar() == ".inf")
                  ? std::numeric_limits<double>::infinity()
                  : r.positive(nm, "ride.n_max");
    if (!(c.n_max > c.n_min)) r.expected(n["n_max"], "ride.n_max", "a number above n_min");
  }
  return c;
}

bool flag(const Reader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar() || (n.Scalar() != "true" && n.Scalar() != "false"))
    r.expected(n, key, "true or false");
  return n.Scalar() == "true";
}

// plots: a list of {kind: lines|tradeoff|carpet, file, x, y, lines, ...}; the names are
// checked against the parameters here, against the metrics here when metrics: lists them, and
// otherwise when the plot is drawn.
std::vector<SweepPlot> read_plots(const Reader& r, const YAML::Node& n, const Sweep& s) {
  if (!n.IsSequence() || n.size() == 0) r.expected(n, "plots", "a list of plots");
  std::vector<SweepPlot> out;
  std::set<std::string> files;
  std::set<std::string> params;
  for (const auto& p : s.parameters) params.insert(p.name);
  std::string param_list;
  for (const auto& p : s.parameters) param_list += (param_list.empty() ? "" : ", ") + p.name;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string k = "plots[" + std::to_string(i) + "]";
    if (!e.IsMap()) r.expected(e, k, "a mapping {kind, file, x, y, ...}");
    SweepPlot p;
    p.line = Reader::line_of(e);
    const std::string kind = e["kind"] ? r.string(e["kind"], k + ".kind") : "lines";
    if (kind == "lines") {
      p.kind = SweepPlot::Kind::Lines;
      r.mapping(e, k, {"kind", "file", "title", "x", "y", "lines", "log_x", "log_y"},
                {"file", "x", "y"});
    } else if (kind == "tradeoff") {
      p.kind = SweepPlot::Kind::Tradeoff;
      r.mapping(e, k, {"kind", "file", "title", "x", "y", "lines", "maximise", "log_x", "log_y"},
                {"file", "x", "y"});
    } else if (kind == "carpet") {
      p.kind = SweepPlot::Kind::Carpet;
      r.mapping(e, k, {"kind", "file", "title", "x", "y", "lines", "log_y"},
                {"file", "x", "y", "lines"});
    } else {
      r.expected(e["kind"], k + ".kind", "lines, tradeoff or carpet");
    }
    p.file = r.string(e["file"], k + ".file");
    if (fs::path(p.file).extension() != ".png")
      r.expected(e["file"], k + ".file", "a .png file name");
    if (!files.insert(p.file).second)
      r.fail(e["file"], k + ".file", "'" + p.file + "' is drawn by an earlier plot too");
    if (e["title"]) p.title = r.string(e["title"], k + ".title");
    p.x = r.string(e["x"], k + ".x");
    p.y = r.string(e["y"], k + ".y");
    if (e["lines"]) p.lines = r.string(e["lines"], k + ".lines");
    if (e["log_x"]) p.log_x = flag(r, e["log_x"], k + ".log_x");
    if (e["log_y"]) p.log_y = flag(r, e["log_y"], k + ".log_y");
    const auto need_param = [&](const std::string& name, const std::string& key,
                                bool controller_ok) {
      if (params.count(name) || (controller_ok && name == "controller" && !s.controllers.empty()))
        return;
      r.expected(e[key], k + "." + key,
                 "a parameter of this sweep (" + param_list +
                     (controller_ok && !s.controllers.empty() ? ", or controller" : "") + ")");
    };
    // With metrics: given the metric names are known before any case runs.
    const auto need_metric = [&](const std::string& name, const std::string& key) {
      if (s.metrics.empty() ||
          std::find(s.metrics.begin(), s.metrics.end(), name) != s.metrics.end())
        return;
      std::string list;
      for (const auto& m : s.metrics) list += (list.empty() ? "" : ", ") + m;
      r.expected(e[key], k + "." + key, "a metric of this sweep's metrics: (" + list + ")");
    };
    need_metric(p.y, "y");
    if (p.kind == SweepPlot::Kind::Tradeoff) need_metric(p.x, "x");
    if (p.kind != SweepPlot::Kind::Tradeoff) need_param(p.x, "x", false);
    if (!p.lines.empty()) need_param(p.lines, "lines", p.kind != SweepPlot::Kind::Carpet);
    if (p.kind == SweepPlot::Kind::Carpet) {
      if (p.lines == p.x) r.fail(e["lines"], k + ".lines", "expected a parameter other than x");
      if (s.combine != Sweep::Combine::Grid)
        r.fail(e, k, "a carpet plot needs combine: grid (one case per pair of values)");
    }
    if (const auto m = e["maximise"]) {
      p.maximise = string_list(r, m, k + ".maximise");
      for (const auto& name : p.maximise)
        if (name != p.x && name != p.y)
          r.expected(m, k + ".maximise", "x or y's metric (" + p.x + ", " + p.y + ")");
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

Sweep load_sweep_from_string(const std::string& yaml, const std::string& display_name,
                             const fs::path& base_dir) {
  const Reader r(display_name);
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw SweepError(display_name, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) r.expected(root, "", "a mapping (a sweep file)");
  r.mapping(root, "",
            {"name", "description", "scenario", "linearise", "ride", "parameters", "combine",
             "samples", "seed", "controllers", "metrics", "keep_runs", "plots"},
            {"parameters"});
  Sweep s;
  s.file = display_name;
  s.name = root["name"] ? r.string(root["name"], "name") : fs::path(display_name).stem().string();
  if (root["description"]) s.description = r.string(root["description"], "description");

  if ((root["scenario"] ? 1 : 0) + (root["linearise"] ? 1 : 0) + (root["ride"] ? 1 : 0) > 1)
    r.fail(root["ride"] ? root["ride"] : root["linearise"], root["ride"] ? "ride" : "linearise",
           "give one of scenario:, linearise: and ride:, not more");
  if (root["ride"]) {
    s.kind = Sweep::CaseKind::Ride;
    s.ride = read_ride(r, root["ride"], base_dir);
  } else if (root["scenario"]) {
    s.kind = Sweep::CaseKind::Scenario;
    s.scenario = (base_dir / r.string(root["scenario"], "scenario")).lexically_normal();
  } else if (root["linearise"]) {
    s.kind = Sweep::CaseKind::Linearise;
    s.linearise = read_linearise(r, root["linearise"], base_dir);
  } else {
    r.fail(root, "",
           "missing what one case is: scenario: FILE, linearise: {model, ...} or "
           "ride: {model, road, speed, ...}");
  }

  const YAML::Node params = root["parameters"];
  if (!params.IsMap() || params.size() == 0)
    r.expected(params, "parameters",
               "a mapping of model parameters to values:, range:, "
               "log_range: or random:");
  r.unique_keys(params, "parameters");
  for (const auto& kv : params)
    s.parameters.push_back(read_parameter(r, kv.first.Scalar(), kv.second));

  std::string combine = "grid";
  if (root["combine"]) combine = r.string(root["combine"], "combine");
  if (combine == "grid")
    s.combine = Sweep::Combine::Grid;
  else if (combine == "zip")
    s.combine = Sweep::Combine::Zip;
  else if (combine == "random")
    s.combine = Sweep::Combine::Random;
  else if (combine == "latin_hypercube")
    s.combine = Sweep::Combine::LatinHypercube;
  else
    r.expected(root["combine"], "combine", "grid, zip, random or latin_hypercube");
  const bool sampled =
      s.combine == Sweep::Combine::Random || s.combine == Sweep::Combine::LatinHypercube;
  if (sampled) {
    if (!root["samples"])
      r.fail(root["combine"], "combine", "combine: " + combine + " needs samples: N");
    s.samples = positive_int(r, root["samples"], "samples", 10000000);
    if (root["seed"]) {
      const double v = r.number(root["seed"], "seed");
      if (v < 0 || v != std::floor(v) || v > 9.007199254740992e15)
        r.expected(root["seed"], "seed", "a whole number from 0 to 2^53");
      s.seed = static_cast<std::uint64_t>(v);
    }
  } else {
    for (const char* k : {"samples", "seed"})
      if (root[k])
        r.fail(root[k], k,
               std::string(k) + " is for combine: random or latin_hypercube, not " + combine);
    std::size_t zip_n = 0;
    for (const auto& p : s.parameters) {
      const YAML::Node pn = params[p.name];
      if (p.kind == SweepParameter::Kind::Random)
        r.fail(pn, "parameters." + p.name,
               "random: needs combine: random or latin_hypercube (combine is " + combine + ")");
      if (p.values.empty())
        r.fail(pn, "parameters." + p.name, "combine: " + combine + " needs steps: in the range");
      if (s.combine == Sweep::Combine::Zip) {
        if (zip_n && p.values.size() != zip_n)
          r.fail(pn, "parameters." + p.name,
                 "combine: zip needs the same number of values for every parameter (" +
                     std::to_string(zip_n) + " for '" + s.parameters.front().name + "', " +
                     std::to_string(p.values.size()) + " here)");
        zip_n = p.values.size();
      }
    }
  }

  if (const auto c = root["controllers"]) {
    s.controllers = string_list(r, c, "controllers");
    for (const auto& name : s.controllers)
      s.controller_files.push_back(name == "none" ? ""
                                                  : (base_dir / name).lexically_normal().string());
    if (s.kind == Sweep::CaseKind::Linearise && root["linearise"]["controller"])
      r.fail(c, "controllers", "give the controller in linearise: or controllers:, not both");
    if (s.kind == Sweep::CaseKind::Ride && root["ride"]["controller"])
      r.fail(c, "controllers", "give the controller in ride: or controllers:, not both");
  }
  // The cases are expanded in memory and numbered with int: a grid past the limit would exhaust
  // memory (or overflow the count) before the first case ran.
  {
    constexpr double kMaxCases = 1e7;
    const double nc = s.controllers.empty() ? 1.0 : static_cast<double>(s.controllers.size());
    double n = 1.0;
    std::string what;
    if (sampled) {
      n = static_cast<double>(s.samples);
      what = std::to_string(s.samples) + " samples";
    } else if (s.combine == Sweep::Combine::Zip) {
      n = static_cast<double>(s.parameters.front().values.size());
      what = "zip of " + std::to_string(s.parameters.front().values.size()) + " values";
    } else {
      for (const auto& p : s.parameters) {
        n *= static_cast<double>(p.values.size());
        what += (what.empty() ? "grid of " : " x ") + p.name + " (" +
                std::to_string(p.values.size()) + ")";
      }
    }
    if (n * nc > kMaxCases) {
      char count[32];
      std::snprintf(count, sizeof count, "%.6g", n * nc);
      r.fail(sampled ? root["samples"] : params, sampled ? "samples" : "parameters",
             "the " + what +
                 (nc > 1 ? " x " + std::to_string(s.controllers.size()) + " controllers" : "") +
                 " makes " + count +
                 " cases; at most 10000000 are allowed (split the study into several sweeps)");
    }
  }
  if (const auto m = root["metrics"]) {
    s.metrics = string_list(r, m, "metrics");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < s.metrics.size(); ++i)
      if (!seen.insert(s.metrics[i]).second)
        r.fail(m.IsSequence() ? m[i] : m, "metrics", "'" + s.metrics[i] + "' is listed twice");
  }
  if (const auto k = root["keep_runs"]) {
    if (!k.IsScalar() || (k.Scalar() != "true" && k.Scalar() != "false"))
      r.expected(k, "keep_runs", "true or false");
    s.keep_runs = k.Scalar() == "true";
  }
  if (const auto p = root["plots"]) s.plots = read_plots(r, p, s);
  return s;
}

Sweep load_sweep(const fs::path& file) {
  const auto root = Reader::load_file(file.string(), "sweep file");  // names a bad file
  (void)root;
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return load_sweep_from_string(text, file.string(), file.parent_path());
}

// ---------------------------------------------------------------------------------------------
// Cases

std::vector<SweepCase> expand_cases(const Sweep& s) {
  std::vector<std::vector<double>> sets;  // one value per parameter
  const std::size_t np = s.parameters.size();
  switch (s.combine) {
    case Sweep::Combine::Grid: {
      std::size_t n = 1;
      for (const auto& p : s.parameters) n *= p.values.size();
      for (std::size_t k = 0; k < n; ++k) {
        std::vector<double> v(np);
        std::size_t rest = k;
        for (std::size_t j = np; j-- > 0;) {  // the last parameter varies fastest
          const auto m = s.parameters[j].values.size();
          v[j] = s.parameters[j].values[rest % m];
          rest /= m;
        }
        sets.push_back(std::move(v));
      }
      break;
    }
    case Sweep::Combine::Zip:
      for (std::size_t k = 0; k < s.parameters.front().values.size(); ++k) {
        std::vector<double> v(np);
        for (std::size_t j = 0; j < np; ++j) v[j] = s.parameters[j].values[k];
        sets.push_back(std::move(v));
      }
      break;
    case Sweep::Combine::Random: {
      SweepRng rng(s.seed);
      const auto n = static_cast<std::size_t>(s.samples);
      for (std::size_t k = 0; k < n; ++k) {
        std::vector<double> v(np);
        for (std::size_t j = 0; j < np; ++j) v[j] = s.parameters[j].quantile(rng.uniform());
        sets.push_back(std::move(v));
      }
      break;
    }
    case Sweep::Combine::LatinHypercube: {
      // McKay, Beckman & Conover (1979): per parameter, a random permutation of the n strata
      // of probability (Fisher-Yates), one uniform point inside each.
      SweepRng rng(s.seed);
      const auto n = static_cast<std::size_t>(s.samples);
      sets.assign(n, std::vector<double>(np));
      std::vector<std::size_t> perm(n);
      for (std::size_t j = 0; j < np; ++j) {
        for (std::size_t k = 0; k < n; ++k) perm[k] = k;
        for (std::size_t k = n; k > 1; --k) std::swap(perm[k - 1], perm[rng.below(k)]);
        for (std::size_t k = 0; k < n; ++k) {
          const double u = (static_cast<double>(perm[k]) + rng.uniform()) / static_cast<double>(n);
          sets[k][j] = s.parameters[j].quantile(u);
        }
      }
      break;
    }
  }
  std::vector<SweepCase> cases;
  const int nc = s.controllers.empty() ? 1 : static_cast<int>(s.controllers.size());
  for (int c = 0; c < nc; ++c)
    for (const auto& v : sets)
      cases.push_back({static_cast<int>(cases.size()) + 1, s.controllers.empty() ? -1 : c, v});
  return cases;
}

std::string describe_cases(const Sweep& s, const std::vector<SweepCase>& cases) {
  std::string out;
  char b[64];
  out += "case";
  if (!s.controllers.empty()) out += "  controller";
  for (const auto& p : s.parameters) {
    std::snprintf(b, sizeof b, "  %14s", p.name.c_str());
    out += b;
  }
  out += "\n";
  for (const auto& c : cases) {
    std::snprintf(b, sizeof b, "%4d", c.id);
    out += b;
    if (c.controller >= 0) out += "  " + s.controllers[static_cast<std::size_t>(c.controller)];
    for (double v : c.values) {
      std::snprintf(b, sizeof b, "  %14.8g", v);
      out += b;
    }
    out += "\n";
  }
  return out;
}

}  // namespace vsim::scenarios
