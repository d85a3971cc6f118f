// The convex hull of points in a plane (meters, any 2-D frame).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

namespace foothold::internal {

/// The vertices of the convex hull of `points`, counter-clockwise, starting at the point with the
/// smallest x (then smallest y), without repeated or collinear vertices (Andrew's monotone
/// chain, O(n log n)). Fewer than 3 vertices come back when the points are all equal (1) or
/// collinear (2, the extremes); none for no points.
/// @throws std::invalid_argument if a coordinate is not finite.
std::vector<Eigen::Vector2d> ConvexHull(std::span<const Eigen::Vector2d> points);

/// Twice the signed area of triangle (a, b, c): > 0 when counter-clockwise.
double Orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

/// The area (m^2) of a simple polygon given counter-clockwise (negative if clockwise): the
/// shoelace formula.
double PolygonArea(std::span<const Eigen::Vector2d> polygon);

}  // namespace foothold::internal
