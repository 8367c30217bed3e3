// Loading controller plug-ins: shared libraries implementing the C ABI of vsim_controller.h.
// A Plugin is one created instance of one library; every call into it is checked (return code,
// NaN/Inf in what it returns) and a failure throws PluginError naming the library.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "vsim/controllers/controller.hpp"

namespace vsim::controllers {

/// A plug-in failed (missing file or symbol, ABI version, sizes, create(), a call, NaN).
/// what() starts with the context given to load() and names the library's path.
class PluginError : public ControllerError {
 public:
  using ControllerError::ControllerError;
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
  /// Names from the plug-in, or "y1", "u1", "x1", ... where it gave none.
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

/// The controller of a plugin block: a Plugin behind the Controller interface. Continuous form:
/// derivatives()/outputs() call the plug-in. Sampled form: sample_period() = 1/rate, sample()
/// calls the plug-in's step() and outputs() returns the held command (zero before the first
/// sample). Throws PluginError (from load(), or from any call that fails or returns NaN/Inf).
class PluginController final : public Controller {
 public:
  explicit PluginController(std::unique_ptr<Plugin> plugin);
  const Plugin& plugin() const { return *plugin_; }

  int num_inputs() const override { return plugin_->num_inputs(); }
  int num_outputs() const override { return plugin_->num_outputs(); }
  int num_states() const override { return plugin_->num_states(); }
  bool direct_feedthrough() const override { return plugin_->direct_feedthrough(); }
  std::vector<std::string> state_names() const override { return plugin_->state_names(); }
  void derivatives(double t, const double* x, const double* y, double* xdot) const override;
  void outputs(double t, const double* x, const double* y, double* u) const override;
  void initial_states(double t0, const double* y0, double* x0) const override;
  double sample_period() const override;
  void sample(double t, const double* x, const double* y) override;

 private:
  std::unique_ptr<Plugin> plugin_;
  std::vector<double> held_;
};

/// Plugin::load() wrapped as a Controller.
std::unique_ptr<Controller> load_plugin(const PluginRequest& request);

/// For the controller-file reader, block {plugin: {library: PATH, parameters: {...}, rate: HZ}}:
/// `library` already resolved (resolve_plugin_library), `rate` > 0 (Hz) for a sampled plug-in,
/// 0 for none given; `where` ("FILE:LINE: block 'NAME'") prefixes every error. The parameters
/// reach the plug-in with their numbers (text: the number printed with 17 digits).
std::unique_ptr<Controller> load_plugin(const std::filesystem::path& library,
                                        const ControllerParameters& parameters, double rate,
                                        const std::string& where);

/// Where a block's `library:` value points. A value containing '/' is a path, relative to
/// `base_dir` (the controller file's directory) unless absolute; it is returned as is (load()
/// reports it when missing). A bare file name is looked up in the directories of the environment
/// variable VSIM_PLUGIN_PATH (':'-separated), then in base_dir, then in vsim's own plug-in
/// directory (builtin_plugin_dir(), where the build puts the example plug-ins); when it is in
/// none of them, throws PluginError (prefixed by `context`) listing the places searched.
std::filesystem::path resolve_plugin_library(const std::string& library,
                                             const std::filesystem::path& base_dir,
                                             const std::string& context = "");

/// <directory of the running executable>/../lib/vsim/plugins; when that is not a directory, the
/// same relative to the shared object vsim is linked into (the Python module); empty when
/// unknown.
std::filesystem::path builtin_plugin_dir();

}  // namespace vsim::controllers
