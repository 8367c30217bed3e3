#include "vsim/files/atomic_file.hpp"

#include "vsim/files/error.hpp"

namespace vsim::files {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(fs::path target, bool open_stream)
    : target_(std::move(target)), partial_(target_.string() + ".partial") {
  if (!open_stream) return;
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) throw FileError(target_.string() + ": cannot open for writing");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (out_.is_open()) out_.close();
  std::error_code ec;
  fs::remove(partial_, ec);
}

void AtomicFile::commit() {
  if (out_.is_open()) {
    out_.close();
    if (!out_) throw FileError(target_.string() + ": write failed");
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
