// What to undo when vsim is interrupted (SIGINT, SIGTERM): partial files to remove, earlier
// outputs to put back, directories vsim created to remove again. The signal handler only
// calls unlink, rename and rmdir (async-signal-safe), then exits with 128 + the signal
// (130, 143). SIGXFSZ (a file-size limit) is ignored, so a write past the limit fails with
// EFBIG and is reported as a failed write, like a full disk.
#pragma once

#include <filesystem>

namespace vsim::files {

class Cleanup {
 public:
  /// Installs the handlers (once per process; later calls do nothing).
  static void install_signal_handlers();

  /// Each returns a ticket for forget(); -1 when the table is full (the action is then
  /// not taken on a signal; nothing else changes).
  static int remove_on_signal(const std::filesystem::path& file);
  /// On a signal: remove `target` and rename `backup` to `target`.
  static int restore_on_signal(const std::filesystem::path& target,
                               const std::filesystem::path& backup);
  /// On a signal: remove the directory if it is empty.
  static int remove_dir_on_signal(const std::filesystem::path& dir);
  static void forget(int ticket);
};

}  // namespace vsim::files
