#include "render/png_writer.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>
#include <vector>

#include "render/render_error.hpp"

namespace skyherd {

namespace {

struct File {
  std::FILE* f = nullptr;
  ~File() {
    if (f) std::fclose(f);
  }
};

[[noreturn]] void png_fail(png_structp png, png_const_charp msg) {
  // libpng requires that error handlers do not return: longjmp back.
  auto* what = static_cast<std::string*>(png_get_error_ptr(png));
  if (what) *what = msg;
  png_longjmp(png, 1);
}

void png_warn(png_structp, png_const_charp) {}

}  // namespace

void write_png(const std::string& path, const ImageView& im, int compression) {
  File file;
  file.f = std::fopen(path.c_str(), "wb");
  if (!file.f) throw RenderError("cannot write " + path);
  std::string what;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &what, png_fail, png_warn);
  if (!png) throw RenderError("libpng: out of memory writing " + path);
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows(static_cast<size_t>(im.height));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw RenderError("libpng: cannot write " + path + ": " + what);
  }
  png_init_io(png, file.f);
  png_set_compression_level(png, compression);
  png_set_filter(png, 0, compression <= 3 ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
  png_set_IHDR(png, info, static_cast<png_uint_32>(im.width), static_cast<png_uint_32>(im.height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  for (int y = 0; y < im.height; ++y) rows[static_cast<size_t>(y)] = const_cast<png_bytep>(im.pixel(0, y));
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  const bool bad = std::fclose(file.f) != 0;
  file.f = nullptr;
  if (bad) throw RenderError("write error on " + path);
}

Image read_png(const std::string& path) {
  File file;
  file.f = std::fopen(path.c_str(), "rb");
  if (!file.f) throw RenderError("cannot read " + path);
  std::string what;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &what, png_fail, png_warn);
  if (!png) throw RenderError("libpng: out of memory reading " + path);
  png_infop info = png_create_info_struct(png);
  Image im;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw RenderError("libpng: cannot read " + path + ": " + what);
  }
  png_init_io(png, file.f);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  im.width = static_cast<int>(png_get_image_width(png, info));
  im.height = static_cast<int>(png_get_image_height(png, info));
  im.rgba.resize(static_cast<size_t>(im.width) * static_cast<size_t>(im.height) * 4);
  rows.resize(static_cast<size_t>(im.height));
  for (int y = 0; y < im.height; ++y)
    rows[static_cast<size_t>(y)] = im.rgba.data() + static_cast<size_t>(y) * static_cast<size_t>(im.width) * 4;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return im;
}

}  // namespace skyherd
