// Overlay text drawn into images in a proportional font: DejaVu Sans (Debian fonts-dejavu-core)
// rasterised with FreeType, anti-aliased and blended into the image. VSIM_FONT names another
// TrueType/OpenType file.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vsim/render/image.hpp"

namespace vsim::render {

using Rgb = std::array<std::uint8_t, 3>;

/// The default font file: $VSIM_FONT, else /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf.
std::filesystem::path default_font_file();

class Font {
 public:
  /// Opens `file` at `pixel_size` (the em height in pixels). Throws RenderError naming the
  /// file (and the Debian package of the default font) when it cannot.
  Font(const std::filesystem::path& file, int pixel_size);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  int pixel_size() const { return size_; }
  /// Advance width of `text` in pixels (UTF-8; kerning applied).
  int width(const std::string& text) const;
  /// Distance between baselines (FreeType's line height of the face at this size).
  int line_height() const { return line_; }
  /// Height of the ascender above the baseline.
  int ascender() const { return ascender_; }
  /// Draws `text` with the top of its line at y (baseline at y + ascender()), starting at x.
  void draw(Image& image, int x, int y, const std::string& text, Rgb color) const;

 private:
  struct Glyph {
    int left = 0, top = 0, width = 0, rows = 0, advance = 0;  // pixels; advance in 1/64
    std::vector<std::uint8_t> coverage;
  };
  const Glyph& glyph(char32_t c) const;
  void* library_ = nullptr;  // FT_Library
  void* face_ = nullptr;     // FT_Face
  int size_ = 0, line_ = 0, ascender_ = 0;
  mutable std::map<char32_t, Glyph> cache_;
};

/// Darkens the rectangle [x, x+w) x [y, y+h) to 45 % brightness (a backdrop for text).
void shade_rect(Image& image, int x, int y, int w, int h);

}  // namespace vsim::render
