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

/// The command the parsed line selected, deepest first ("vsim design structure"), and its
/// name as the user types it.
inline CLI::App* selected_command(CLI::App& app, std::string& path) {
  CLI::App* cmd = &app;
  path = "vsim";
  for (std::vector<CLI::App*> subs = cmd->get_subcommands(); !subs.empty();
       subs = cmd->get_subcommands()) {
    cmd = subs.front();
    path += " " + cmd->get_name();
  }
  return cmd;
}

/// "; did you mean 'NAME'?" for the nearest of `names`, when it is near enough to be a typo
/// (an edit distance of at most 2, or a third of the word); otherwise empty.
inline std::string did_you_mean(const std::string& given, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& n : names)
    if (const std::size_t d = edit_distance(given, n); d < best_d) best_d = d, best = n;
  if (best.empty() || best_d > std::max<std::size_t>(2, given.size() / 3)) return "";
  return "; did you mean '" + best + "'?";
}

/// Parses and runs; --help/--version exit 0, a usage error prints one line and returns 2,
/// any other error one line and 1.
inline int run_cli(CLI::App& app, int argc, char** argv) {
  files::Cleanup::install_signal_handlers();
  if (argc > 1 && argv[1][0] != '-' &&
      !app.get_subcommands([&](const CLI::App* c) { return c->check_name(argv[1]); }).size()) {
    // CLI11 would say "A subcommand is required": name the command and the nearest one.
    std::vector<std::string> names;
    for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; }))
      names.push_back(c->get_name());
    std::fprintf(stderr, "vsim: error: unknown command '%s'%s (see 'vsim --help')\n",
                 files::escape_text(argv[1], 80).c_str(), did_you_mean(argv[1], names).c_str());
    return 2;
  }
  if (const int status = check_option_values(app, argc, argv)) return status;
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line naming the command; the exit code 2 says "usage error" as in most Unix tools.
    // An unknown word is reported first: CLI11 would name a missing required option instead.
    std::string path;
    CLI::App* cmd = selected_command(app, path);
    for (const std::string& arg : cmd->remaining()) {
      if (looks_like_option(arg.c_str())) {
        const std::string given = arg.substr(0, arg.find('='));
        std::vector<std::string> names;
        for (const CLI::Option* o : cmd->get_options()) {
          for (const auto& l : o->get_lnames()) names.push_back("--" + l);
          for (const auto& n : o->get_snames()) names.push_back("-" + n);
        }
        std::fprintf(stderr, "vsim: error: %s: unknown option '%s'%s (see '%s --help')\n",
                     path.c_str(), files::escape_text(given, 80).c_str(),
                     did_you_mean(given, names).c_str(), path.c_str());
        return 2;
      }
      if (!cmd->get_subcommands([](const CLI::App*) { return true; }).empty()) {
        std::vector<std::string> names;
        for (const CLI::App* c : cmd->get_subcommands([](const CLI::App*) { return true; }))
          names.push_back(c->get_name());
        std::fprintf(stderr, "vsim: error: %s: unknown command '%s'%s (see '%s --help')\n",
                     path.c_str(), files::escape_text(arg, 80).c_str(),
                     did_you_mean(arg, names).c_str(), path.c_str());
        return 2;
      }
      std::fprintf(stderr, "vsim: error: %s: unexpected argument '%s' (see '%s --help')\n",
                   path.c_str(), files::escape_text(arg, 80).c_str(), path.c_str());
      return 2;
    }
    if (cmd->get_require_subcommand_min() > 0 && cmd->get_subcommands().empty()) {
      std::string list;
      for (const CLI::App* c : cmd->get_subcommands([](const CLI::App*) { return true; }))
        list += (list.empty() ? "" : ", ") + c->get_name();
      std::fprintf(stderr, "vsim: error: %s: a command is required%s (see '%s --help')\n",
                   path.c_str(), list.empty() ? "" : (": one of " + list).c_str(), path.c_str());
      return 2;
    }
    std::fprintf(stderr, "vsim: error: %s (see '%s --help')\n", e.what(), path.c_str());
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
