// A file written under a temporary name (TARGET.partial) and renamed into place only by
// commit(); removed otherwise, so a failed write leaves nothing half-written. Used by every
// writer: the scenario runner, the renderer's PNG/plot/video files, the command-line program.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace vsim::files {

class AtomicFile {
 public:
  /// Opens TARGET.partial for writing unless `open_stream` is false (for writers that fill the
  /// partial file themselves: libpng, gnuplot, ffmpeg). Throws FileError if it cannot.
  explicit AtomicFile(std::filesystem::path target, bool open_stream = true);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& partial() const { return partial_; }
  /// Closes the stream and renames the partial file into place. Throws FileError if writing
  /// failed or the partial file is missing.
  void commit();

  /// Writes `text` to `path` atomically.
  static void write(const std::filesystem::path& path, const std::string& text);

 private:
  std::filesystem::path target_, partial_;
  std::ofstream out_;
  bool committed_ = false;
  int ticket_ = -1;  ///< Cleanup's: the partial file is removed on SIGINT/SIGTERM
};

}  // namespace vsim::files
