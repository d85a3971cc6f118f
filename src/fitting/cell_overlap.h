// Exact areas of axis-aligned cells inside a patch boundary, for the coverage test.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "foothold/patch/boundary.h"

namespace foothold::internal {

/// The area (m^2) of the part of the axis-aligned cell [lo, hi] (local xy, m) inside `boundary`.
///  - rectangle: the intersection of two axis-aligned boxes, exact.
///  - quad: the cell clipped against the convex quadrilateral (Sutherland-Hodgman), then the
///    shoelace area: exact up to rounding.
///  - circle and ellipse: the map (x, y) -> (x/dx, y/dy) takes the ellipse to the unit disk and the
///    cell to another axis-aligned rectangle, scaling areas by 1/(dx dy); the disk-rectangle
///    area is integrated in closed form (DiskRectangleArea), so this is exact up to rounding too.
/// @throws std::invalid_argument unless lo <= hi componentwise and both are finite.
double CellOverlapArea(const Boundary& boundary, const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi);

/// The area of the unit disk inside [x0, x1] x [y0, y1] (dimensionless), in closed form:
/// integral over x of max(0, min(y1, s) - max(y0, -s)), s = sqrt(1 - x^2), split where
/// s = |y0| or s = |y1|, with the primitive of s being (x s + asin x)/2.
/// Requires x0 <= x1 and y0 <= y1 (unchecked).
double DiskRectangleArea(double x0, double x1, double y0, double y1);

/// The convex polygon `subject` (counter-clockwise) clipped to the convex polygon `clip`
/// (counter-clockwise): Sutherland-Hodgman, one half-plane per edge of `clip`.
std::vector<Eigen::Vector2d> ClipConvexPolygon(std::span<const Eigen::Vector2d> subject,
                                               std::span<const Eigen::Vector2d> clip);

}  // namespace foothold::internal
