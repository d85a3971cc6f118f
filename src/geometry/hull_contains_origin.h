// Whether the origin of the plane lies in the convex hull of a set of points.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace foothold::internal {

/// True unless every point lies strictly on one side of some line through the origin, i.e.
/// unless consecutive directions (sorted by angle) leave a gap larger than pi; a point at the
/// origin contains it, fewer than two other points do not. O(n log n), no hull built.
bool HullContainsOrigin(const std::vector<Eigen::Vector2d>& points);

}  // namespace foothold::internal
