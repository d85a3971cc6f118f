// Where a foot's footprint fits inside a patch boundary, in the patch's local xy plane.
//
// The footprint of a rectangular sole with half-length hx (along the foot's x) and half-width hy,
// centred at `offset` (m) and turned by yaw phi (rad, counter-clockwise about the patch's local
// z, from the patch's x axis to the foot's x axis), has corners
//   offset + Rz(phi) (+-hx, +-hy).
// Because every boundary is convex, the footprint is inside exactly when its four corners are.
// A spherical foot's footprint is the disk of its radius about `offset`.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "foothold/patch/boundary.h"

namespace foothold {

/// A closed interval [lo, hi] of yaws (rad), 0 <= lo <= hi <= 2 pi.
struct YawInterval {
  double lo = 0.0;
  double hi = 0.0;
  bool operator==(const YawInterval&) const = default;
};

/// Whether the rectangle footprint (half sizes hx, hy > 0, m) at `yaw` and `offset` lies inside
/// `boundary` (corners satisfy Implicit <= tolerance).
bool RectangleContained(const Boundary& boundary, double hx, double hy, double yaw,
                        const Eigen::Vector2d& offset, double tolerance = 0.0);

/// Every yaw in [0, 2 pi] at which the rectangle footprint is inside `boundary`: sorted,
/// disjoint, merged closed intervals. Exact (closed form per corner and edge, no sampling) to
/// 1e-9 rad. Empty when no yaw fits. A full turn is [[0, 2 pi]].
std::vector<YawInterval> RectangleYawIntervals(const Boundary& boundary, double hx, double hy,
                                               const Eigen::Vector2d& offset);

/// Whether the disk of `radius` (m) about `offset` lies inside `boundary`.
bool DiskContained(const Boundary& boundary, double radius, const Eigen::Vector2d& offset);

}  // namespace foothold
