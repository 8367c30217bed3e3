// The one base of every error about a file the user wrote (model, scenario, controller,
// passivity spec, operating point): what() is the whole message, "FILE:LINE: where: message"
// when the place is known. LoadError (vehicles), ScenarioError (scenarios) and ControllerError
// (controllers) derive from it, so a caller can catch them as one type.
#pragma once

#include <stdexcept>
#include <string>

namespace vsim::files {

class FileError : public std::runtime_error {
 public:
  /// A message that already says where (or needs no place).
  explicit FileError(const std::string& message) : std::runtime_error(message) {}
  /// "FILE:LINE: WHERE: MESSAGE" (": WHERE" left out when empty, ":LINE" when line <= 0).
  FileError(std::string file, int line, std::string where, const std::string& message)
      : std::runtime_error(format(file, line, where, message)),
        file_(std::move(file)),
        where_(std::move(where)),
        line_(line) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& where() const { return where_; }

  static std::string format(const std::string& file, int line, const std::string& where,
                            const std::string& message) {
    return file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
           (where.empty() ? "" : where + ": ") + message;
  }

 private:
  std::string file_, where_;
  int line_ = 0;
};

}  // namespace vsim::files
