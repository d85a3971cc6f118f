// The ground-plane gap between two soles (internal to the planner).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "foothold/contact/foot.h"
#include "foothold/geometry/pose.h"
#include "foothold/map/ground_frame.h"

namespace foothold::internal {

/// The distance (m) between two convex polygons (vertices in order, either orientation; a single
/// point or a segment is allowed); 0 when they overlap or touch.
double ConvexPolygonGap(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b);

/// The foot's footprint outline (Foot::FootprintOutline, `samples` points) at X_WS, in ground
/// coordinates: a convex polygon for the convex soles foothold models.
std::vector<Eigen::Vector2d> GroundFootprint(const Foot& foot, const Pose& X_WS,
                                             const GroundFrame& ground, int samples = 16);

}  // namespace foothold::internal
