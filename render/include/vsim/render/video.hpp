// MP4 video (H.264, yuv420p) through the ffmpeg program: raw RGB frames are piped to
// `ffmpeg -f rawvideo`. The file is written as FILE.partial and renamed by finish().
#pragma once

#include <filesystem>
#include <memory>

#include "vsim/files/atomic_file.hpp"
#include "vsim/render/image.hpp"

namespace vsim::render {

namespace detail {
class PipedProcess;
}

class VideoWriter {
 public:
  /// Width and height must be even (4:2:0 chroma).
  VideoWriter(std::filesystem::path file, int width, int height, int fps);
  ~VideoWriter();  ///< without finish(): stops ffmpeg and removes the partial file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void add(const Image& frame);
  /// Waits for ffmpeg, checks its exit status and renames the file into place.
  void finish();
  int frames() const { return frames_; }

 private:
  std::filesystem::path file_;
  files::AtomicFile out_;  ///< ffmpeg writes out_.partial()
  int width_, height_, frames_ = 0;
  std::unique_ptr<detail::PipedProcess> ffmpeg_;
  bool finished_ = false;
};

}  // namespace vsim::render
