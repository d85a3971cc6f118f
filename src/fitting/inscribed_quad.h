// The largest quadrilateral inside a convex polygon.
#pragma once

#include <array>
#include <span>

#include <Eigen/Core>

namespace foothold::internal {

/// The maximum-area quadrilateral with its vertices among the vertices of the convex polygon
/// `hull` (counter-clockwise, strictly convex, as ConvexHull returns it), counter-clockwise.
/// Among all quadrilaterals inside a convex polygon the largest has its vertices at polygon
/// vertices (the area is linear in each vertex along an edge), so this is the largest
/// quadrilateral inside the polygon. For each diagonal (i, k) the best third and fourth vertex
/// maximize the distance to the diagonal on either arc; that distance is unimodal along a
/// convex arc and its maximizer moves forward as k advances, so two forward-moving pointers per
/// i give O(h^2) for h vertices.
/// @throws std::invalid_argument if `hull` has fewer than 4 vertices.
std::array<Eigen::Vector2d, 4> MaxAreaInscribedQuad(std::span<const Eigen::Vector2d> hull);

}  // namespace foothold::internal
