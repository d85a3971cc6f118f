#include "contact/polygon_boundary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foothold::internal {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::array<Eigen::Vector2d, 4> PolygonVertices(const Boundary& boundary) {
  const auto d = boundary.parameters();
  if (boundary.type() == BoundaryType::kRectangle) {
    return {Eigen::Vector2d(d[0], d[1]), Eigen::Vector2d(-d[0], d[1]),
            Eigen::Vector2d(-d[0], -d[1]), Eigen::Vector2d(d[0], -d[1])};
  }
  // Quad (boundary.h): v_i = d_i (cos a_i, sin a_i), a = (g, pi - g, pi + g, -g).
  const double g = d[4];
  const double angles[4] = {g, M_PI - g, M_PI + g, -g};
  std::array<Eigen::Vector2d, 4> v;
  for (std::size_t i = 0; i < 4; ++i) {
    v[i] = d[i] * Eigen::Vector2d(std::cos(angles[i]), std::sin(angles[i]));
  }
  return v;
}

double PolygonImplicit(const std::array<Eigen::Vector2d, 4>& v, const Eigen::Vector2d& u) {
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d e = v[(i + 1) % 4] - v[i];
    worst = std::max(worst, Cross(e, v[i] - u) / e.norm());
  }
  return worst;
}

}  // namespace foothold::internal
