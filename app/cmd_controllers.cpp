// vsim controllers: the controllers compiled into vsim (ControllerRegistry) and the plug-ins
// vsim can find; --plugin LIB loads one and describes it (docs/plugins.md).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <set>

#include "commands.hpp"
#include "vsim/controllers/controller.hpp"
#include "vsim/controllers/plugin.hpp"

namespace vsim::app {
namespace {

namespace fs = std::filesystem;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "-" : s;
}

}  // namespace

void add_controllers_command(CLI::App& app) {
  struct Options {
    std::string plugin;
    std::vector<std::string> params;
    double rate = 0.0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "controllers",
      "List the controllers compiled into vsim (registered C++ classes) and the plug-ins in the "
      "plug-in search path; with --plugin, load one plug-in and describe it");
  cmd->add_option("--plugin", opt->plugin,
                  "a controller plug-in: a path, or a bare file name searched in "
                  "VSIM_PLUGIN_PATH, the current folder and vsim's plug-in folder");
  cmd->add_option("--param", opt->params,
                  "a parameter for the plug-in's create(): name=value (repeatable)");
  cmd->add_option("--rate", opt->rate, "sample rate in Hz passed to the plug-in (0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([opt]() {
    if (!opt->plugin.empty()) {
      controllers::PluginRequest rq;
      rq.library = controllers::resolve_plugin_library(opt->plugin, fs::current_path(), "--plugin");
      rq.rate = opt->rate;
      rq.context = "--plugin";
      for (const auto& p : opt->params) {
        const auto [name, value] = vehicles::parse_assignment(p, "--param");
        double v = std::numeric_limits<double>::quiet_NaN();
        try {
          std::size_t used = 0;
          v = std::stod(value, &used);
          if (used != value.size()) v = std::numeric_limits<double>::quiet_NaN();
        } catch (const std::exception&) {
        }
        rq.parameters.push_back({name, v, value});
      }
      const auto p = controllers::Plugin::load(rq);
      std::printf("plug-in   %s\n", p->library().string().c_str());
      if (p->sampled())
        std::printf("form      sampled, %g Hz (zero-order hold)\n", p->sample_rate());
      else
        std::printf("form      continuous, %d states, %s\n", p->num_states(),
                    p->direct_feedthrough() ? "direct feedthrough" : "no direct feedthrough");
      std::printf("inputs    %d: %s\n", p->num_inputs(), join(p->input_names()).c_str());
      std::printf("outputs   %d: %s\n", p->num_outputs(), join(p->output_names()).c_str());
      if (!p->sampled())
        std::printf("states    %d: %s\n", p->num_states(), join(p->state_names()).c_str());
      return;
    }
    const auto names = controllers::ControllerRegistry::instance().names();
    std::printf("registered controllers (block {registered: {name: ...}}): %s\n",
                names.empty() ? "none" : join(names).c_str());
    std::printf("plug-in search path for bare library names (block {plugin: {library: ...}}):\n");
    std::vector<fs::path> dirs;
    if (const char* env = std::getenv("VSIM_PLUGIN_PATH")) {
      std::string s = env;
      for (std::size_t a = 0; a <= s.size();) {
        const std::size_t b = std::min(s.find(':', a), s.size());
        if (b > a) dirs.emplace_back(s.substr(a, b - a));
        a = b + 1;
      }
    }
    std::printf("  VSIM_PLUGIN_PATH: %s\n",
                std::getenv("VSIM_PLUGIN_PATH") ? std::getenv("VSIM_PLUGIN_PATH") : "(not set)");
    std::printf("  the controller file's folder\n");
    const fs::path builtin = controllers::builtin_plugin_dir();
    std::printf("  vsim's plug-in folder: %s\n", builtin.string().c_str());
    dirs.push_back(builtin);
    std::set<std::string> seen;
    std::printf("plug-ins found there:\n");
    bool any = false;
    for (const auto& d : dirs) {
      std::error_code ec;
      if (!fs::is_directory(d, ec)) continue;
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(d, ec))
        if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files)
        if (seen.insert(f.filename().string()).second) {
          std::printf("  %s\n", f.string().c_str());
          any = true;
        }
    }
    if (!any) std::printf("  none\n");
  });
}

}  // namespace vsim::app
