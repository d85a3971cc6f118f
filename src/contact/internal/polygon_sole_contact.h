// A flat sole with a convex polygonal footprint lowered onto a patch (paper Sec. IV-C).
#pragma once

#include <span>

#include <Eigen/Core>

#include "foothold/contact/contact_set.h"
#include "foothold/patch/patch.h"

namespace foothold::internal {

/// The contact of a flat sole whose footprint is the convex polygon `footprint_L` (vertices
/// counter-clockwise in the patch's xy plane, m), lowered along the patch's z onto `patch`.
/// Points whose height is within `tolerance_m` of the highest are in contact. The footprint
/// must lie where the surface exists (checked by the caller).
/// @throws std::invalid_argument unless the footprint has 3 to 8 vertices.
ContactSet PolygonSoleContact(const Patch& patch, std::span<const Eigen::Vector2d> footprint_L,
                              double tolerance_m);

}  // namespace foothold::internal
