// A point cloud as sensors deliver it: points in meters, in the sensor's or the world's frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace foothold {

/// One field of the file the cloud came from (PCD FIELDS/SIZE/TYPE/COUNT, PLY properties).
struct FieldInfo {
  std::string name;
  char type = 'F';       ///< 'F' float, 'I' signed, 'U' unsigned integer.
  int size_bytes = 4;    ///< 1, 2, 4 or 8.
  int count = 1;         ///< Elements per point.
};

struct PointCloud {
  /// Points (m). Invalid returns are NaN; an organized cloud keeps them so that the grid stays.
  std::vector<Eigen::Vector3f> points;
  /// Organized clouds: width x height grid, row-major (index = row * width + col).
  /// Unorganized clouds: width = points.size(), height = 1.
  std::uint32_t width = 0;
  std::uint32_t height = 1;
  /// The sensor's pose in the cloud's frame (PCD VIEWPOINT): origin (m) and orientation.
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero();
  Eigen::Quaterniond sensor_orientation = Eigen::Quaterniond::Identity();
  /// Whether the file gave a viewpoint (PCD VIEWPOINT); otherwise the sensor is at the origin.
  bool has_viewpoint = false;
  /// The fields of the source file, x y z included, in file order.
  std::vector<FieldInfo> fields;

  bool IsOrganized() const { return height > 1; }
  std::size_t size() const { return points.size(); }
};

}  // namespace foothold
