#include "process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "vsim/render/image.hpp"

extern char** environ;

namespace vsim::render::detail {

PipedProcess::PipedProcess(const std::vector<std::string>& argv, const std::string& package)
    : program_(argv.at(0)) {
  char tmpl[] = "/tmp/vsim-stderr-XXXXXX";
  stderr_fd_ = mkstemp(tmpl);
  if (stderr_fd_ < 0) throw RenderError(program_ + ": cannot create a temporary file for its messages");
  stderr_path_ = tmpl;
  int fds[2];
  if (pipe(fds) != 0) throw RenderError(program_ + ": cannot create a pipe: " + std::strerror(errno));
  // The parent's end must not leak into the child (it would never see end of input).
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&fa, stderr_fd_, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, program_.c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    close(stderr_fd_);
    unlink(stderr_path_.c_str());
    throw RenderError(program_ + ": cannot start it (" + std::strerror(rc) +
                      "); install the Debian package " + package +
                      " (scripts/install-deps.sh does)");
  }
  pid_ = pid;
  stdin_fd_ = fds[1];
  // A child that exits early must give an error, not kill us with SIGPIPE.
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  sigaction(SIGPIPE, &ign, &old_pipe_);
}

bool PipedProcess::write(const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(stdin_fd_, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

void PipedProcess::finish() {
  if (stdin_fd_ >= 0) close(stdin_fd_), stdin_fd_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  waited_ = true;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  std::ifstream in(stderr_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string msg = ss.str();
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == '\r')) msg.pop_back();
  if (auto nl = msg.rfind('\n'); nl != std::string::npos && msg.size() > 400) msg = msg.substr(nl + 1);
  for (auto& c : msg)
    if (c == '\n') c = ' ';
  const std::string how = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                            : "was killed by signal " + std::to_string(WTERMSIG(status));
  throw RenderError(program_ + " " + how + (msg.empty() ? "" : ": " + msg));
}

PipedProcess::~PipedProcess() {
  if (stdin_fd_ >= 0) close(stdin_fd_);
  if (!waited_ && pid_ > 0) {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  if (stderr_fd_ >= 0) close(stderr_fd_);
  if (!stderr_path_.empty()) unlink(stderr_path_.c_str());
  sigaction(SIGPIPE, &old_pipe_, nullptr);
}

}  // namespace vsim::render::detail
