#include "tgrl_envs/png.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace tgrl::envs {

namespace {

// Where libpng's error callback leaves its message before jumping back.
struct PngError {
  char text[256] = "libpng error";
};

void on_png_error(png_structp png, png_const_charp text) {
  auto* err = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(err->text, sizeof err->text, "%s", text);
  png_longjmp(png, 1);
}

// libpng reports errors by longjmp. This function owns no C++ objects with destructors, so the
// jump skips nothing. Returns an error message, or nullptr on success.
const char* write_png_c(FILE* fp, const uint8_t* rgb, int width, int height, PngError* err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, err, on_png_error, nullptr);
  if (!png) return "cannot create the libpng write struct";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "cannot create the libpng info struct";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return err->text;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y)
    png_write_row(png, rgb + static_cast<size_t>(y) * width * 3);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return nullptr;
}

}  // namespace

void write_png_rgb8(const std::string& path, const std::vector<uint8_t>& rgb, int width,
                    int height) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 3)
    throw std::runtime_error("write_png_rgb8 '" + path + "': image is not " +
                             std::to_string(width) + "x" + std::to_string(height) + " RGB8");
  FILE* fp = std::fopen(path.c_str(), "wb");
  if (!fp)
    throw std::runtime_error("write_png_rgb8 '" + path + "': cannot open: " + std::strerror(errno));
  PngError png_error;
  const char* err = write_png_c(fp, rgb.data(), width, height, &png_error);
  // fclose flushes buffered data, so a full disk may only show up here.
  const bool io_failed = std::ferror(fp) != 0;
  const bool close_failed = std::fclose(fp) != 0;
  if (err || io_failed || close_failed) {
    const std::string why = err ? err : "write failed";
    std::remove(path.c_str());  // leave no truncated file behind
    throw std::runtime_error("write_png_rgb8 '" + path + "': " + why);
  }
}

std::vector<uint8_t> upscale_rgb8(const std::vector<uint8_t>& rgb, int width, int height, int k) {
  if (k < 1) throw std::invalid_argument("upscale_rgb8: scale must be >= 1");
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 3)
    throw std::invalid_argument("upscale_rgb8: image size does not match width x height x 3");
  const size_t w2 = static_cast<size_t>(width) * k, h2 = static_cast<size_t>(height) * k;
  std::vector<uint8_t> out(w2 * h2 * 3);
  for (size_t y = 0; y < h2; ++y)
    for (size_t x = 0; x < w2; ++x) {
      const uint8_t* src = &rgb[3 * ((y / k) * width + x / k)];
      uint8_t* dst = &out[3 * (y * w2 + x)];
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  return out;
}

}  // namespace tgrl::envs
