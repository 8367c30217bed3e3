#include "vsim/render/video.hpp"

#include <string>
#include <vector>

#include "process.hpp"

namespace vsim::render {

namespace fs = std::filesystem;

namespace {

/// A path as an ffmpeg argument: one that begins with '-' would be read as an option.
std::string ffmpeg_path(const fs::path& p) {
  const std::string s = p.string();
  return !s.empty() && s[0] == '-' ? "./" + s : s;
}

}  // namespace

VideoWriter::VideoWriter(fs::path file, int width, int height, int fps)
    : file_(std::move(file)), out_(file_, false), width_(width), height_(height) {
  if (width < 16 || height < 16 || width % 2 || height % 2)
    throw RenderError(file_.string() + ": video size " + std::to_string(width) + "x" +
                      std::to_string(height) +
                      ": expected even width and height of at least 16 "
                      "(H.264 with 4:2:0 chroma)");
  if (fps < 1) throw RenderError(file_.string() + ": expected a frame rate of at least 1 fps");
  const std::vector<std::string> argv = {"ffmpeg",
                                         "-nostdin",
                                         "-hide_banner",
                                         "-loglevel",
                                         "error",
                                         "-y",
                                         "-f",
                                         "rawvideo",
                                         "-pix_fmt",
                                         "rgb24",
                                         "-s",
                                         std::to_string(width) + "x" + std::to_string(height),
                                         "-r",
                                         std::to_string(fps),
                                         "-i",
                                         "pipe:0",
                                         "-c:v",
                                         "libx264",
                                         "-preset",
                                         "veryfast",
                                         "-crf",
                                         "20",
                                         "-pix_fmt",
                                         "yuv420p",
                                         "-movflags",
                                         "+faststart",
                                         "-f",
                                         "mp4",
                                         ffmpeg_path(out_.partial())};
  ffmpeg_ = std::make_unique<detail::PipedProcess>(argv, "ffmpeg");
}

VideoWriter::~VideoWriter() {
  if (!finished_) {
    try {
      ffmpeg_.reset();  // closes the pipe and waits
    } catch (...) {
    }
  }  // out_ removes the partial file
}

void VideoWriter::add(const Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw RenderError(file_.string() + ": frame of " + std::to_string(frame.width) + "x" +
                      std::to_string(frame.height) + " in a " + std::to_string(width_) + "x" +
                      std::to_string(height_) + " video");
  if (!ffmpeg_->write(frame.rgb.data(), frame.rgb.size())) {
    ffmpeg_->finish();  // throws with ffmpeg's message
    throw RenderError(file_.string() + ": ffmpeg stopped reading frames");
  }
  ++frames_;
}

void VideoWriter::finish() {
  ffmpeg_->finish();
  out_.commit();
  finished_ = true;
}

}  // namespace vsim::render
