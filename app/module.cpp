#include "module.hpp"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include "cli_main.hpp"
#include "module_abi.h"

namespace vsim::app {

namespace fs = std::filesystem;

namespace {

/// A loaded module exits with the program: it is never unloaded (its static objects may still
/// be referenced from atexit handlers of the libraries it brought in).
const vsim_module* load(const std::string& name) {
  const fs::path path = module_path(name);
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw std::runtime_error("cannot load the " + name + " module " + path.string() + ": " +
                             (why ? why : "unknown error") +
                             " (it is built with vsim; set VSIM_MODULE_DIR if it was moved)");
  }
  auto get = reinterpret_cast<const vsim_module* (*)()>(dlsym(handle, "vsim_module_get"));
  const vsim_module* m = get ? get() : nullptr;
  if (!m || m->abi_version != VSIM_MODULE_ABI_VERSION || !m->main)
    throw std::runtime_error("the " + name + " module " + path.string() +
                             " is not a vsim module of this version (rebuild vsim)");
  return m;
}

}  // namespace

fs::path module_path(const std::string& name) {
  const std::string file = "vsim-" + name + ".so";
  if (const char* dir = std::getenv("VSIM_MODULE_DIR"); dir && *dir) return fs::path(dir) / file;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path bin = ec ? fs::current_path() : exe.parent_path();
  return bin.parent_path() / "lib" / file;
}

int run_module_command(const std::string& name, int argc, char** argv) {
  const vsim_module* m = nullptr;
  try {
    m = load(name);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vsim: error: %s\n", e.what());
    return 1;
  }
  std::fflush(stdout);
  return m->main(argc, argv);
}

void module_scenario_outputs(const std::string& scenario_file,
                             const std::vector<fs::path>& run_dirs) {
  const vsim_module* m = load("render");
  if (!m->scenario_outputs)
    throw std::runtime_error("the render module " + module_path("render").string() +
                             " cannot write scenario outputs (rebuild vsim)");
  std::vector<std::string> dirs;
  for (const auto& d : run_dirs) dirs.push_back(d.string());
  std::vector<const char*> ptrs;
  for (const auto& d : dirs) ptrs.push_back(d.c_str());
  std::fflush(stdout);
  const int status =
      m->scenario_outputs(scenario_file.c_str(), static_cast<int>(ptrs.size()), ptrs.data());
  // The module printed its error; the caller only has to fail.
  if (status != 0) throw ModuleFailed(status);
}

}  // namespace vsim::app
