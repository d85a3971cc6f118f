#include "geometry/hull_contains_origin.h"

#include <algorithm>
#include <cmath>

namespace foothold::internal {

bool HullContainsOrigin(const std::vector<Eigen::Vector2d>& points) {
  std::vector<double> angles;
  angles.reserve(points.size());
  for (const Eigen::Vector2d& p : points) {
    if (p.squaredNorm() == 0.0) return true;
    angles.push_back(std::atan2(p.y(), p.x()));
  }
  if (angles.size() < 2) return false;
  std::sort(angles.begin(), angles.end());
  double largest_gap = angles.front() + 2.0 * M_PI - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) {
    largest_gap = std::max(largest_gap, angles[i] - angles[i - 1]);
  }
  return largest_gap <= M_PI;
}

}  // namespace foothold::internal
