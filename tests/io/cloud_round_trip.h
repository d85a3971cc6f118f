// Random clouds for round-trip tests, and a bit-for-bit comparison.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "foothold/cloud/point_cloud.h"

namespace foothold::test {

/// A width x height cloud of random points with NaN (some with payloads), infinities, -0 and
/// subnormals mixed in; colour and a random viewpoint when asked.
inline PointCloud RandomCloud(std::uint32_t width, std::uint32_t height, bool colour,
                              std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(-20.0f, 20.0f);
  PointCloud c;
  c.width = width;
  c.height = height;
  c.fields = {FieldInfo{"x", 'F', 4, 1}, FieldInfo{"y", 'F', 4, 1}, FieldInfo{"z", 'F', 4, 1}};
  const std::size_t n = std::size_t{width} * height;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3f p(coord(rng), coord(rng), coord(rng));
    switch (rng() % 16) {
      case 0:
        p.setConstant(std::numeric_limits<float>::quiet_NaN());
        break;
      case 1:
        p.y() = std::bit_cast<float>(
            static_cast<std::uint32_t>(0x7fc00000u | (rng() & 0x3fffffu)));  // NaN payload.
        break;
      case 2:
        p.x() = -0.0f;
        p.z() = std::numeric_limits<float>::denorm_min() * static_cast<float>(rng() % 100);
        break;
      case 3:
        p.z() = (rng() % 2) ? std::numeric_limits<float>::infinity()
                            : -std::numeric_limits<float>::max();
        break;
      default:
        break;
    }
    c.points.push_back(p);
    if (colour) c.rgba.push_back(static_cast<std::uint32_t>(rng()));
  }
  if (seed % 2 == 1) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    c.has_viewpoint = true;
    c.sensor_origin = Eigen::Vector3d(u(rng), u(rng), 3 * u(rng));
    c.sensor_orientation = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  }
  return c;
}

/// Same size, grid and colour, and every coordinate with the same bits.
inline ::testing::AssertionResult SamePointsBitwise(const PointCloud& a, const PointCloud& b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << "sizes " << a.size() << " vs " << b.size();
  }
  if (a.width != b.width || a.height != b.height) {
    return ::testing::AssertionFailure()
           << "grids " << a.width << "x" << a.height << " vs " << b.width << "x" << b.height;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (std::bit_cast<std::uint32_t>(a.points[i](k)) !=
          std::bit_cast<std::uint32_t>(b.points[i](k))) {
        return ::testing::AssertionFailure() << "point " << i << " coordinate " << k << ": "
                                             << a.points[i](k) << " vs " << b.points[i](k);
      }
    }
  }
  if (a.rgba != b.rgba) return ::testing::AssertionFailure() << "colours differ";
  return ::testing::AssertionSuccess();
}

}  // namespace foothold::test
