#include "contact/ellipse_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace foothold::internal {

// With semi-axes e0 >= e1 and, by symmetry, the point y = (y0, y1) in the first quadrant, the
// nearest point x of the ellipse satisfies y - x = t grad(x)/2 (the Lagrange condition), so
// x_i = e_i^2 y_i / (t + e_i^2). Write s = t + e1^2 and d = e0^2 - e1^2 >= 0:
//   x0 = e0 (e0 y0 / (s + d)),   x1 = e1 (e1 y1 / s),
// and x is on the ellipse when P(s) = (e1 y1 / s)^2 + (e0 y0 / (s + d))^2 = 1.
// For y0, y1 > 0, P falls strictly from +inf on s > 0, so the root s* is unique, and it is
// the nearest point (Eberly, "Distance from a point to an ellipse", 2013). Newton is run on
//   w(s) = P(s)^(-1/2) = 1 / |(e1 y1 / s, e0 y0 / (s + d))|,
// which is increasing and concave (a negative-power mean of functions linear in s), so from
// any s0 < s* the iterates rise monotonically to s* without overshooting: convergence is
// guaranteed, and fast because w is nearly linear (exactly linear when one term vanishes). Each
// term alone reaches 1 at s = e1 y1 and s = e0 y0 - d, so s0 = max of those is below s*.
// On the major axis (y1 = 0) the nearest point is off the axis at x0 = e0^2 y0 / d when
// e0 y0 < d, else the vertex (e0, 0); on the minor axis (y0 = 0) it is the vertex (0, e1).
double DistanceToEllipseFromInside(double a, double b, const Eigen::Vector2d& p) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  // Work in units of a power of two near the major semi-axis, so that no power over- or
  // underflows and the scaling itself is exact (the App. I rule stays exact at the origin).
  const double scale = std::ldexp(1.0, std::ilogb(std::max(a, b)));
  double e0 = a / scale;
  double e1 = b / scale;
  double y0 = std::abs(p.x()) / scale;
  double y1 = std::abs(p.y()) / scale;
  if (e0 < e1) {
    std::swap(e0, e1);
    std::swap(y0, y1);
  }
  const double d = (e0 - e1) * (e0 + e1);
  // The distance is 1-Lipschitz in the point: a y1 this small changes it below rounding.
  if (y1 <= 1e-150) y1 = 0.0;
  if (y1 == 0.0) {
    if (e0 * y0 < d) {
      const double x0 = e0 * e0 * y0 / d;
      const double q = x0 / e0;
      const double x1 = e1 * std::sqrt(std::max(0.0, (1.0 - q) * (1.0 + q)));
      return scale * std::hypot(x0 - y0, x1);
    }
    return scale * (e0 - y0);
  }
  if (y0 == 0.0) return scale * (e1 - y1);

  double s = std::max(e1 * y1, e0 * y0 - d);
  for (int i = 0; i < 100; ++i) {
    const double u = e1 * y1 / s;
    const double v = e0 * y0 / (s + d);
    const double P = u * u + v * v;
    if (P <= 1.0) break;  // At the root (to rounding).
    const double w = 1.0 / std::sqrt(P);
    const double dw = (u * u / s + v * v / (s + d)) * w * w * w;  // w'(s) > 0
    const double step = (1.0 - w) / dw;
    s += step;
    if (!(step > 4.0 * kEps * s)) break;
  }
  const double x0 = e0 * (e0 * y0 / (s + d));
  const double x1 = e1 * (e1 * y1 / s);
  return scale * std::hypot(x0 - y0, x1 - y1);
}

}  // namespace foothold::internal
