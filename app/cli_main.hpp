// The one place that turns a parsed vsim command line into an exit status: used by the program
// and by every command module, so all commands report errors the same way.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

namespace vsim::app {

/// A step that has already reported its error on stderr (a command module) and only needs the
/// program to exit with `status`.
class ModuleFailed : public std::exception {
 public:
  explicit ModuleFailed(int status) : status_(status) {}
  int status() const { return status_; }
  const char* what() const noexcept override { return "command module failed"; }

 private:
  int status_;
};

/// Parses and runs; --help/--version exit 0, a usage error prints one line and returns 2,
/// any other error one line and 1.
inline int run_cli(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line; the exit code 2 says "usage error" as in most Unix tools.
    std::fprintf(stderr, "vsim: error: %s (see 'vsim --help')\n", e.what());
    return 2;
  } catch (const ModuleFailed& e) {
    return e.status();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vsim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

/// The program's description, the same in the program and its modules' --help.
inline const char* program_description() {
  return "vsim: multibody vehicle simulation with active-suspension controllers in the loop.\n"
         "Models are URDF files with vsim elements; scenarios are YAML files. See docs/.";
}

}  // namespace vsim::app
