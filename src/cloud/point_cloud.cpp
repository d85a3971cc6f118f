#include "foothold/cloud/point_cloud.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "foothold/common/error.h"

namespace foothold {

std::size_t CountValidPoints(const PointCloud& cloud) {
  std::size_t n = 0;
  for (const Eigen::Vector3f& p : cloud.points) n += IsValidPoint(p) ? 1 : 0;
  return n;
}

Eigen::AlignedBox3f ValidBounds(const PointCloud& cloud) {
  Eigen::AlignedBox3f box;  // Default-constructed: empty.
  for (const Eigen::Vector3f& p : cloud.points) {
    if (IsValidPoint(p)) box.extend(p);
  }
  return box;
}

void ValidatePointCloud(const PointCloud& cloud) {
  const std::uint64_t grid = std::uint64_t{cloud.width} * cloud.height;
  RequireValue(grid == cloud.points.size(), "PointCloud.points.size()", cloud.points.size(),
               "must equal width * height = " + std::to_string(cloud.width) + " * " +
                   std::to_string(cloud.height));
  RequireValue(cloud.rgba.empty() || cloud.rgba.size() == cloud.points.size(),
               "PointCloud.rgba.size()", cloud.rgba.size(),
               "must be 0 or points.size() = " + std::to_string(cloud.points.size()));
  for (int i = 0; i < 3; ++i) {
    RequireValue(std::isfinite(cloud.sensor_origin(i)),
                 "PointCloud.sensor_origin[" + std::to_string(i) + "]", cloud.sensor_origin(i),
                 "must be finite");
  }
  const double norm = cloud.sensor_orientation.norm();
  RequireValue(std::isfinite(norm) && std::abs(norm - 1.0) <= 1e-6,
               "|PointCloud.sensor_orientation|", norm, "must be 1 (to 1e-6)");
}

}  // namespace foothold
