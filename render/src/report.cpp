#include "vsim/render/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "vsim/files/atomic_file.hpp"
#include "vsim/render/plot.hpp"
#include "vsim/render/run_dir.hpp"
#include "vsim/render/table.hpp"
#include "vsim/vehicles/vehicle.hpp"

namespace vsim::render {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    out += k[v >> 18], out += k[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v =
        (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += '=';
  }
  return out;
}

std::string html_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (const char c : s) switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      case '\'':
        o += "&#39;";
        break;
      default:
        o += c;
    }
  return o;
}

namespace {

std::string read_bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  if (!in) throw std::runtime_error(f.string() + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string num(const json& v) {
  if (v.is_number()) {
    const double x = v.get<double>();
    char b[32];
    std::snprintf(b, sizeof b, "%.5g", std::fabs(x) < 1e-300 ? 0.0 : x);
    return b;
  }
  if (v.is_string()) return html_escape(v.get<std::string>());
  if (v.is_null()) return "&ndash;";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return html_escape(v.dump());
}

std::string str(const json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

// A JSON object (the ride and road blocks) as nested tables.
void json_table(std::ostream& o, const json& v) {
  if (!v.is_object() && !v.is_array()) {
    o << num(v);
    return;
  }
  if (v.is_array()) {
    bool flat = true;
    for (const auto& e : v) flat = flat && !e.is_object() && !e.is_array();
    if (flat) {
      for (std::size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << num(v[i]);
      return;
    }
  }
  o << "<table class=\"kv\">";
  for (const auto& [k, e] : v.items()) {
    o << "<tr><th>" << html_escape(k) << "</th><td>";
    json_table(o, e);
    o << "</td></tr>";
  }
  o << "</table>";
}

const char* kStyle = R"(
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;margin:24px auto;max-width:1320px;
color:#1d2125;background:#fafbfc;line-height:1.4}
h1{font-size:22px;margin-bottom:4px}h2{font-size:18px;border-bottom:1px solid #d0d4d9;
padding-bottom:3px;margin-top:28px}p.sub{color:#555;margin-top:0}
table{border-collapse:collapse;font-size:13px;margin:6px 0}
th,td{border:1px solid #d0d4d9;padding:3px 8px;text-align:right;vertical-align:top}
th{background:#eef1f4}td.l,th.l{text-align:left}
table.kv th{text-align:left}table.kv td{text-align:left}
img.plot{max-width:100%;border:1px solid #d0d4d9;background:#fff;display:block;margin:8px 0}
video{max-width:100%;background:#000;display:block}
pre{background:#f1f3f5;border:1px solid #d0d4d9;padding:10px;overflow:auto;font-size:12px}
.note{color:#8a5a00}
)";

// Sets data-report-check on <html> once the page has loaded: how many images decoded and
// whether the video element is there (the Chromium test reads it from the DOM).
const char* kCheck = R"(<script>
window.addEventListener('load',function(){var im=document.images,ok=0;
for(var i=0;i<im.length;i++)if(im[i].complete&&im[i].naturalWidth>0)ok++;
document.documentElement.setAttribute('data-report-check','images '+ok+'/'+im.length+
' video '+document.getElementsByTagName('video').length);});
</script>)";

}  // namespace

ReportResult write_report(const ReportOptions& opt) {
  ReportResult res;
  std::vector<RunSummary> runs;
  runs.push_back(read_run_summary(opt.run_dir));
  for (const auto& d : compare_runs(opt.run_dir)) runs.push_back(read_run_summary(d));
  res.file = opt.output.empty() ? opt.run_dir / "report.html" : opt.output;
  for (const auto& r : runs) res.runs.push_back(r.label);
  const json& main = runs.front().json;

  std::ostringstream o;
  const std::string title =
      str(main, "scenario").empty() ? runs.front().label : str(main, "scenario");
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>vsim report: "
    << html_escape(title) << "</title>\n<style>" << kStyle << "</style>\n"
    << kCheck << "\n</head><body>\n<h1>" << html_escape(title) << "</h1>\n<p class=\"sub\">"
    << html_escape(str(main, "model")) << " (" << html_escape(str(main, "model_file")) << "), vsim "
    << html_escape(str(main, "vsim_version")) << "; written by <code>vsim report "
    << html_escape(opt.run_dir.string()) << "</code></p>\n";

  // Runs.
  o << "<h2>Runs</h2>\n<table><tr><th class=\"l\">label</th><th class=\"l\">directory</th>"
       "<th class=\"l\">controller</th><th>duration [s]</th><th>rows</th><th>steps</th>"
       "<th>wall time [s]</th><th>real-time factor</th><th class=\"l\">status</th></tr>\n";
  for (const auto& r : runs) {
    const json& j = r.json;
    const json steps =
        j.contains("solver") && j["solver"].is_object() && j["solver"].contains("steps")
            ? j["solver"]["steps"]
            : json();
    o << "<tr><td class=\"l\">" << html_escape(r.label) << "</td><td class=\"l\">"
      << html_escape(r.dir.string()) << "</td><td class=\"l\">"
      << (str(j, "controller").empty() ? "none (passive)" : html_escape(str(j, "controller")))
      << "</td><td>" << num(j.value("duration", json())) << "</td><td>"
      << num(j.value("rows", json())) << "</td><td>" << num(steps) << "</td><td>"
      << num(j.value("wall_time_s", json())) << "</td><td>"
      << num(j.value("real_time_factor", json())) << "</td><td class=\"l\">"
      << num(j.value("status", json())) << "</td></tr>\n";
  }
  o << "</table>\n";

  // Summary table: the main run's signals, each run's figures side by side.
  std::vector<std::string> signals;
  if (main.contains("signals") && main["signals"].is_object())
    for (const auto& it : main["signals"].items()) signals.push_back(it.key());
  bool weighted = false;
  for (const auto& r : runs)
    if (r.json.contains("signals") && r.json["signals"].is_object())
      for (const auto& e : r.json["signals"])
        weighted = weighted || (e.is_object() && e.contains("rms_wk"));
  std::vector<std::string> cols = {"min", "max", "final", "rms"};
  if (weighted) cols.insert(cols.end(), {"rms_wk", "vdv"});
  o << "<h2>Summary</h2>\n<table><tr><th class=\"l\" rowspan=\"2\">signal</th>"
       "<th class=\"l\" rowspan=\"2\">unit</th>";
  for (const auto& r : runs)
    o << "<th colspan=\"" << cols.size() << "\">" << html_escape(r.label) << "</th>";
  o << "</tr>\n<tr>";
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (const auto& c : cols) o << "<th>" << c << "</th>";
  o << "</tr>\n";
  for (const auto& s : signals) {
    const auto u = runs.front().units.find(s);
    o << "<tr><td class=\"l\">" << html_escape(s) << "</td><td class=\"l\">"
      << (u == runs.front().units.end() ? "" : html_escape(u->second)) << "</td>";
    for (const auto& r : runs) {
      const json* e = nullptr;
      if (r.json.contains("signals") && r.json["signals"].contains(s)) e = &r.json["signals"][s];
      for (const auto& c : cols)
        o << "<td>" << (e && e->contains(c) ? num((*e)[c]) : std::string("&ndash;")) << "</td>";
    }
    o << "</tr>\n";
  }
  o << "</table>\n";
  if (main.contains("metrics") && main["metrics"].is_object() && main["metrics"].contains("from"))
    o << "<p>RMS figures over t &ge; " << num(main["metrics"]["from"])
      << " s; rms_wk: ISO 2631-1 Wk (vertical) or We (rotational) weighting.</p>\n";

  // Ride figures (the ride issue's ride and road blocks), per run.
  bool any_ride = false;
  for (const auto& r : runs) any_ride = any_ride || r.json.contains("ride");
  if (any_ride) {
    o << "<h2>Ride</h2>\n<table><tr>";
    for (const auto& r : runs) o << "<th class=\"l\">" << html_escape(r.label) << "</th>";
    o << "</tr><tr>";
    for (const auto& r : runs) {
      o << "<td class=\"l\">";
      if (r.json.contains("road")) {
        o << "<b>road</b>";
        json_table(o, r.json["road"]);
      }
      if (r.json.contains("ride")) {
        o << "<b>ride</b>";
        json_table(o, r.json["ride"]);
      }
      o << "</td>";
    }
    o << "</tr></table>\n";
  }

  // Plots: the run's PNG files (the scenario's plots:), else one drawn here.
  std::vector<fs::path> pngs;
  for (const auto& e : fs::directory_iterator(opt.run_dir))
    if (e.is_regular_file() && e.path().extension() == ".png") pngs.push_back(e.path());
  std::sort(pngs.begin(), pngs.end());
  fs::path made;
  if (pngs.empty() && !signals.empty()) {
    PlotOptions po;
    const auto tmp = fs::temp_directory_path() / ("vsim_report_" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    made = tmp / "signals.png";
    po.file = made;
    for (std::size_t i = 0; i < signals.size() && i < 6; ++i) po.signals.push_back(signals[i]);
    po.units = runs.front().units;
    po.title = title;
    std::vector<PlotRun> pr;
    for (const auto& r : runs) pr.push_back({r.dir / "timeseries.csv", r.label});
    try {
      write_plot(pr, po);
    } catch (...) {
      fs::remove_all(tmp);
      throw;
    }
    pngs.push_back(made);
    res.plots_made = true;
  }
  o << "<h2>Plots</h2>\n";
  if (res.plots_made)
    o << "<p>The scenario asks for no plots; the first " << std::min<std::size_t>(6, signals.size())
      << " recorded signals, all runs overlaid (first solid, second dashed):</p>\n";
  for (const auto& p : pngs) {
    o << "<img class=\"plot\" alt=\"" << html_escape(p.filename().string())
      << "\" src=\"data:image/png;base64," << base64(read_bytes(p)) << "\">\n";
    res.images.push_back(p);
  }
  if (!made.empty()) fs::remove_all(made.parent_path());

  // The video.
  o << "<h2>Video</h2>\n";
  std::vector<fs::path> mp4s;
  for (const auto& e : fs::directory_iterator(opt.run_dir))
    if (e.is_regular_file() && e.path().extension() == ".mp4") mp4s.push_back(e.path());
  std::sort(mp4s.begin(), mp4s.end());
  if (mp4s.empty()) {
    o << "<p class=\"note\">No video in " << html_escape(opt.run_dir.string())
      << " (the scenario has no <code>render:</code> section); <code>vsim render "
      << html_escape(opt.run_dir.string()) << "</code> makes one.</p>\n";
  } else {
    res.video = mp4s.front();
    o << "<p>" << html_escape(res.video.filename().string())
      << (runs.size() > 1 ? " (runs side by side, in the order above)" : "") << "</p>\n"
      << "<video controls loop muted playsinline preload=\"auto\" src=\"data:video/mp4;base64,"
      << base64(read_bytes(res.video)) << "\"></video>\n";
  }

  // Parameters: the recorded values, with units and documentation from the model file.
  o << "<h2>Model parameters</h2>\n";
  const std::string model_file = str(main, "model_file");
  std::vector<vehicles::Parameter> meta;
  std::string meta_note;
  try {
    if (model_file.empty() || !fs::exists(model_file)) throw std::runtime_error("not found");
    vehicles::LoadOptions lo;
    if (!str(main, "parameter_set").empty()) lo.parameter_set = str(main, "parameter_set");
    meta = vehicles::load_vehicle(model_file, lo).parameters;
  } catch (const std::exception& e) {
    meta_note = "units and descriptions unavailable: model file '" + model_file + "': " + e.what();
  }
  if (!meta_note.empty()) o << "<p class=\"note\">" << html_escape(meta_note) << "</p>\n";
  o << "<table><tr><th class=\"l\">parameter</th>";
  for (const auto& r : runs) o << "<th>" << html_escape(r.label) << "</th>";
  o << "<th class=\"l\">unit</th><th class=\"l\">description</th></tr>\n";
  if (main.contains("parameters") && main["parameters"].is_object())
    for (const auto& [name, v] : main["parameters"].items()) {
      o << "<tr><td class=\"l\">" << html_escape(name) << "</td>";
      for (const auto& r : runs) {
        const json& ps = r.json.contains("parameters") ? r.json["parameters"] : json();
        const bool differs = ps.is_object() && ps.contains(name) && ps[name] != v;
        o << "<td" << (differs ? " style=\"font-weight:bold\"" : "") << ">"
          << (ps.is_object() && ps.contains(name) ? num(ps[name]) : std::string("&ndash;"))
          << "</td>";
      }
      // (A lambda may not capture a structured binding before clang 16.)
      const std::string& key = name;
      const auto m = std::find_if(meta.begin(), meta.end(),
                                  [&](const vehicles::Parameter& p) { return p.name == key; });
      o << "<td class=\"l\">" << (m == meta.end() ? "" : html_escape(m->unit))
        << "</td><td class=\"l\">" << (m == meta.end() ? "" : html_escape(m->doc))
        << "</td></tr>\n";
    }
  o << "</table>\n";

  // The scenario text.
  const std::string scen = str(main, "scenario_file");
  o << "<h2>Scenario</h2>\n";
  if (!scen.empty() && fs::is_regular_file(scen))
    o << "<p><code>" << html_escape(scen) << "</code></p>\n<pre>" << html_escape(read_bytes(scen))
      << "</pre>\n";
  else
    o << "<p class=\"note\">The scenario file '" << html_escape(scen)
      << "' is not found (it is relative to the directory vsim run was started in).</p>\n";
  o << "</body></html>\n";

  if (res.file.has_parent_path()) fs::create_directories(res.file.parent_path());
  files::AtomicFile::write(res.file, o.str());
  return res;
}

}  // namespace vsim::render
