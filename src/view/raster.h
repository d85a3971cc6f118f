// A small software rasterizer with an inverse-depth z-buffer, for the PNG view.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "view/palette.h"

namespace foothold::internal {

/// An image with a z-buffer. Vertices are (x, y, 1/z): pixel coordinates (x right, y down,
/// pixel centres at +0.5) and the inverse of the camera depth z > 0, which is linear in screen
/// space, so interpolating it is exact. Larger 1/z is nearer.
class Raster {
 public:
  Raster(int width, int height, Rgb background);

  int width() const { return width_; }
  int height() const { return height_; }

  /// A filled, depth-tested triangle.
  void Triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                Rgb color);
  /// A depth-tested square of side `size` px centred at v.
  void Square(const Eigen::Vector3d& v, int size, Rgb color);
  /// A depth-tested line, drawn where it is not behind a surface by more than a relative
  /// `depth_slack` of its depth.
  void Line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double width_px, Rgb color,
            double depth_slack = 2e-3);
  /// A disc drawn over everything (no depth test).
  void Disc(double x, double y, double radius_px, Rgb color);

  /// The image scaled down by an integer `factor` (box filter), RGB bytes row-major.
  std::vector<std::uint8_t> Downsampled(int factor) const;

 private:
  void Plot(int x, int y, double inv_depth, Rgb color);

  int width_;
  int height_;
  std::vector<Rgb> color_;
  std::vector<float> inv_depth_;
};

/// Writes 8-bit RGB pixels (row-major, 3 bytes a pixel) as a PNG.
/// @throws std::runtime_error if the file cannot be written.
void WritePngRgb(const std::filesystem::path& path, int width, int height,
                 const std::vector<std::uint8_t>& rgb);

}  // namespace foothold::internal
