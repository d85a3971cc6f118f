#include "foothold/contact/support_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "foothold/common/error.h"

namespace foothold {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Distance from p to the segment [a, b].
double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double len2 = e.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * e)).norm();
}

// Andrew's monotone chain. A point is dropped from the chain when it lies within
// kCollinearTolerance_m of the line through its neighbours (or coincides with one), so the hull
// has no collinear or repeated vertices.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  // Whether c does not turn strictly left of a -> b (by more than the tolerance).
  auto not_left = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const double ab = (b - a).norm();
    const double ac = (c - a).norm();
    const double scale = std::max(ab, ac);
    if (scale <= kCollinearTolerance_m) return true;
    return Cross(b - a, c - a) <= kCollinearTolerance_m * scale;
  };
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && not_left(hull[k - 2], hull[k - 1], p[i])) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && not_left(hull[k - 2], hull[k - 1], p[i])) --k;
    hull[k++] = p[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  // Collapse what is left of a degenerate hull: two points closer than the tolerance.
  if (hull.size() == 2 && (hull[0] - hull[1]).norm() <= kCollinearTolerance_m) hull.resize(1);
  return hull;
}

}  // namespace

SupportPolygon ComputeSupportPolygon(std::span<const Eigen::Vector2d> points_S) {
  RequireValue(!points_S.empty(), "points_S.size", points_S.size(),
               "a support polygon needs at least one contact point");
  for (std::size_t i = 0; i < points_S.size(); ++i) {
    if (!points_S[i].allFinite()) {
      ThrowInvalid("points_S[" + std::to_string(i) + "]", "non-finite coordinate",
                   "must be finite (m)");
    }
  }
  SupportPolygon out;
  out.vertices_S = ConvexHull({points_S.begin(), points_S.end()});
  const std::vector<Eigen::Vector2d>& v = out.vertices_S;
  const std::size_t n = v.size();
  const Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  if (n == 1) {
    out.margin_m = -v[0].norm();
  } else if (n == 2) {
    out.margin_m = -SegmentDistance(centre, v[0], v[1]);
  } else {
    double area2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) area2 += Cross(v[i], v[(i + 1) % n]);
    out.area_m2 = 0.5 * area2;
    // Minimum width: attained with one side of the enclosing strip on an edge.
    double width = std::numeric_limits<double>::infinity();
    double inside = std::numeric_limits<double>::infinity();   // min signed edge distance
    double outside = std::numeric_limits<double>::infinity();  // distance to the boundary
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = v[i];
      const Eigen::Vector2d e = v[(i + 1) % n] - a;
      const double len = e.norm();
      double farthest = 0.0;
      for (std::size_t j = 0; j < n; ++j) farthest = std::max(farthest, Cross(e, v[j] - a) / len);
      width = std::min(width, farthest);
      inside = std::min(inside, Cross(e, centre - a) / len);
      outside = std::min(outside, SegmentDistance(centre, a, v[(i + 1) % n]));
    }
    out.width_m = width;
    out.margin_m = inside >= 0.0 ? inside : -outside;
  }
  out.non_collinear = out.width_m > kCollinearTolerance_m;
  out.centre_inside = out.margin_m >= -kCollinearTolerance_m;
  return out;
}

}  // namespace foothold
