// The cloud points that a view draws.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"

namespace foothold::internal {

struct ViewPoints {
  std::vector<Eigen::Vector3f> points;  ///< Every stride-th finite point, in cloud order.
  std::size_t total = 0;                ///< How many finite points the cloud has.
  std::size_t stride = 1;               ///< ceil(total / max_points), at least 1.
};

/// At most `max_points` (> 0) of the cloud's finite points, evenly spread over its order.
ViewPoints SelectViewPoints(const PointCloud& cloud, std::size_t max_points);

}  // namespace foothold::internal
