#include "view/raster.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace foothold::internal {

Raster::Raster(int width, int height, Rgb background)
    : width_(width),
      height_(height),
      color_(static_cast<std::size_t>(width) * height, background),
      inv_depth_(static_cast<std::size_t>(width) * height, 0.0f) {}

void Raster::Plot(int x, int y, double inv_depth, Rgb color) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
  if (inv_depth <= inv_depth_[i]) return;
  inv_depth_[i] = static_cast<float>(inv_depth);
  color_[i] = color;
}

void Raster::Triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      Rgb color) {
  const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if (!(std::abs(area) > 1e-12)) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
  const int x1 = std::min(width_ - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
  const int y1 =
      std::min(height_ - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      // Barycentric weights from the edge functions; inside when all have the area's sign.
      const double wa = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
      const double wb = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
      const double wc = 1.0 - wa - wb;
      if (wa < 0.0 || wb < 0.0 || wc < 0.0) continue;
      Plot(x, y, wa * a.z() + wb * b.z() + wc * c.z(), color);
    }
  }
}

void Raster::Square(const Eigen::Vector3d& v, int size, Rgb color) {
  const int x0 = static_cast<int>(std::floor(v.x() - 0.5 * size + 0.5));
  const int y0 = static_cast<int>(std::floor(v.y() - 0.5 * size + 0.5));
  for (int y = y0; y < y0 + size; ++y) {
    for (int x = x0; x < x0 + size; ++x) Plot(x, y, v.z(), color);
  }
}

void Raster::Line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double width_px, Rgb color,
                  double depth_slack) {
  const double length = std::hypot(b.x() - a.x(), b.y() - a.y());
  const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * length)));
  const int half = std::max(0, static_cast<int>(std::floor(0.5 * width_px)));
  for (int s = 0; s <= steps; ++s) {
    const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(s) / steps);
    for (int dy = -half; dy <= half; ++dy) {
      for (int dx = -half; dx <= half; ++dx) {
        const int x = static_cast<int>(std::floor(p.x())) + dx;
        const int y = static_cast<int>(std::floor(p.y())) + dy;
        if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
        const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
        if (p.z() * (1.0 + depth_slack) < inv_depth_[i]) continue;
        inv_depth_[i] = std::max(inv_depth_[i], static_cast<float>(p.z()));
        color_[i] = color;
      }
    }
  }
}

void Raster::Disc(double cx, double cy, double radius_px, Rgb color) {
  const int x0 = static_cast<int>(std::floor(cx - radius_px));
  const int x1 = static_cast<int>(std::ceil(cx + radius_px));
  const int y0 = static_cast<int>(std::floor(cy - radius_px));
  const int y1 = static_cast<int>(std::ceil(cy + radius_px));
  for (int y = std::max(0, y0); y <= std::min(height_ - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(width_ - 1, x1); ++x) {
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= radius_px) {
        color_[static_cast<std::size_t>(y) * width_ + x] = color;
      }
    }
  }
}

std::vector<std::uint8_t> Raster::Downsampled(int factor) const {
  const int w = width_ / factor, h = height_ / factor;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      int sum[3] = {0, 0, 0};
      for (int sy = 0; sy < factor; ++sy) {
        for (int sx = 0; sx < factor; ++sx) {
          const Rgb& c =
              color_[static_cast<std::size_t>(y * factor + sy) * width_ + x * factor + sx];
          sum[0] += c.r;
          sum[1] += c.g;
          sum[2] += c.b;
        }
      }
      for (int k = 0; k < 3; ++k) {
        out[(static_cast<std::size_t>(y) * w + x) * 3 + k] =
            static_cast<std::uint8_t>((sum[k] + factor * factor / 2) / (factor * factor));
      }
    }
  }
  return out;
}

void WritePngRgb(const std::filesystem::path& path, int width, int height,
                 const std::vector<std::uint8_t>& rgb) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&image, path.c_str(), 0, rgb.data(), 0, nullptr)) {
    const std::string message = image.message;
    png_image_free(&image);
    throw std::runtime_error("cannot write " + path.string() + ": " + message);
  }
}

}  // namespace foothold::internal
