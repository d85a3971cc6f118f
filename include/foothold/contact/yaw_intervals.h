// Where a foot's footprint fits inside a patch boundary, in the patch's local xy plane
// (paper Secs. IV-A and IV-B, App. I).
//
// The footprint of a rectangular sole with half-length hx (along the foot's x) and half-width hy,
// centred at `offset` (m) and turned by yaw phi (rad, counter-clockwise about the patch's local
// z, from the patch's x axis to the foot's x axis), has corners
//   offset + Rz(phi) (+-hx, +-hy).
// Because every boundary is convex, the footprint is inside exactly when its four corners are:
// the rectangle is the convex hull of its corners, and a convex set that holds some points holds
// their convex hull. A spherical foot's footprint is the disk of its radius about `offset`.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "foothold/patch/boundary.h"

namespace foothold {

/// A closed interval [lo, hi] of yaws (rad), 0 <= lo <= hi <= 2 pi. lo == hi is a single yaw.
struct YawInterval {
  double lo = 0.0;
  double hi = 0.0;
  bool operator==(const YawInterval&) const = default;
};

/// Whether the rectangle footprint (half sizes hx, hy > 0, m) at `yaw` (rad) and `offset` (m,
/// patch local xy) lies inside `boundary`: every corner has boundary.Implicit(corner) <=
/// `tolerance` (dimensionless for circles and ellipses, m for rectangles and quads; negative
/// demands clearance). Allocates nothing.
/// @throws std::invalid_argument naming the field unless hx, hy > 0 are finite and yaw, offset
///     and tolerance are finite.
bool RectangleContained(const Boundary& boundary, double hx, double hy, double yaw,
                        const Eigen::Vector2d& offset, double tolerance = 0.0);

/// Every yaw in [0, 2 pi] (rad) at which the rectangle footprint (half sizes hx, hy > 0, m,
/// centred at `offset`, m, patch local xy) is inside `boundary`: sorted, disjoint, merged closed
/// intervals. Empty when no yaw fits; a full turn is [[0, 2 pi]].
///
/// Exact, not sampled: every corner runs on the circle of radius |(hx, hy)| about `offset`, and
/// the angles at which that circle leaves the boundary come in closed form per edge (rectangle,
/// quad), for a circle, and for an ellipse about the origin, and as the certified crossings of
/// a degree-2 trigonometric polynomial for an ellipse off the origin; shifted by each corner's
/// polar angle they give the yaws at which that corner is outside. Any offset is handled, also
/// one where yaw 0 does not fit. The quantities that decide a near-tangency are formed in
/// double-double arithmetic, so endpoints are accurate to about 1e-12 rad (tests: <= 5e-13 rad
/// against brute force on random cases, <= 3e-10 rad against 80-bit arithmetic on corners that
/// reach past the boundary by a relative 1e-3 ... 1e-15).
///
/// Conventions:
///  - 0 and 2 pi are the same yaw: a set that runs through yaw 0 is reported as the two
///    intervals [0, b] and [a, 2 pi], and yaw 0 is in the result exactly when 2 pi is.
///  - Touching. A corner circle whose excursion past, or depth inside, an edge or conic is
///    within 16 machine epsilons (relative to the lengths involved) is taken to touch it
///    exactly, and per-corner forbidden yaw ranges that overlap, or are apart, by less than
///    1e-12 rad are taken to meet in one yaw. So a yaw at which the footprint touches the
///    boundary but fits is kept, as a degenerate interval [a, a] when no neighbouring yaw fits
///    (a foot the size of a rectangle boundary gives [0, 0], [pi, pi], [2 pi, 2 pi]), and a
///    corner that touches from inside (a square foot whose corners reach the inscribed circle
///    of a square boundary) does not split an interval. Rounding in the inputs (hx = d / sqrt 2)
///    therefore neither erases a touching yaw nor leaves slivers of width ~1e-8 rad.
///  - Lengths between about 1e-150 and 1e150 m. Allocates only the returned vector.
/// @throws std::invalid_argument naming the field unless hx, hy > 0 are finite and the offset
///     is finite.
std::vector<YawInterval> RectangleYawIntervals(const Boundary& boundary, double hx, double hy,
                                               const Eigen::Vector2d& offset);

/// Whether the disk of `radius` > 0 (m) about `offset` (m, patch local xy) lies inside
/// `boundary`, exactly (no sampling): circle |offset| + radius <= r; ellipse: the offset is
/// inside and its exact distance to the ellipse (Newton with guaranteed monotone convergence)
/// is >= radius; rectangle and quad: the offset is at least `radius` inside every edge's line.
/// For offset 0 this is the paper's App. I rule, radius <= the inscribed radius.
/// Allocates nothing.
/// @throws std::invalid_argument naming the field unless radius > 0 and the offset are finite.
bool DiskContained(const Boundary& boundary, double radius, const Eigen::Vector2d& offset);

/// Whether `yaw` (rad, any finite value, taken modulo 2 pi) is within `tolerance` (rad, >= 0)
/// of one of `intervals` (as returned by RectangleYawIntervals), measured around the circle.
/// @throws std::invalid_argument naming the field unless yaw is finite and tolerance is finite
///     and >= 0.
bool YawInIntervals(std::span<const YawInterval> intervals, double yaw, double tolerance = 0.0);

}  // namespace foothold
