#include "vsim/render/overlay.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdlib>

namespace vsim::render {

namespace fs = std::filesystem;

fs::path default_font_file() {
  if (const char* f = std::getenv("VSIM_FONT"); f && *f) return f;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

namespace {

// UTF-8 to code points; malformed bytes become U+FFFD.
std::u32string decode(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (n < 0 || i + n >= s.size() + (n == 0 ? 1 : 0)) {
      out += U'\uFFFD';
      ++i;
      continue;
    }
    char32_t cp = n == 0 ? c : c & (0x3F >> n);
    bool ok = true;
    for (int k = 1; k <= n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      ok = ok && (d >> 6) == 2;
      cp = (cp << 6) | (d & 0x3F);
    }
    out += ok ? cp : U'\uFFFD';
    i += static_cast<std::size_t>(ok ? n + 1 : 1);
  }
  return out;
}

}  // namespace

Font::Font(const fs::path& file, int pixel_size) : size_(pixel_size) {
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib)) throw RenderError("FreeType: cannot initialise the library");
  library_ = lib;
  FT_Face face = nullptr;
  if (FT_New_Face(lib, file.c_str(), 0, &face)) {
    FT_Done_FreeType(lib);
    library_ = nullptr;
    throw RenderError("font " + file.string() +
                      ": cannot open it with FreeType (the default font is in the Debian "
                      "package fonts-dejavu-core, which scripts/install-deps.sh installs; "
                      "VSIM_FONT names another .ttf)");
  }
  face_ = face;
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixel_size));
  line_ = static_cast<int>(face->size->metrics.height >> 6);
  ascender_ = static_cast<int>(face->size->metrics.ascender >> 6);
}

Font::~Font() {
  if (face_) FT_Done_Face(static_cast<FT_Face>(face_));
  if (library_) FT_Done_FreeType(static_cast<FT_Library>(library_));
}

const Font::Glyph& Font::glyph(char32_t c) const {
  const auto it = cache_.find(c);
  if (it != cache_.end()) return it->second;
  FT_Face face = static_cast<FT_Face>(face_);
  Glyph g;
  if (FT_Load_Char(face, c, FT_LOAD_RENDER) == 0) {
    const FT_GlyphSlot s = face->glyph;
    g.left = s->bitmap_left;
    g.top = s->bitmap_top;
    g.width = static_cast<int>(s->bitmap.width);
    g.rows = static_cast<int>(s->bitmap.rows);
    g.advance = static_cast<int>(s->advance.x);
    g.coverage.resize(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.rows));
    for (int y = 0; y < g.rows; ++y)
      std::copy_n(s->bitmap.buffer + static_cast<std::ptrdiff_t>(y) * s->bitmap.pitch, g.width,
                  g.coverage.begin() + static_cast<std::ptrdiff_t>(y) * g.width);
  }
  return cache_.emplace(c, std::move(g)).first->second;
}

namespace {
// The kerning between two glyphs in 26.6 pixels (0 without a pair or kerning table).
long kerning(FT_Face face, FT_UInt prev, FT_UInt idx) {
  if (!prev || !idx || !FT_HAS_KERNING(face)) return 0;
  FT_Vector k;
  FT_Get_Kerning(face, prev, idx, FT_KERNING_DEFAULT, &k);
  return k.x;
}
}  // namespace

int Font::width(const std::string& text) const {
  FT_Face face = static_cast<FT_Face>(face_);
  long x = 0;
  FT_UInt prev = 0;
  for (const char32_t c : decode(text)) {
    const FT_UInt idx = FT_Get_Char_Index(face, c);
    x += kerning(face, prev, idx) + glyph(c).advance;
    prev = idx;
  }
  return static_cast<int>((x + 63) >> 6);
}

void Font::draw(Image& img, int x0, int y0, const std::string& text, Rgb color) const {
  FT_Face face = static_cast<FT_Face>(face_);
  long pen = static_cast<long>(x0) << 6;
  const int baseline = y0 + ascender_;
  FT_UInt prev = 0;
  for (const char32_t c : decode(text)) {
    const FT_UInt idx = FT_Get_Char_Index(face, c);
    pen += kerning(face, prev, idx);
    const Glyph& g = glyph(c);
    const int gx = static_cast<int>(pen >> 6) + g.left, gy = baseline - g.top;
    for (int y = 0; y < g.rows; ++y)
      for (int x = 0; x < g.width; ++x) {
        const int px = gx + x, py = gy + y;
        if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
        const int a = g.coverage[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) +
                                 static_cast<std::size_t>(x)];
        if (a == 0) continue;
        std::uint8_t* p = img.at(px, py);
        for (int k = 0; k < 3; ++k)
          p[k] = static_cast<std::uint8_t>(
              (color[static_cast<std::size_t>(k)] * a + p[k] * (255 - a) + 127) / 255);
      }
    pen += g.advance;
    prev = idx;
  }
}

void shade_rect(Image& img, int x, int y, int w, int h) {
  for (int j = std::max(0, y); j < std::min(img.height, y + h); ++j)
    for (int i = std::max(0, x); i < std::min(img.width, x + w); ++i) {
      std::uint8_t* p = img.at(i, j);
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(p[k] * 45 / 100);
    }
}

}  // namespace vsim::render
