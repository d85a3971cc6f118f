// The one "within the radius" predicate shared by every neighborhood search, so that the k-d
// tree, the image-window search and the tests' brute force agree bit for bit.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace foothold::internal {

/// Whether every coordinate of `p` is finite (NaN marks an invalid return).
inline bool IsValidPoint(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

/// |p - c|^2 in double, summed in the fixed order x, y, z.
inline double SquaredDistance(const Eigen::Vector3f& p, const Eigen::Vector3d& c) {
  const double dx = static_cast<double>(p.x()) - c.x();
  const double dy = static_cast<double>(p.y()) - c.y();
  const double dz = static_cast<double>(p.z()) - c.z();
  return dx * dx + dy * dy + dz * dz;
}

/// The neighborhood predicate: |p - c|^2 <= r^2 (false for NaN points).
inline bool WithinRadius(const Eigen::Vector3f& p, const Eigen::Vector3d& c, double radius_sq) {
  return SquaredDistance(p, c) <= radius_sq;
}

/// The box test of NeighborhoodIndex::RadiusOverBox in double: |a_k . (p - c)| <= h_k for the
/// rows a_k of `axes`, k = 0, 1 (as ComputePositiveResidual places a point over a sole).
inline bool WithinBox(const Eigen::Vector3f& p, const Eigen::Vector3d& c,
                      const Eigen::Matrix<double, 2, 3>& axes, const Eigen::Vector2d& half) {
  const Eigen::Vector3d d = p.cast<double>() - c;
  return std::abs(axes.row(0).dot(d)) <= half.x() && std::abs(axes.row(1).dot(d)) <= half.y();
}

}  // namespace foothold::internal
