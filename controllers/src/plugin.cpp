#include "vsim/controllers/plugin.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <system_error>

#include "vsim/controllers/vsim_controller.h"

namespace vsim::controllers {

namespace fs = std::filesystem;

// The open library and its exports. Shared by the instances made from it; dlclose() when the
// last one is gone.
struct Plugin::Library {
  void* handle = nullptr;
  vsim_controller_abi_version_fn abi_version = nullptr;
  vsim_controller_create_fn create = nullptr;
  vsim_controller_destroy_fn destroy = nullptr;
  vsim_controller_initial_states_fn initial_states = nullptr;
  vsim_controller_derivatives_fn derivatives = nullptr;
  vsim_controller_outputs_fn outputs = nullptr;
  vsim_controller_step_fn step = nullptr;
  ~Library() {
    if (handle) dlclose(handle);
  }
};

namespace {

// dlsym returns void*; converting it to a function pointer is what POSIX prescribes.
template <class Fn>
Fn symbol(void* handle, const char* name) {
  dlerror();
  void* p = dlsym(handle, name);
  Fn f;
  static_assert(sizeof(f) == sizeof(p));
  std::memcpy(&f, &p, sizeof(f));
  return f;
}

std::string prefix(const std::string& context, const fs::path& lib) {
  return (context.empty() ? "" : context + ": ") + "plug-in '" + lib.string() + "'";
}

std::vector<std::string> names(const char* const* given, int n, const char* stem) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i)
    out.push_back(given && given[i] && given[i][0] ? std::string(given[i])
                                                   : stem + std::to_string(i + 1));
  return out;
}

// A message buffer the plug-in writes into; always NUL-terminated when read.
struct Message {
  char buf[VSIM_CONTROLLER_MESSAGE_SIZE];  // not zeroed: called in the residual; data() terminates
                                           // it
  char* data() {
    buf[0] = '\0';
    return buf;
  }
  const char* text() {
    buf[sizeof(buf) - 1] = '\0';
    return buf;
  }
};

}  // namespace

void Plugin::fail(const std::string& what) const {
  throw PluginError(prefix(context_, library_) + ": " + what);
}

std::unique_ptr<Plugin> Plugin::load(const PluginRequest& rq) {
  std::unique_ptr<Plugin> p(new Plugin);
  p->library_ = rq.library;
  p->context_ = rq.context;
  std::error_code ec;
  if (!fs::exists(rq.library, ec))
    p->fail("no such file (expected a shared library implementing vsim_controller.h)");
  if (fs::is_directory(rq.library, ec)) p->fail("is a directory, expected a shared library");

  auto lib = std::make_shared<Library>();
  // An absolute path: dlopen must not search LD_LIBRARY_PATH for a relative one.
  const fs::path abs = fs::absolute(rq.library, ec);
  dlerror();
  lib->handle = dlopen(abs.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib->handle) {
    const char* err = dlerror();
    p->fail(std::string("cannot be loaded: ") + (err ? err : "unknown dlopen error"));
  }
  auto required = [&](auto& fn, const char* name) {
    using Fn = std::remove_reference_t<decltype(fn)>;
    fn = symbol<Fn>(lib->handle, name);
    if (!fn)
      p->fail(std::string("does not export the required function ") + name +
              " (declare it with VSIM_CONTROLLER_EXPORT and C linkage, see vsim_controller.h)");
  };
  auto optional = [&](auto& fn, const char* name) {
    using Fn = std::remove_reference_t<decltype(fn)>;
    fn = symbol<Fn>(lib->handle, name);
  };
  required(lib->abi_version, "vsim_controller_abi_version");
  const std::uint32_t abi = lib->abi_version();
  if (abi != VSIM_CONTROLLER_ABI_VERSION)
    p->fail("was built for ABI version " + std::to_string(abi) +
            " of vsim_controller.h, this vsim "
            "expects version " +
            std::to_string(VSIM_CONTROLLER_ABI_VERSION) +
            " (recompile it against this vsim's vsim_controller.h)");
  required(lib->create, "vsim_controller_create");
  required(lib->destroy, "vsim_controller_destroy");
  optional(lib->initial_states, "vsim_controller_initial_states");
  optional(lib->derivatives, "vsim_controller_derivatives");
  optional(lib->outputs, "vsim_controller_outputs");
  optional(lib->step, "vsim_controller_step");

  if (!(rq.rate >= 0.0) || !std::isfinite(rq.rate))
    p->fail("rate " + std::to_string(rq.rate) + " Hz: expected a positive, finite sample rate");

  // Parameters: the C view points into rq (alive during the call).
  std::vector<vsim_controller_parameter> cpar;
  for (const auto& par : rq.parameters)
    cpar.push_back({par.name.c_str(), par.value, par.text.c_str()});
  vsim_controller_info info{};
  info.sample_rate = rq.rate;
  void* instance = nullptr;
  Message msg;
  const int rc = lib->create(cpar.data(), static_cast<std::int32_t>(cpar.size()), &info, &instance,
                             msg.data(), sizeof(msg.buf));
  if (rc != VSIM_CONTROLLER_OK) {
    const std::string m = msg.text();
    p->fail("vsim_controller_create failed (code " + std::to_string(rc) + ")" +
            (m.empty() ? std::string() : ": " + m));
  }
  if (!instance) p->fail("vsim_controller_create returned success but no instance");
  p->lib_ = lib;
  p->instance_ = instance;  // from here on ~Plugin destroys it, also when a check below throws

  p->n_inputs_ = info.n_inputs;
  p->n_outputs_ = info.n_outputs;
  p->n_states_ = info.n_states;
  p->feedthrough_ = info.direct_feedthrough != 0;
  p->rate_ = info.sample_rate;
  if (info.n_inputs < 0 || info.n_outputs < 0 || info.n_states < 0)
    p->fail("vsim_controller_create reported negative sizes (" + std::to_string(info.n_inputs) +
            " inputs, " + std::to_string(info.n_outputs) + " outputs, " +
            std::to_string(info.n_states) + " states)");
  if (info.n_outputs == 0) p->fail("reports no outputs; expected at least one command");
  if (!(info.sample_rate >= 0.0) || !std::isfinite(info.sample_rate))
    p->fail("vsim_controller_create set the sample rate to " + std::to_string(info.sample_rate) +
            " Hz; expected 0 (continuous) or a positive, finite rate");
  if (rq.rate > 0.0 && info.sample_rate != rq.rate)
    p->fail("vsim_controller_create changed the sample rate from the block's rate " +
            std::to_string(rq.rate) + " Hz to " + std::to_string(info.sample_rate) + " Hz");
  if (rq.expected_inputs >= 0 && info.n_inputs != rq.expected_inputs)
    p->fail("has " + std::to_string(info.n_inputs) + " inputs, expected " +
            std::to_string(rq.expected_inputs) + " (the controller's measurements)");
  if (rq.expected_outputs >= 0 && info.n_outputs != rq.expected_outputs)
    p->fail("has " + std::to_string(info.n_outputs) + " outputs, expected " +
            std::to_string(rq.expected_outputs) + " (the controller's commands)");
  if (p->sampled()) {
    if (info.n_states != 0)
      p->fail("is sampled (" + std::to_string(info.sample_rate) + " Hz) but reports " +
              std::to_string(info.n_states) +
              " continuous states; expected 0 (a sampled "
              "plug-in keeps its discrete states in its instance)");
    if (!lib->step)
      p->fail("is sampled (" + std::to_string(info.sample_rate) +
              " Hz) but does not export "
              "vsim_controller_step");
    p->feedthrough_ = false;
  } else {
    if (!lib->outputs)
      p->fail(
          "is continuous (no sample rate) but does not export vsim_controller_outputs (or "
          "give the block a rate: for a sampled plug-in with vsim_controller_step)");
    if (info.n_states > 0 && !lib->derivatives)
      p->fail("has " + std::to_string(info.n_states) +
              " states but does not export "
              "vsim_controller_derivatives");
  }
  p->input_names_ = names(info.input_names, info.n_inputs, "y");
  p->output_names_ = names(info.output_names, info.n_outputs, "u");
  p->state_names_ = names(info.state_names, info.n_states, "x");
  return p;
}

Plugin::~Plugin() {
  if (instance_ && lib_) lib_->destroy(instance_);
}

void Plugin::check_call(int rc, const char* function, double t, const char* message) const {
  if (rc == VSIM_CONTROLLER_OK) return;
  std::ostringstream os;
  os << function << " failed at t = " << t << " s (code " << rc << ")";
  if (message && message[0]) os << ": " << message;
  fail(os.str());
}

void Plugin::check_finite(const char* function, const char* what,
                          const std::vector<std::string>& nm, const double* v, int n,
                          double t) const {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) {
      std::ostringstream os;
      os << function << " returned " << what << "[" << i << "] (" << nm[static_cast<size_t>(i)]
         << ") = " << v[i] << " at t = " << t << " s; expected a finite number";
      fail(os.str());
    }
}

void Plugin::initial_states(double t0, const double* y0, double* x0) const {
  for (int i = 0; i < n_states_; ++i) x0[i] = 0.0;
  if (n_states_ == 0 || !lib_->initial_states) return;
  Message msg;
  const int rc = lib_->initial_states(instance_, t0, y0, x0, msg.data(), sizeof(msg.buf));
  check_call(rc, "vsim_controller_initial_states", t0, msg.text());
  check_finite("vsim_controller_initial_states", "x0", state_names_, x0, n_states_, t0);
}

void Plugin::derivatives(double t, const double* x, const double* y, double* xdot) const {
  if (n_states_ == 0) return;
  Message msg;
  const int rc = lib_->derivatives(instance_, t, x, y, xdot, msg.data(), sizeof(msg.buf));
  check_call(rc, "vsim_controller_derivatives", t, msg.text());
  check_finite("vsim_controller_derivatives", "xdot", state_names_, xdot, n_states_, t);
}

void Plugin::outputs(double t, const double* x, const double* y, double* u) const {
  if (sampled()) fail("is sampled; outputs() called (internal error)");
  Message msg;
  const int rc = lib_->outputs(instance_, t, x, y, u, msg.data(), sizeof(msg.buf));
  check_call(rc, "vsim_controller_outputs", t, msg.text());
  check_finite("vsim_controller_outputs", "u", output_names_, u, n_outputs_, t);
}

void Plugin::step(double t, const double* y, double* u) {
  if (!sampled()) fail("is continuous; step() called (internal error)");
  Message msg;
  const int rc = lib_->step(instance_, t, y, u, msg.data(), sizeof(msg.buf));
  check_call(rc, "vsim_controller_step", t, msg.text());
  check_finite("vsim_controller_step", "u", output_names_, u, n_outputs_, t);
}

PluginController::PluginController(std::unique_ptr<Plugin> plugin)
    : plugin_(std::move(plugin)), held_(static_cast<std::size_t>(plugin_->num_outputs()), 0.0) {}

void PluginController::derivatives(double t, const double* x, const double* y, double* xdot) const {
  plugin_->derivatives(t, x, y, xdot);
}

void PluginController::outputs(double t, const double* x, const double* y, double* u) const {
  if (plugin_->sampled()) {
    std::copy(held_.begin(), held_.end(), u);  // zero-order hold
    return;
  }
  plugin_->outputs(t, x, y, u);
}

void PluginController::initial_states(double t0, const double* y0, double* x0) const {
  plugin_->initial_states(t0, y0, x0);
}

double PluginController::sample_period() const {
  return plugin_->sampled() ? 1.0 / plugin_->sample_rate() : 0.0;
}

void PluginController::sample(double t, const double* /*x*/, const double* y) {
  if (!plugin_->sampled()) return;
  // The new command replaces the held one only when the plug-in succeeded.
  std::vector<double> u(held_.size(), 0.0);
  plugin_->step(t, y, u.data());
  held_ = std::move(u);
}

std::unique_ptr<Controller> load_plugin(const PluginRequest& request) {
  return std::make_unique<PluginController>(Plugin::load(request));
}

std::unique_ptr<Controller> load_plugin(const fs::path& library,
                                        const ControllerParameters& parameters, double rate,
                                        const std::string& where) {
  PluginRequest rq;
  rq.library = library;
  rq.rate = rate;
  rq.context = where;
  for (const auto& [name, value] : parameters) {
    std::ostringstream os;
    os.precision(17);
    os << value;
    rq.parameters.push_back({name, value, os.str()});
  }
  return load_plugin(rq);
}

fs::path builtin_plugin_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  fs::path dir =
      ec || exe.empty() ? fs::path() : exe.parent_path().parent_path() / "lib" / "vsim" / "plugins";
  if (!dir.empty() && fs::is_directory(dir, ec)) return dir;
  // Linked into a shared object the program loaded (the Python module, build/python/vsim*.so):
  // the same place relative to that object.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&builtin_plugin_dir), &info) != 0 && info.dli_fname &&
      *info.dli_fname == '/') {
    const fs::path so = fs::path(info.dli_fname);
    if (so != exe) {
      const fs::path d = so.parent_path().parent_path() / "lib" / "vsim" / "plugins";
      if (fs::is_directory(d, ec)) return d;
    }
  }
  return dir;
}

fs::path resolve_plugin_library(const std::string& library, const fs::path& base_dir,
                                const std::string& context) {
  if (library.empty())
    throw PluginError((context.empty() ? "" : context + ": ") +
                      "empty 'library': expected the path of a shared library");
  if (library.find('/') != std::string::npos) {
    const fs::path p(library);
    return p.is_absolute() ? p : base_dir / p;
  }
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("VSIM_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = std::min(s.find(':', start), s.size());
      if (end > start) dirs.emplace_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  dirs.push_back(base_dir.empty() ? fs::path(".") : base_dir);
  if (auto d = builtin_plugin_dir(); !d.empty()) dirs.push_back(d);
  std::error_code ec;
  for (const auto& d : dirs)
    if (fs::is_regular_file(d / library, ec)) return d / library;
  std::string where;
  for (const auto& d : dirs) where += (where.empty() ? "" : ", ") + d.string();
  throw PluginError((context.empty() ? "" : context + ": ") + "plug-in '" + library +
                    "' not found; searched VSIM_PLUGIN_PATH and: " + where);
}

}  // namespace vsim::controllers
