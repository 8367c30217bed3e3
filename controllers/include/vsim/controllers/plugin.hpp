// Loading controller plug-ins: shared libraries implementing the C ABI of vsim_controller.h.
// A Plugin is one created instance of one library; every call into it is checked (return code,
// NaN/Inf in what it returns) and a failure throws PluginError naming the library.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "vsim/core/model.hpp"

namespace vsim::controllers {

/// A plug-in failed (missing file or symbol, ABI version, sizes, create(), a call, NaN).
/// what() starts with the context given to load() and names the library's path.
class PluginError : public core::Error {
 public:
  using core::Error::Error;
};

/// One `parameters:` entry of a plugin block: value is NaN when the entry is not a number.
struct PluginParameter {
  std::string name;
  double value = 0.0;
  std::string text;
};

struct PluginRequest {
  std::filesystem::path library;            ///< as resolved by resolve_plugin_library()
  std::vector<PluginParameter> parameters;  ///< file order
  double rate = 0.0;                        ///< the block's `rate:` in Hz; 0: not given
  int expected_inputs = -1;                 ///< -1: not checked
  int expected_outputs = -1;
  std::string context;  ///< e.g. "ctl.yaml:12: block 'K'", prefixes errors
};

class Plugin {
 public:
  /// Opens the library, checks the ABI version and the required symbols, creates an instance and
  /// checks its sizes against the request. Throws PluginError.
  static std::unique_ptr<Plugin> load(const PluginRequest& request);
  ~Plugin();
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;

  const std::filesystem::path& library() const { return library_; }
  int num_inputs() const { return n_inputs_; }
  int num_outputs() const { return n_outputs_; }
  int num_states() const { return n_states_; }
  bool sampled() const { return rate_ > 0.0; }
  double sample_rate() const { return rate_; }
  bool direct_feedthrough() const { return feedthrough_; }
  /// Names from the plug-in, or "y0", "u0", "x0", ... where it gave none.
  const std::vector<std::string>& input_names() const { return input_names_; }
  const std::vector<std::string>& output_names() const { return output_names_; }
  const std::vector<std::string>& state_names() const { return state_names_; }

  /// Continuous form. States at t0 (zero when the plug-in has no initial_states function).
  void initial_states(double t0, const double* y0, double* x0) const;
  void derivatives(double t, const double* x, const double* y, double* xdot) const;
  void outputs(double t, const double* x, const double* y, double* u) const;
  /// Sampled form: one call per sample instant, in increasing t.
  void step(double t, const double* y, double* u);

 private:
  struct Library;
  Plugin() = default;
  [[noreturn]] void fail(const std::string& what) const;
  void check_call(int rc, const char* function, double t, const char* message) const;
  void check_finite(const char* function, const char* what, const std::vector<std::string>& names,
                    const double* v, int n, double t) const;

  std::shared_ptr<Library> lib_;
  void* instance_ = nullptr;
  std::filesystem::path library_;
  std::string context_;
  int n_inputs_ = 0, n_outputs_ = 0, n_states_ = 0;
  bool feedthrough_ = false;
  double rate_ = 0.0;
  std::vector<std::string> input_names_, output_names_, state_names_;
};

/// Where a block's `library:` value points. A value containing '/' is a path, relative to
/// `base_dir` (the controller file's directory) unless absolute; it is returned as is (load()
/// reports it when missing). A bare file name is looked up in the directories of the environment
/// variable VSIM_PLUGIN_PATH (':'-separated), then in base_dir, then in vsim's own plug-in
/// directory (builtin_plugin_dir(), where the build puts the example plug-ins); when it is in
/// none of them, throws PluginError (prefixed by `context`) listing the places searched.
std::filesystem::path resolve_plugin_library(const std::string& library,
                                             const std::filesystem::path& base_dir,
                                             const std::string& context = "");

/// <directory of the running executable>/../lib/vsim/plugins; empty when unknown.
std::filesystem::path builtin_plugin_dir();

}  // namespace vsim::controllers
