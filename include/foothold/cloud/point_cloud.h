// A point cloud as sensors deliver it: points in meters, in the sensor's or the world's frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace foothold {

/// One field of the file the cloud came from (PCD FIELDS/SIZE/TYPE/COUNT, PLY properties).
struct FieldInfo {
  std::string name;
  char type = 'F';     ///< 'F' float, 'I' signed, 'U' unsigned integer.
  int size_bytes = 4;  ///< 1, 2, 4 or 8.
  int count = 1;       ///< Elements per point; 0 for a PLY list property (variable length).
};

/// A cloud of 3D points with its grid, sensor viewpoint, source fields and optional colour.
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
  /// Optional colour, one per point when present, empty when the source has none. Packed as PCL
  /// packs it: 0xAARRGGBB (blue in the low byte). A PCD `rgb` or `rgba` field is copied bit for
  /// bit (a float `rgb` keeps its bits, so alpha is whatever the writer stored, often 0); PLY
  /// red/green/blue[/alpha] uchar properties are packed with alpha 255 when absent.
  std::vector<std::uint32_t> rgba;

  /// Whether the cloud is a width x height grid with more than one row.
  bool IsOrganized() const { return height > 1; }
  /// Whether the cloud has one colour per point.
  bool HasColour() const { return !rgba.empty(); }
  /// The number of points, valid or not.
  std::size_t size() const { return points.size(); }
};

/// Whether a point is valid: all three coordinates finite (invalid returns are NaN).
inline bool IsValidPoint(const Eigen::Vector3f& p) { return p.allFinite(); }

/// The number of valid points (see IsValidPoint).
std::size_t CountValidPoints(const PointCloud& cloud);

/// The axis-aligned bounds (m, in the cloud's frame) of the valid points; an empty box
/// (isEmpty() true) when there is none.
Eigen::AlignedBox3f ValidBounds(const PointCloud& cloud);

/// Checks the cloud's invariants: points.size() == width * height, and rgba empty or one per
/// point, a finite viewpoint with a unit-norm (to 1e-6) orientation.
/// @throws std::invalid_argument naming the field, value and broken rule.
void ValidatePointCloud(const PointCloud& cloud);

}  // namespace foothold
