#include "vsim/render/run_dir.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace vsim::render {

namespace fs = std::filesystem;

RunSummary read_run_summary(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw std::runtime_error(dir.string() +
                             ": expected a run directory written by vsim run "
                             "(with summary.json, timeseries.csv and states.csv)");
  const fs::path f = dir / "summary.json";
  std::ifstream in(f);
  if (!in)
    throw std::runtime_error(f.string() + ": cannot open (expected the summary.json of a run)");
  RunSummary s;
  s.dir = dir;
  try {
    s.json = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(f.string() + ": malformed JSON: " + e.what());
  }
  if (!s.json.is_object()) throw std::runtime_error(f.string() + ": expected a JSON object");
  const auto& j = s.json;
  if (j.contains("signals") && j["signals"].is_object())
    for (const auto& [name, e] : j["signals"].items())
      if (e.is_object() && e.contains("unit") && e["unit"].is_string()) s.units[name] = e["unit"];
  if (j.contains("label") && j["label"].is_string()) {
    s.label = j["label"];
  } else {
    const fs::path d = dir.has_filename() ? dir : dir.parent_path();
    s.label = d.filename().string();
  }
  return s;
}

std::vector<fs::path> compare_runs(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && fs::is_regular_file(e.path() / "summary.json")) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace vsim::render
