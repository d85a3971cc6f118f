#include "view/view_points.h"

namespace foothold::internal {

ViewPoints SelectViewPoints(const PointCloud& cloud, std::size_t max_points) {
  ViewPoints view;
  for (const Eigen::Vector3f& p : cloud.points) view.total += p.allFinite();
  view.stride = std::max<std::size_t>(1, (view.total + max_points - 1) / max_points);
  view.points.reserve(view.total / view.stride + 1);
  std::size_t seen = 0;
  for (const Eigen::Vector3f& p : cloud.points) {
    if (!p.allFinite()) continue;
    if (seen++ % view.stride == 0) view.points.push_back(p);
  }
  return view;
}

}  // namespace foothold::internal
