#include "fitting/cell_overlap.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "fitting/convex_hull.h"
#include "foothold/common/error.h"

namespace foothold::internal {
namespace {

// Primitive of sqrt(1 - x^2) on [-1, 1].
double HalfChordPrimitive(double x) {
  return 0.5 * (x * std::sqrt(std::max(0.0, 1.0 - x * x)) + std::asin(x));
}

}  // namespace

double DiskRectangleArea(double x0, double x1, double y0, double y1) {
  const double a = std::max(x0, -1.0);
  const double b = std::min(x1, 1.0);
  if (!(a < b) || !(y0 < y1) || y1 <= -1.0 || y0 >= 1.0) return 0.0;
  // Breakpoints: where the chord's ends s(x), -s(x) cross y1 or y0.
  std::array<double, 6> cuts{};
  std::size_t n = 0;
  cuts[n++] = a;
  for (double y : {y0, y1}) {
    if (std::abs(y) < 1.0) {
      const double x = std::sqrt(1.0 - y * y);
      for (double c : {-x, x}) {
        if (c > a && c < b) cuts[n++] = c;
      }
    }
  }
  cuts[n++] = b;
  for (std::size_t i = 1; i < n; ++i) {  // insertion sort of at most 6 values
    for (std::size_t j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
  }
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double u = cuts[i];
    const double v = cuts[i + 1];
    if (!(u < v)) continue;
    const double mid = 0.5 * (u + v);
    const double s = std::sqrt(std::max(0.0, 1.0 - mid * mid));
    const bool top_is_line = y1 < s;      // upper end of the strip: y1 or s(x)
    const bool bottom_is_line = y0 > -s;  // lower end: y0 or -s(x)
    if ((top_is_line ? y1 : s) <= (bottom_is_line ? y0 : -s)) continue;  // empty strip
    const double width = v - u;
    // The integral of s over the strip, needed only where the circle bounds it.
    const double chord =
        top_is_line && bottom_is_line ? 0.0 : HalfChordPrimitive(v) - HalfChordPrimitive(u);
    const double top = top_is_line ? y1 * width : chord;
    const double bottom = bottom_is_line ? y0 * width : -chord;
    area += top - bottom;
  }
  return std::max(0.0, area);
}

std::vector<Eigen::Vector2d> ClipConvexPolygon(std::span<const Eigen::Vector2d> subject,
                                               std::span<const Eigen::Vector2d> clip) {
  std::vector<Eigen::Vector2d> out(subject.begin(), subject.end());
  std::vector<Eigen::Vector2d> in;
  for (std::size_t e = 0; e < clip.size() && !out.empty(); ++e) {
    const Eigen::Vector2d& p = clip[e];
    const Eigen::Vector2d& q = clip[(e + 1) % clip.size()];
    in.swap(out);
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Eigen::Vector2d& a = in[i];
      const Eigen::Vector2d& b = in[(i + 1) % in.size()];
      const double sa = Orientation(p, q, a);  // >= 0: inside (left of p -> q)
      const double sb = Orientation(p, q, b);
      if (sa >= 0.0) out.push_back(a);
      if ((sa >= 0.0) != (sb >= 0.0)) out.push_back(a + (b - a) * (sa / (sa - sb)));
    }
  }
  return out;
}

double CellOverlapArea(const Boundary& boundary, const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi) {
  RequireValue(lo.allFinite() && hi.allFinite(), "cell", "non-finite corner", "must be finite (m)");
  RequireValue(lo.x() <= hi.x() && lo.y() <= hi.y(), "cell", "lo > hi", "needs lo <= hi (m)");
  const std::span<const double> d = boundary.parameters();
  switch (boundary.type()) {
    case BoundaryType::kCircle:
    case BoundaryType::kEllipse: {
      const double dx = d[0];
      const double dy = boundary.type() == BoundaryType::kCircle ? d[0] : d[1];
      return dx * dy * DiskRectangleArea(lo.x() / dx, hi.x() / dx, lo.y() / dy, hi.y() / dy);
    }
    case BoundaryType::kRectangle: {
      const double w = std::min(hi.x(), d[0]) - std::max(lo.x(), -d[0]);
      const double h = std::min(hi.y(), d[1]) - std::max(lo.y(), -d[1]);
      return w > 0.0 && h > 0.0 ? w * h : 0.0;
    }
    case BoundaryType::kQuad: {
      const std::array<Eigen::Vector2d, 4> cell = {lo, Eigen::Vector2d(hi.x(), lo.y()), hi,
                                                   Eigen::Vector2d(lo.x(), hi.y())};
      const std::vector<Eigen::Vector2d> quad = boundary.Vertices();
      return std::max(0.0, PolygonArea(ClipConvexPolygon(cell, quad)));
    }
  }
  return 0.0;
}

}  // namespace foothold::internal
