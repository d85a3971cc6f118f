// TEMPORARY: replaced by branch contact-2d at merge
//
// A brute-force stand-in for the declared API of foothold/contact/yaw_intervals.h, so that the
// 3D contact code (branch contact-3d) builds and its tests run before the exact implementation
// lands. Delete this file when merging contact-2d. Yaw intervals come from sampling phi every
// 1e-4 rad and bisecting each containment change; disk containment from the boundary's own
// distance (circle, rectangle, quad) or a sampled-and-refined nearest ellipse point.
#include <algorithm>
#include <cmath>
#include <vector>

#include "foothold/contact/yaw_intervals.h"

namespace foothold {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

std::vector<Eigen::Vector2d> Corners(double hx, double hy, double yaw,
                                     const Eigen::Vector2d& offset) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  std::vector<Eigen::Vector2d> out;
  for (const auto& [x, y] : {std::pair{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}}) {
    out.push_back(offset + Eigen::Vector2d(c * x - s * y, s * x + c * y));
  }
  return out;
}

// Distance from `p` (inside) to the ellipse x^2/a^2 + y^2/b^2 = 1: dense angle sampling, then
// golden-section refinement around the best sample.
double DistanceToEllipse(double a, double b, const Eigen::Vector2d& p) {
  auto dist = [&](double t) {
    return (Eigen::Vector2d(a * std::cos(t), b * std::sin(t)) - p).norm();
  };
  const int n = 4096;
  int best = 0;
  double best_d = dist(0.0);
  for (int i = 1; i < n; ++i) {
    const double d = dist(kTwoPi * i / n);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  double lo = kTwoPi * (best - 1) / n;
  double hi = kTwoPi * (best + 1) / n;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 100; ++it) {
    const double m1 = hi - g * (hi - lo);
    const double m2 = lo + g * (hi - lo);
    if (dist(m1) < dist(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min(best_d, dist(0.5 * (lo + hi)));
}

}  // namespace

bool RectangleContained(const Boundary& boundary, double hx, double hy, double yaw,
                        const Eigen::Vector2d& offset, double tolerance) {
  for (const Eigen::Vector2d& c : Corners(hx, hy, yaw, offset)) {
    if (!boundary.Contains(c, tolerance)) return false;
  }
  return true;
}

std::vector<YawInterval> RectangleYawIntervals(const Boundary& boundary, double hx, double hy,
                                               const Eigen::Vector2d& offset) {
  const int n = static_cast<int>(std::ceil(kTwoPi / 1e-4));
  auto inside = [&](double yaw) { return RectangleContained(boundary, hx, hy, yaw, offset); };
  // The yaw in (a, b] where containment switches, by bisection (a and b differ in status).
  auto refine = [&](double a, double b) {
    const bool status_a = inside(a);
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (a + b);
      if (inside(m) == status_a) {
        a = m;
      } else {
        b = m;
      }
    }
    return status_a ? a : b;  // The last yaw inside.
  };
  std::vector<YawInterval> out;
  bool prev = inside(0.0);
  double start = 0.0;
  double prev_yaw = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double yaw = std::min(kTwoPi, kTwoPi * i / n);
    const bool now = inside(yaw);
    if (now && !prev) start = refine(prev_yaw, yaw);
    if (!now && prev) out.push_back({start, refine(prev_yaw, yaw)});
    prev = now;
    prev_yaw = yaw;
  }
  if (prev) out.push_back({start, kTwoPi});
  return out;
}

bool DiskContained(const Boundary& boundary, double radius, const Eigen::Vector2d& offset) {
  if (!boundary.Contains(offset)) return false;
  const auto d = boundary.parameters();
  switch (boundary.type()) {
    case BoundaryType::kCircle:
      return offset.norm() + radius <= d[0];
    case BoundaryType::kRectangle:
    case BoundaryType::kQuad:
      // Implicit is the largest signed distance to the edges' lines (m), negative inside.
      return -boundary.Implicit(offset) >= radius;
    case BoundaryType::kEllipse:
      return DistanceToEllipse(d[0], d[1], offset) >= radius;
  }
  return false;
}

}  // namespace foothold
