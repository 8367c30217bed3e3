// RGB images, PNG files (libpng) and the error type of the render library.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace vsim::render {

/// A user-facing rendering error: what() names the file or tool and what went wrong.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// 8-bit RGB, rows top to bottom, no padding.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
  std::uint8_t* at(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
  /// Copies `src` with its top-left corner at (x0, y0), clipped.
  void blit(const Image& src, int x0, int y0);
};

/// Writes an 8-bit RGB PNG as FILE.partial, then renames it to FILE.
void write_png(const std::filesystem::path& file, const Image& image);
/// Reads a PNG (any bit depth and colour type) as 8-bit RGB.
Image read_png(const std::filesystem::path& file);

}  // namespace vsim::render
