#include "vsim/scenarios/run_outputs.hpp"

#include <algorithm>
#include <stdexcept>
#include <system_error>

#include "vsim/files/cleanup.hpp"
#include "vsim/files/text.hpp"

namespace vsim::scenarios {

namespace fs = std::filesystem;

std::vector<fs::path> run_with_compare(const Scenario& sc, const RunOptions& ro,
                                       std::vector<RunResult>* results) {
  std::vector<fs::path> dirs;
  // --params replaces the parameter set, so the file's label would mislabel the run.
  Scenario main = sc;
  if (!ro.parameter_set.empty()) main.label = ro.parameter_set;
  const auto r = run_scenario(main, ro);
  dirs.push_back(r.out_dir);
  if (results) results->push_back(r);
  if (sc.compare.present) {
    Scenario c = sc;
    c.label = sc.compare.label;
    if (!sc.compare.parameter_set.empty()) {
      c.parameter_set = sc.compare.parameter_set;
      c.parameter_set_origin = sc.compare.parameter_set_origin;
    } else if (!ro.parameter_set.empty()) {
      c.parameter_set = ro.parameter_set;
      c.parameter_set_origin = "--params " + ro.parameter_set;
    }
    c.parameters.insert(c.parameters.end(), sc.compare.parameters.begin(),
                        sc.compare.parameters.end());
    c.parameter_lines.insert(c.parameter_lines.end(), sc.compare.parameter_lines.begin(),
                             sc.compare.parameter_lines.end());
    if (sc.compare.controller_set) c.controller = sc.compare.controller;
    RunOptions cro = ro;
    cro.parameter_set.clear();
    if (sc.compare.controller_set) cro.controller.reset();  // the compare's own controller
    cro.out_dir = r.out_dir / sc.compare.label;
    RunResult rc;
    try {
      rc = run_scenario(c, cro);
    } catch (...) {
      // The command failed as a whole: the main run's files must not stay behind as if it had
      // succeeded (e.g. a controller plug-in failing only in the compare run).
      std::error_code ec;
      for (const auto& f : {r.timeseries, r.states, r.summary}) fs::remove(f, ec);
      throw;
    }
    dirs.push_back(rc.out_dir);
    if (results) results->push_back(rc);
  }
  return dirs;
}

namespace {

const char* const kRunFiles[] = {"timeseries.csv", "states.csv", "summary.json"};

}  // namespace

void RunOutputs::add(const fs::path& rel, bool directory, const std::string& where) {
  const std::string shown = files::escape_text(rel.string(), 80);
  const fs::path p = (dir_ / rel).lexically_normal();
  const std::string name = p.filename().string();
  if (rel.empty() || name.empty() || name == "." || name == ".." ||
      rel.filename().string() == "." || rel.filename().string() == "..")
    throw std::runtime_error(where + ": '" + shown + "' is not a file name (expected e.g. " +
                             (directory ? "frames" : "pitch.png") + ")");
  if (const std::string inside = p.lexically_relative(dir_).string();
      inside.empty() || inside == "." || inside.starts_with(".."))
    throw std::runtime_error(where + ": '" + shown + "' is outside the run directory " +
                             dir_.string());
  for (const auto& t : targets_) {
    const auto rt = t.path.lexically_relative(dir_).string();
    if (t.path == p)
      throw std::runtime_error(where + ": '" + shown + "' would overwrite " + rt + ", " +
                               (t.directory ? "a directory" : "a file") + " the run also writes");
    // One inside the other: a plot inside the frames directory, frames named like a plot.
    const auto rel_to = p.lexically_relative(t.path).string();
    if ((t.directory && !rel_to.starts_with("..")) ||
        (directory && !t.path.lexically_relative(p).string().starts_with("..")))
      throw std::runtime_error(where + ": '" + shown + "' and " + rt +
                               ", which the run also writes, would be inside each other");
  }
  std::error_code ec;
  const auto st = fs::symlink_status(p, ec);
  if (fs::exists(st)) {
    if (directory && !fs::is_directory(st))
      throw std::runtime_error(where + ": '" + shown + "' exists and is not a directory (" +
                               p.string() + ")");
    if (!directory && !fs::is_regular_file(st))
      throw std::runtime_error(where + ": '" + shown + "' exists and is not a plain file (" +
                               p.string() + ")");
  }
  Target t;
  t.path = p;
  t.directory = directory;
  t.backup = p.parent_path() / ("." + name + ".vsim-previous");
  targets_.push_back(std::move(t));
}

RunOutputs::RunOutputs(const Scenario& sc, const fs::path& out_dir)
    : dir_(out_dir.lexically_normal()) {
  if (!dir_.has_filename() && dir_.has_parent_path()) dir_ = dir_.parent_path();  // "out/"
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    throw std::runtime_error(dir_.string() +
                             ": the output directory exists and is not a directory");
  const std::string file = sc.file.string();
  for (const char* f : kRunFiles) add(f, false, "run");
  if (sc.compare.present)
    for (const char* f : kRunFiles) add(fs::path(sc.compare.label) / f, false, "compare");
  for (std::size_t i = 0; i < sc.plots.size(); ++i) {
    const auto& p = sc.plots[i];
    const std::string at =
        file + ":" + std::to_string(p.line) + ": key 'plots[" + std::to_string(i) + "].file'";
    add(p.file, false, at);
    // A PSD plot's data: FILE.csv beside it in each run's directory.
    if (p.kind == PlotSpec::Kind::Psd) {
      add(p.file + ".csv", false, at);
      if (sc.compare.present) add(fs::path(sc.compare.label) / (p.file + ".csv"), false, at);
    }
  }
  if (sc.render.present) {
    const std::string at = file + ":" + std::to_string(sc.render.line) + ": key 'render.";
    add(sc.render.video, false, at + "video'");
    if (!sc.render.frames.empty()) add(sc.render.frames, true, at + "frames'");
  }
}

void RunOutputs::begin() {
  begun_ = true;
  files::Cleanup::install_signal_handlers();
  // Directories the run will create, outermost first, removed again on failure (if empty).
  std::vector<fs::path> dirs = {dir_};
  for (const auto& t : targets_)
    for (fs::path d = t.path.parent_path(); d != dir_ && !d.empty(); d = d.parent_path())
      dirs.push_back(d);
  // Outer before inner: undone in reverse, inner first.
  std::stable_sort(dirs.begin(), dirs.end(), [](const fs::path& a, const fs::path& b) {
    return a.string().size() < b.string().size();
  });
  for (const auto& d : dirs) {
    std::error_code ec;
    if (fs::exists(d, ec) ||
        std::find(created_dirs_.begin(), created_dirs_.end(), d) != created_dirs_.end())
      continue;
    created_dirs_.push_back(d);
    dir_tickets_.push_back(files::Cleanup::remove_dir_on_signal(d));
  }
  for (auto& t : targets_) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(t.path, ec))) {
      fs::remove_all(t.backup, ec);
      fs::rename(t.path, t.backup, ec);
      if (ec)
        throw std::runtime_error(t.path.string() + ": cannot move the earlier output aside (" +
                                 ec.message() + ")");
      t.had_backup = true;
      if (!t.directory) t.ticket = files::Cleanup::restore_on_signal(t.path, t.backup);
    } else if (!t.directory) {
      t.ticket = files::Cleanup::remove_on_signal(t.path);
    }
  }
}

void RunOutputs::commit() {
  committed_ = true;
  std::error_code ec;
  for (auto& t : targets_) {
    files::Cleanup::forget(t.ticket);
    if (t.had_backup) fs::remove_all(t.backup, ec);
  }
  for (int k : dir_tickets_) files::Cleanup::forget(k);
}

RunOutputs::~RunOutputs() {
  if (!begun_ || committed_) return;
  std::error_code ec;
  for (auto it = targets_.rbegin(); it != targets_.rend(); ++it) {
    fs::remove_all(it->path, ec);
    if (it->had_backup) fs::rename(it->backup, it->path, ec);
    files::Cleanup::forget(it->ticket);
  }
  for (auto it = created_dirs_.rbegin(); it != created_dirs_.rend(); ++it)
    if (fs::is_empty(*it, ec)) fs::remove(*it, ec);
  for (int k : dir_tickets_) files::Cleanup::forget(k);
}

}  // namespace vsim::scenarios
