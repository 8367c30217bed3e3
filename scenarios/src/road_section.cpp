#include "road_section.hpp"

#include <cmath>

namespace vsim::scenarios {
namespace {

using Reader = files::YamlReader<ScenarioError>;

int track_of(const Reader& r, const YAML::Node& n, const std::string& key) {
  if (!n) return 3;
  const std::string t = r.string(n, key);
  if (t == "left") return 1;
  if (t == "right") return 2;
  if (t == "both") return 3;
  r.expected(n, key, "left, right or both");
}

bool shape_of(const Reader& r, const YAML::Node& n, const std::string& key) {
  if (!n) return false;
  const std::string t = r.string(n, key);
  if (t == "half-sine") return false;
  if (t == "cosine") return true;
  r.expected(n, key, "half-sine or cosine");
}

RoadEvent read_event(const Reader& r, const YAML::Node& item, const std::string& key) {
  r.mapping(item, key, {"bump", "pothole", "step", "ramp", "sine"});
  if (item.size() != 1)
    r.fail(item, key, "expected exactly one of bump, pothole, step, ramp, sine");
  const auto kv = *item.begin();
  const std::string kind = kv.first.Scalar();
  const YAML::Node& v = kv.second;
  const std::string k = key + "." + kind;
  RoadEvent e;
  if (kind == "bump" || kind == "pothole") {
    const char* h = kind == "bump" ? "height" : "depth";
    r.mapping(v, k, {"at", h, "length", "shape", "track"}, {"at", h, "length"});
    e.kind = kind == "bump" ? RoadEvent::Kind::Bump : RoadEvent::Kind::Pothole;
    e.height = r.number(v[h], k + "." + h);
    e.length = r.positive(v["length"], k + ".length");
    e.cosine = shape_of(r, v["shape"], k + ".shape");
  } else if (kind == "step" || kind == "ramp") {
    r.mapping(v, k, {"at", "height", "length", "track"},
              kind == "step" ? std::set<std::string>{"at", "height"}
                             : std::set<std::string>{"at", "height", "length"});
    e.kind = kind == "step" ? RoadEvent::Kind::Step : RoadEvent::Kind::Ramp;
    e.height = r.number(v["height"], k + ".height");
    // A point-follower tyre on a sharp step has an unbounded speed: a step rises over 2 cm
    // (half-cosine) unless told otherwise.
    e.length = v["length"] ? r.positive(v["length"], k + ".length") : 0.02;
  } else {  // sine
    r.mapping(v, k, {"at", "amplitude", "wavelength", "length", "track"},
              {"at", "amplitude", "wavelength"});
    e.kind = RoadEvent::Kind::Sine;
    e.height = r.number(v["amplitude"], k + ".amplitude");
    e.wavelength = r.positive(v["wavelength"], k + ".wavelength");
    e.length = v["length"] ? r.positive(v["length"], k + ".length") : 0.0;
  }
  e.at = r.number(v["at"], k + ".at");
  e.tracks = track_of(r, v["track"], k + ".track");
  return e;
}

}  // namespace

void read_road_section(const Reader& r, const YAML::Node& n, const std::filesystem::path& base_dir,
                       RoadSpec& spec) {
  r.mapping(n, "road", {"speed", "iso8608", "file", "events", "wheels"});
  spec.present = true;
  spec.line = n.Mark().line + 1;
  if (auto sp = n["speed"]) {
    spec.speed_given = true;
    spec.speed_line = sp.Mark().line + 1;
    if (sp.IsScalar()) {
      spec.speed = core::PiecewiseLinear(r.nonnegative(sp, "road.speed"));
    } else {
      r.mapping(sp, "road.speed", {"table"}, {"table"});
      const YAML::Node& t = sp["table"];
      if (!t.IsSequence() || t.size() == 0)
        r.expected(t, "road.speed.table", "a list of [time, speed] rows");
      std::vector<std::pair<double, double>> rows;
      for (std::size_t i = 0; i < t.size(); ++i) {
        const std::string rk = "road.speed.table[" + std::to_string(i) + "]";
        if (!t[i].IsSequence() || t[i].size() != 2) r.expected(t[i], rk, "a [time, speed] pair");
        rows.emplace_back(r.number(t[i][0], rk), r.nonnegative(t[i][1], rk));
        if (i > 0 && !(rows[i].first > rows[i - 1].first))
          r.fail(t[i], rk, "times must increase (the speed is continuous)");
      }
      spec.speed = core::PiecewiseLinear(std::move(rows));
    }
  }
  if (auto iso = n["iso8608"]) {
    r.mapping(iso, "road.iso8608", {"class", "seed", "n_min", "n_max", "length"}, {"class"});
    Iso8608 road;
    const std::string c = r.string(iso["class"], "road.iso8608.class");
    if (c.size() != 1 || c[0] < 'A' || c[0] > 'H')
      r.expected(iso["class"], "road.iso8608.class", "one of A, B, C, D, E, F, G, H");
    road.road_class = c[0];
    road.gd0 = iso8608_gd0(c[0]);
    if (iso["seed"]) {
      const double s = r.nonnegative(iso["seed"], "road.iso8608.seed");
      if (s != std::floor(s) || s > 9007199254740992.0)
        r.expected(iso["seed"], "road.iso8608.seed", "a non-negative integer");
      road.seed = static_cast<std::uint64_t>(s);
    }
    if (iso["n_min"]) road.n_min = r.positive(iso["n_min"], "road.iso8608.n_min");
    if (iso["n_max"]) road.n_max = r.positive(iso["n_max"], "road.iso8608.n_max");
    if (!(road.n_max > road.n_min))
      r.expected(iso["n_max"] ? iso["n_max"] : iso, "road.iso8608.n_max", "more than n_min");
    if (iso["length"]) {
      road.length = r.positive(iso["length"], "road.iso8608.length");
      if (road.length * road.n_min < 1)
        r.expected(iso["length"], "road.iso8608.length",
                   "at least 1/n_min (the longest wavelength of the band)");
    }
    spec.profile.iso.push_back(road);
    spec.iso_lines.push_back(iso.Mark().line + 1);
  }
  if (auto f = n["file"]) {
    const std::filesystem::path p = r.string(f, "road.file");
    const std::filesystem::path full = p.is_absolute() ? p : base_dir / p;
    if (!std::filesystem::exists(full))
      r.fail(f, "road.file",
             "the file '" + full.string() +
                 "' does not exist (paths are relative to the scenario file)");
    spec.profile.tables.push_back(read_road_csv(full));
  }
  if (auto ev = n["events"]) {
    if (!ev.IsSequence()) r.expected(ev, "road.events", "a list of events");
    for (std::size_t i = 0; i < ev.size(); ++i)
      spec.profile.events.push_back(read_event(r, ev[i], "road.events[" + std::to_string(i) + "]"));
  }
  if (auto w = n["wheels"]) {
    if (!w.IsMap()) r.expected(w, "road.wheels", "a mapping of road inputs to {x, y}");
    r.unique_keys(w, "road.wheels");
    for (const auto& kv : w) {
      const std::string k = "road.wheels." + kv.first.Scalar();
      r.mapping(kv.second, k, {"x", "y"}, {"x", "y"});
      spec.wheels.push_back({kv.first.Scalar(), r.number(kv.second["x"], k + ".x"),
                             r.number(kv.second["y"], k + ".y"), kv.first.Mark().line + 1});
    }
  }
}

void read_metrics_section(const Reader& r, const YAML::Node& n, MetricsSpec& spec) {
  r.mapping(n, "metrics", {"from"});
  spec.line = n.Mark().line + 1;
  if (n["from"]) spec.from = r.nonnegative(n["from"], "metrics.from");
}

}  // namespace vsim::scenarios
