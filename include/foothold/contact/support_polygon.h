// The support polygon of a contact: the convex hull of the contact points projected onto the
// sole plane, expressed in the sole frame S (origin at the sole centre, x along the foot).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

namespace foothold {

/// Points closer than this to a line are collinear with it (m).
inline constexpr double kCollinearTolerance_m = 1e-9;

struct SupportPolygon {
  /// Hull vertices in S (m), counter-clockwise, collinear and repeated points removed. One
  /// vertex for a point contact, two for a segment.
  std::vector<Eigen::Vector2d> vertices_S;
  /// Enclosed area (m^2); 0 for fewer than 3 vertices.
  double area_m2 = 0.0;
  /// The hull's minimum width (m): the smallest distance between two parallel lines that
  /// enclose it; 0 for fewer than 3 vertices.
  double width_m = 0.0;
  /// Whether the contact points include 3 that are not collinear: width_m > kCollinearTolerance_m.
  bool non_collinear = false;
  /// Signed distance (m) from the sole centre (the origin of S) to the hull's boundary:
  /// positive inside, negative outside; for a point or segment hull, minus the distance to it.
  double margin_m = 0.0;
  /// Whether the sole centre lies in the closed hull: margin_m >= -kCollinearTolerance_m.
  bool centre_inside = false;
};

/// The support polygon of `points_S` (sole frame, m).
/// @throws std::invalid_argument if `points_S` is empty or holds a non-finite coordinate.
SupportPolygon ComputeSupportPolygon(std::span<const Eigen::Vector2d> points_S);

}  // namespace foothold
