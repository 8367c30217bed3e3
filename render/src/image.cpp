#include <png.h>

#include <cstdio>
#include <memory>

#include "vsim/files/atomic_file.hpp"
#include "vsim/render/image.hpp"

namespace vsim::render {
namespace {

namespace fs = std::filesystem;

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors through longjmp by default; this handler throws instead, which is safe
// because libpng is compiled as C and keeps no C++ objects on the stack between the calls.
[[noreturn]] void png_error_throw(png_structp png, png_const_charp message) {
  const auto* where = static_cast<const std::string*>(png_get_error_ptr(png));
  throw RenderError(*where + ": libpng: " + message);
}
void png_warning_ignore(png_structp, png_const_charp) {}

}  // namespace

void Image::blit(const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    const int ty = y0 + y;
    if (ty < 0 || ty >= height) continue;
    for (int x = 0; x < src.width; ++x) {
      const int tx = x0 + x;
      if (tx < 0 || tx >= width) continue;
      const std::uint8_t* s = src.at(x, y);
      std::uint8_t* d = at(tx, ty);
      d[0] = s[0], d[1] = s[1], d[2] = s[2];
    }
  }
}

void write_png(const fs::path& file, const Image& image) {
  files::AtomicFile out(file, false);  // libpng writes out.partial()
  const std::string where = file.string();
  {
    File f(std::fopen(out.partial().c_str(), "wb"));
    if (!f) throw RenderError(where + ": cannot open for writing");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING,
                                              const_cast<std::string*>(&where), png_error_throw,
                                              png_warning_ignore);
    if (!png) throw RenderError(where + ": libpng: cannot create a write structure");
    png_infop info = png_create_info_struct(png);
    struct Guard {
      png_structp* p;
      png_infop* i;
      ~Guard() { png_destroy_write_struct(p, i); }
    } guard{&png, &info};
    try {
      if (!info) throw RenderError(where + ": libpng: cannot create an info structure");
      png_init_io(png, f.get());
      png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
                   static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB,
                   PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
      png_set_compression_level(png, 3);  // frames: speed over the last few per cent of size
      png_write_info(png, info);
      for (int y = 0; y < image.height; ++y)
        png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
      png_write_end(png, info);
    } catch (...) {
      f.reset();
      throw;
    }
    if (std::fflush(f.get()) != 0 || std::ferror(f.get())) {
      f.reset();
      throw RenderError(where + ": write failed");
    }
  }
  out.commit();
}

Image read_png(const fs::path& file) {
  const std::string where = file.string();
  File f(std::fopen(file.c_str(), "rb"));
  if (!f) throw RenderError(where + ": cannot open the PNG file");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, const_cast<std::string*>(&where),
                                           png_error_throw, png_warning_ignore);
  if (!png) throw RenderError(where + ": libpng: cannot create a read structure");
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp* p;
    png_infop* i;
    ~Guard() { png_destroy_read_struct(p, i, nullptr); }
  } guard{&png, &info};
  if (!info) throw RenderError(where + ": libpng: cannot create an info structure");
  png_init_io(png, f.get());
  png_read_info(png, info);
  // Normalise to 8-bit RGB.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  Image img(static_cast<int>(png_get_image_width(png, info)),
            static_cast<int>(png_get_image_height(png, info)));
  if (png_get_rowbytes(png, info) != static_cast<std::size_t>(img.width) * 3)
    throw RenderError(where + ": unexpected PNG layout");
  std::vector<png_bytep> rows(static_cast<std::size_t>(img.height));
  for (int y = 0; y < img.height; ++y) rows[static_cast<std::size_t>(y)] = img.at(0, y);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  return img;
}

}  // namespace vsim::render
