// Decodes a PNG file into 8-bit RGBA for the view tests (libpng's simplified API).
#pragma once

#include <png.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace foothold::test {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< Row-major, 4 bytes a pixel.
  std::string error;               ///< Empty when decoding worked.

  const std::uint8_t* At(int x, int y) const { return &rgba[4 * (std::size_t(y) * width + x)]; }
};

inline RgbaImage ReadPng(const std::filesystem::path& path) {
  RgbaImage image;
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    image.error = png.message;
    return image;
  }
  png.format = PNG_FORMAT_RGBA;
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    image.error = png.message;
    image.rgba.clear();
    return image;
  }
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  return image;
}

/// Pixels of the patch red (lit or not): clearly red, much more red than green or blue.
inline bool IsPatchRed(const std::uint8_t* p) {
  return p[0] > 100 && p[1] < 70 && p[2] < 70 && p[0] > 2 * p[1] + 20;
}
/// Pixels of the sole green.
inline bool IsSoleGreen(const std::uint8_t* p) {
  return p[1] > 120 && p[0] < 90 && p[2] < 110 && p[1] > p[0] + 60;
}

/// How many pixels of `image` satisfy `predicate`, outside rows [0, skip_top) and the last
/// skip_bottom rows (where the page's info and legend boxes are).
template <typename Predicate>
int CountPixels(const RgbaImage& image, Predicate predicate, int skip_top = 0,
                int skip_bottom = 0) {
  int count = 0;
  for (int y = skip_top; y < image.height - skip_bottom; ++y) {
    for (int x = 0; x < image.width; ++x) count += predicate(image.At(x, y));
  }
  return count;
}

}  // namespace foothold::test
