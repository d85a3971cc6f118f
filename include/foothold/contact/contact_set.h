// Where a foot touches a patch: the lift of the foot along the patch normal and the set of
// contact points, in the patch's local frame L (paper Sec. III-B, Sec. IV-C).
//
// The foot is placed with its sole centre (flat foot) or its lowest point (spherical foot) on
// the patch's local z axis shifted by an offset o = (ox, oy) in the xy plane, turned by a yaw
// phi about z, and lowered until it touches: delta is the height of that point above the patch
// xy plane (m) at the lowest pose that does not penetrate the surface over the footprint. The
// contact set is every surface point where the gap between foot and surface is at most a
// tolerance (m). It is reported by its skeleton:
//  - points:  isolated contact points (a vertex, an apex, a tangency of the ball);
//  - line:    one or more straight segments (2 points each) or sampled arcs and rings, each a
//             polyline of surface points; isolated points may come with them;
//  - surface: the whole footprint is in contact; its outline (polygon vertices, or a sampled
//             circle for a ball in a bowl of its own radius).
#pragma once

#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace foothold {

/// The dimension of the contact set: isolated points, curves, or a surface.
enum class ContactType { kPoints, kLine, kSurface };

/// "points", "line" or "surface".
std::string_view ToString(ContactType type);

/// One connected contact curve: a polyline of surface points in L (m). A segment has 2 points;
/// an arc or a ring is sampled (a closed ring repeats its first point at the end).
struct ContactLine {
  std::vector<Eigen::Vector3d> points_L;
};

struct ContactSet {
  /// Lift of the foot's reference point (sole centre, or the ball's lowest point) along the
  /// patch's local z (m); may be negative (a bowl) or positive (a dome touched off-apex).
  double delta_m = 0.0;
  /// The highest dimension present: kSurface if `surface_L` is set, else kLine if any line,
  /// else kPoints.
  ContactType type = ContactType::kPoints;
  /// Isolated contact points on the surface, in L (m).
  std::vector<Eigen::Vector3d> points_L;
  /// Contact curves (segments, arcs, rings), in L (m).
  std::vector<ContactLine> lines_L;
  /// Outline of a surface contact, counter-clockwise seen from +z, in L (m); empty otherwise.
  std::vector<Eigen::Vector3d> surface_L;

  /// Every reported point: the surface outline; or every line's points followed by the
  /// isolated points; or the isolated points.
  std::vector<Eigen::Vector3d> AllPoints() const;
};

}  // namespace foothold
