// WriteRgbPng (declared in frame_renderer.h): 8-bit RGB through libpng.
#include <png.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "render/frame_renderer.h"

namespace heavesim::render {

bool WriteRgbPng(const std::string& path, const uint8_t* rgb, int width, int height, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = "cannot write PNG " + path + ": " + why;
    return false;
  };
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return fail(std::strerror(errno));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return fail("libpng could not start");
  }
  // libpng reports errors by longjmp: no C++ objects with destructors live past this point
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = const_cast<png_bytep>(rgb + static_cast<std::size_t>(y) * width * 3);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return fail("libpng error");
  }
  png_init_io(png, file);
  // fast filters and a middle compression level: frames are written per video frame too
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file) != 0) return fail(std::strerror(errno));
  return true;
}

}  // namespace heavesim::render
