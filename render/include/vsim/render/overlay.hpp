// Text drawn into images with a small built-in 5x7 bitmap font (upper case, digits and the
// punctuation that numbers and signal names need; lower case is drawn as upper case).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "vsim/render/image.hpp"

namespace vsim::render {

using Rgb = std::array<std::uint8_t, 3>;

/// Width in pixels of `text` at integer `scale` (6 px per character at scale 1).
int text_width(const std::string& text, int scale);
/// Height of one line at `scale` (7 px glyphs + 2 px spacing).
inline int line_height(int scale) { return 9 * scale; }
/// Draws `text` with its top-left corner at (x, y); unknown characters draw as '?'.
void draw_text(Image& image, int x, int y, const std::string& text, int scale, Rgb color);
/// Darkens the rectangle [x, x+w) x [y, y+h) to half brightness (a backdrop for text).
void shade_rect(Image& image, int x, int y, int w, int h);

}  // namespace vsim::render
