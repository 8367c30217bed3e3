// A child program fed through its standard input (ffmpeg, gnuplot). Its stderr goes to a
// temporary file so a failure can be reported with the program's own words.
#pragma once

#include <csignal>
#include <string>
#include <vector>

namespace vsim::render::detail {

class PipedProcess {
 public:
  /// Starts argv[0] (searched on PATH); `package` names the Debian package for the error
  /// message when the program is missing.
  PipedProcess(const std::vector<std::string>& argv, const std::string& package);
  ~PipedProcess();
  PipedProcess(const PipedProcess&) = delete;
  PipedProcess& operator=(const PipedProcess&) = delete;

  /// Writes to the child's stdin; false if the child has stopped reading (it failed).
  bool write(const void* data, std::size_t size);
  /// Closes stdin and waits. Throws RenderError with the program's stderr unless it exits 0.
  void finish();

 private:
  std::string program_;
  int pid_ = -1, stdin_fd_ = -1, stderr_fd_ = -1;
  std::string stderr_path_;
  struct sigaction old_pipe_ {};
  bool waited_ = false;
};

}  // namespace vsim::render::detail
