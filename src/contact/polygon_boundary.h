// The vertices and implicit function of a rectangle or quad boundary, without heap allocation.
#pragma once

#include <array>

#include <Eigen/Core>

#include "foothold/patch/boundary.h"

namespace foothold::internal {

/// The four vertices of a rectangle or quad boundary (m, patch local xy), counter-clockwise from
/// v1, computed exactly as Boundary::Vertices() computes them.
std::array<Eigen::Vector2d, 4> PolygonVertices(const Boundary& boundary);

/// Boundary::Implicit for a polygon with vertices `v` (the largest signed distance, m, from u to
/// the edges' lines), evaluated with the same expression so that the two agree to the bit.
double PolygonImplicit(const std::array<Eigen::Vector2d, 4>& v, const Eigen::Vector2d& u);

}  // namespace foothold::internal
