#include "plan/sole_gap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foothold::internal {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Whether the closed segments [a, b] and [c, d] meet.
bool SegmentsMeet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                  const Eigen::Vector2d& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  // Touching or collinear cases: an endpoint on the other segment.
  return PointSegmentDistance(c, a, b) == 0.0 || PointSegmentDistance(d, a, b) == 0.0 ||
         PointSegmentDistance(a, c, d) == 0.0 || PointSegmentDistance(b, c, d) == 0.0;
}

// Whether p lies inside or on the convex polygon `poly` (at least 3 vertices).
bool InsideConvex(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> poly) {
  if (poly.size() < 3) return false;
  bool positive = false, negative = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const double c = Cross(poly[(i + 1) % poly.size()] - poly[i], p - poly[i]);
    positive |= c > 0.0;
    negative |= c < 0.0;
  }
  return !(positive && negative);
}

}  // namespace

double ConvexPolygonGap(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  if (InsideConvex(a[0], b) || InsideConvex(b[0], a)) return 0.0;
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector2d& a0 = a[i];
    const Eigen::Vector2d& a1 = a[(i + 1) % a.size()];
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Eigen::Vector2d& b0 = b[j];
      const Eigen::Vector2d& b1 = b[(j + 1) % b.size()];
      if (SegmentsMeet(a0, a1, b0, b1)) return 0.0;
      gap = std::min({gap, PointSegmentDistance(a0, b0, b1), PointSegmentDistance(b0, a0, a1)});
    }
  }
  return gap;
}

std::vector<Eigen::Vector2d> GroundFootprint(const Foot& foot, const Pose& X_WS,
                                             const GroundFrame& ground, int samples) {
  std::vector<Eigen::Vector2d> outline;
  for (const Eigen::Vector2d& p_S : foot.FootprintOutline(samples)) {
    outline.push_back(ground.Ground(X_WS.ToWorld(Eigen::Vector3d(p_S.x(), p_S.y(), 0.0))));
  }
  return outline;
}

}  // namespace foothold::internal
