#include "vsim/files/atomic_file.hpp"

#include <cerrno>
#include <cstring>

#include "vsim/files/cleanup.hpp"
#include "vsim/files/error.hpp"

namespace vsim::files {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(fs::path target, bool open_stream)
    : target_(std::move(target)), partial_(target_.string() + ".partial") {
  // Checked before anything is written: the writers that fill the partial file themselves
  // (gnuplot, ffmpeg) would otherwise fail with their own multi-line messages, and a target
  // that is a directory only at the final rename.
  std::error_code ec;
  if (fs::is_directory(target_, ec))
    throw FileError(target_.string() + ": is a directory; expected a file name to write");
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw FileError(target_.string() + ": cannot write: the directory '" + dir.string() + "' " +
                    (fs::exists(dir, ec) ? "is not a directory" : "does not exist"));
  // SIGINT/SIGTERM remove the partial file (cleanup.hpp).
  ticket_ = Cleanup::remove_on_signal(partial_);
  if (!open_stream) return;
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    const std::string why = std::strerror(errno);
    Cleanup::forget(ticket_);
    throw FileError(target_.string() + ": cannot open for writing (" + why + ")");
  }
}

AtomicFile::~AtomicFile() {
  Cleanup::forget(ticket_);
  if (committed_) return;
  if (out_.is_open()) out_.close();
  std::error_code ec;
  fs::remove(partial_, ec);
}

void AtomicFile::commit() {
  if (out_.is_open()) {
    errno = 0;
    out_.flush();
    const int flush_errno = errno;
    out_.close();
    if (!out_) {
      // EFBIG (a file-size limit; SIGXFSZ is ignored) reads like ENOSPC: a full disk.
      const int e = flush_errno ? flush_errno : errno;
      throw FileError(target_.string() + ": write failed" +
                      (e ? " (" + std::string(std::strerror(e)) + ")" : std::string()));
    }
  }
  std::error_code ec;
  fs::rename(partial_, target_, ec);
  if (ec)
    throw FileError(target_.string() +
                    ": cannot move the written file into place: " + ec.message());
  committed_ = true;
}

void AtomicFile::write(const fs::path& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

}  // namespace vsim::files
