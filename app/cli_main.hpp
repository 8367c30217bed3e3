// The one place that turns a parsed vsim command line into an exit status: used by the program
// and by every command module, so all commands report errors the same way.
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "vsim/files/cleanup.hpp"
#include "vsim/files/text.hpp"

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

/// Levenshtein distance, for "did you mean".
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// True for a command-line token that names an option: "--name" or "-x" with a letter, not "-"
/// (standard input/output) nor a value that begins with a minus sign ("-0.1", "-0.1:0.1:0.05").
inline bool looks_like_option(const char* token) {
  if (token[0] != '-') return false;
  if (token[1] == '-') return token[2] != '\0';
  return std::isalpha(static_cast<unsigned char>(token[1])) != 0;
}

/// CLI11 gives an option that takes a value the next token whatever it is, so `vsim run s.yaml
/// --out --help` would write the run into a directory named "--help". Refuses a value that is
/// itself an option (usage error, status 2); `--out=--x` or `--out ./--x` say it is meant.
inline int check_option_values(CLI::App& app, int argc, char** argv) {
  CLI::App* cmd = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string token = argv[i];
    if (token == "--") break;
    if (!looks_like_option(argv[i])) {
      const auto subs =
          cmd->get_subcommands([&](const CLI::App* c) { return c->check_name(token); });
      if (!subs.empty()) cmd = subs.front();
      continue;
    }
    if (token.find('=') != std::string::npos || i + 1 >= argc) continue;
    const CLI::Option* opt = cmd->get_option_no_throw(token);
    if (opt == nullptr || opt->get_items_expected_min() <= 0) continue;
    if (!looks_like_option(argv[i + 1])) {
      ++i;  // the value
      continue;
    }
    const std::string name = cmd == &app ? std::string("vsim") : "vsim " + cmd->get_name();
    const std::string value = files::escape_text(argv[i + 1], 80);
    std::fprintf(stderr,
                 "vsim: error: %s: option '%s' expects a value, not the option '%s' (a value "
                 "that begins with '-' is written %s=%s) (see '%s --help')\n",
                 name.c_str(), token.c_str(), value.c_str(), token.c_str(), value.c_str(),
                 name.c_str());
    return 2;
  }
  return 0;
}

/// Parses and runs; --help/--version exit 0, a usage error prints one line and returns 2,
/// any other error one line and 1.
inline int run_cli(CLI::App& app, int argc, char** argv) {
  files::Cleanup::install_signal_handlers();
  if (argc > 1 && argv[1][0] != '-' &&
      !app.get_subcommands([&](const CLI::App* c) { return c->check_name(argv[1]); }).size()) {
    // CLI11 would say "A subcommand is required": name the command and the nearest one.
    std::string best;
    std::size_t best_d = std::string::npos;
    for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; })) {
      const std::size_t d = edit_distance(argv[1], c->get_name());
      if (d < best_d) best_d = d, best = c->get_name();
    }
    std::fprintf(stderr, "vsim: error: unknown command '%s'%s (see 'vsim --help')\n",
                 files::escape_text(argv[1], 80).c_str(),
                 best.empty() ? "" : ("; did you mean '" + best + "'?").c_str());
    return 2;
  }
  if (const int status = check_option_values(app, argc, argv)) return status;
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ExtrasError& e) {
    // An unknown option: name it and the nearest option of the command.
    const std::vector<CLI::App*> selected = app.get_subcommands();
    const CLI::App* cmd = selected.empty() ? &app : selected.front();
    for (const std::string& arg : cmd->remaining()) {
      if (arg.size() < 2 || arg[0] != '-') continue;
      const std::string given = arg.substr(0, arg.find('='));
      std::string best;
      std::size_t best_d = std::string::npos;
      for (const CLI::Option* o : cmd->get_options()) {
        std::vector<std::string> names;
        for (const auto& l : o->get_lnames()) names.push_back("--" + l);
        for (const auto& n : o->get_snames()) names.push_back("-" + n);
        for (const auto& n : names)
          if (const std::size_t d = edit_distance(given, n); d < best_d) best_d = d, best = n;
      }
      const std::string name = cmd == &app ? std::string("vsim") : "vsim " + cmd->get_name();
      std::fprintf(stderr, "vsim: error: %s: unknown option '%s'%s (see '%s --help')\n",
                   name.c_str(), files::escape_text(given, 80).c_str(),
                   best.empty() ? "" : ("; did you mean '" + best + "'?").c_str(), name.c_str());
      return 2;
    }
    std::fprintf(stderr, "vsim: error: %s (see 'vsim --help')\n", e.what());
    return 2;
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
