#include "foothold/contact/yaw_intervals.h"

#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "contact/angle_arcs.h"
#include "contact/circle_outside.h"
#include "contact/compensated.h"
#include "contact/ellipse_distance.h"
#include "contact/polygon_boundary.h"
#include "foothold/common/error.h"

namespace foothold {
namespace {

void RequireLength(double value, std::string_view field, std::string_view rule) {
  RequireValue(std::isfinite(value) && value > 0.0, field, value, rule);
}

void RequireHalfSize(double value, std::string_view field) {
  RequireLength(value, field, "must be a finite half-size > 0 (m)");
}

void RequireOffset(const Eigen::Vector2d& offset) {
  RequireValue(std::isfinite(offset.x()), "offset.x", offset.x(), "must be finite (m)");
  RequireValue(std::isfinite(offset.y()), "offset.y", offset.y(), "must be finite (m)");
}

// The footprint's corners offset + Rz(yaw) (+-hx, +-hy), counter-clockwise from (+hx, +hy).
std::array<Eigen::Vector2d, 4> Corners(double hx, double hy, double yaw,
                                       const Eigen::Vector2d& offset) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const Eigen::Vector2d ax(c * hx, s * hx);   // Rz(yaw) (hx, 0)
  const Eigen::Vector2d ay(-s * hy, c * hy);  // Rz(yaw) (0, hy)
  return {offset + ax + ay, offset - ax + ay, offset - ax - ay, offset + ax - ay};
}

}  // namespace

bool RectangleContained(const Boundary& boundary, double hx, double hy, double yaw,
                        const Eigen::Vector2d& offset, double tolerance) {
  RequireHalfSize(hx, "hx");
  RequireHalfSize(hy, "hy");
  RequireValue(std::isfinite(yaw), "yaw", yaw, "must be finite (rad)");
  RequireOffset(offset);
  RequireValue(std::isfinite(tolerance), "tolerance", tolerance,
               "must be finite (units of Boundary::Implicit)");
  const std::array<Eigen::Vector2d, 4> corners = Corners(hx, hy, yaw, offset);
  if (boundary.type() == BoundaryType::kQuad) {  // Boundary::Implicit without its allocation.
    const std::array<Eigen::Vector2d, 4> v = internal::PolygonVertices(boundary);
    for (const Eigen::Vector2d& p : corners) {
      if (!(internal::PolygonImplicit(v, p) <= tolerance)) return false;
    }
    return true;
  }
  for (const Eigen::Vector2d& p : corners) {
    if (!(boundary.Implicit(p) <= tolerance)) return false;
  }
  return true;
}

// Corner j of the footprint is offset + rho (cos(yaw + alpha_j), sin(yaw + alpha_j)), with
// rho = |(hx, hy)| and alpha_j its polar angle (alpha, pi - alpha, pi + alpha, -alpha),
// alpha = atan2(hy, hx): all four corners run on the circle of radius rho about the offset. So
// corner j is outside at yaw exactly when that circle is outside at psi = yaw + alpha_j, and the
// forbidden yaws are the circle's outside arcs shifted by -alpha_j, over j. The valid yaws are
// the complement of their union. (The paper's Sec. IV-B enclosing circle is this circle for
// offset 0; about the offset it stays exact for any offset.)
std::vector<YawInterval> RectangleYawIntervals(const Boundary& boundary, double hx, double hy,
                                               const Eigen::Vector2d& offset) {
  RequireHalfSize(hx, "hx");
  RequireHalfSize(hy, "hy");
  RequireOffset(offset);
  const double rho = std::hypot(hx, hy);
  // Opposite corners are 2 rho apart with the offset halfway, and all lie in the boundary's
  // circumscribed disk (radius R about the origin): a fit needs rho <= R and |offset| <= R. The
  // margin leaves exact touches (a foot the size of a rectangle boundary) to the computation.
  // Past here every length is at most about R (internal::CircleOutsideArcs handles any R).
  const double reach =
      boundary.CircumscribedRadius() * (1.0 + 64.0 * std::numeric_limits<double>::epsilon());
  if (rho > reach || std::hypot(offset.x(), offset.y()) > reach) return {};

  const internal::DoubleDouble rho2 =
      internal::Add(internal::TwoProduct(hx, hx), internal::TwoProduct(hy, hy));
  const internal::OutsideArcs outside = internal::CircleOutsideArcs(boundary, offset, rho, rho2);
  if (outside.all) return {};
  if (outside.count == 0) return {{0.0, internal::kTwoPi}};

  const double alpha = std::atan2(hy, hx);
  const double corner_angles[4] = {alpha, M_PI - alpha, M_PI + alpha, -alpha};
  static_assert(4 * internal::kMaxOutsideArcs <= internal::kMaxArcs);
  std::array<internal::OpenArc, internal::kMaxArcs> forbidden;
  std::size_t count = 0;
  for (const double corner_angle : corner_angles) {
    for (std::size_t i = 0; i < outside.count; ++i) {
      forbidden[count++] = {outside.arcs[i].start - corner_angle, outside.arcs[i].length};
    }
  }
  return internal::ComplementOfOpenArcs({forbidden.data(), count});
}

bool DiskContained(const Boundary& boundary, double radius, const Eigen::Vector2d& offset) {
  RequireLength(radius, "radius", "must be a finite radius > 0 (m)");
  RequireOffset(offset);
  const auto d = boundary.parameters();
  switch (boundary.type()) {
    case BoundaryType::kCircle:
      return offset.norm() + radius <= d[0];
    case BoundaryType::kEllipse:
      return boundary.Implicit(offset) <= 0.0 &&
             internal::DistanceToEllipseFromInside(d[0], d[1], offset) >= radius;
    case BoundaryType::kRectangle:
      // A convex polygon holds the disk iff the centre is at least `radius` inside every
      // edge's line: Implicit, the largest signed distance to those lines, is <= -radius.
      return boundary.Implicit(offset) <= -radius;
    case BoundaryType::kQuad:
      return internal::PolygonImplicit(internal::PolygonVertices(boundary), offset) <= -radius;
  }
  return false;
}

bool YawInIntervals(std::span<const YawInterval> intervals, double yaw, double tolerance) {
  RequireValue(std::isfinite(yaw), "yaw", yaw, "must be finite (rad)");
  RequireValue(std::isfinite(tolerance) && tolerance >= 0.0, "tolerance", tolerance,
               "must be finite and >= 0 (rad)");
  double wrapped = std::fmod(yaw, internal::kTwoPi);
  if (wrapped < 0.0) wrapped += internal::kTwoPi;
  for (const YawInterval& interval : intervals) {
    // Compare on the circle: the distance from the wrapped yaw to the interval, or, near the
    // ends of [0, 2 pi], to the interval moved by a turn.
    for (const double shift : {0.0, internal::kTwoPi, -internal::kTwoPi}) {
      const double y = wrapped + shift;
      if (y >= interval.lo - tolerance && y <= interval.hi + tolerance) return true;
    }
  }
  return false;
}

}  // namespace foothold
