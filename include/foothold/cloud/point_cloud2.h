// sensor_msgs/PointCloud2 decoding: the message's fields and bytes into a PointCloud, without ROS.
//
// A PointCloud2 describes its points by a list of fields (name, byte offset in the point,
// datatype, count), a point_step (bytes per point), a row_step (bytes per row), height x width
// points and an endianness flag. This decoder takes any layout the message allows: x, y and z of
// any of the eight datatypes at any offsets, padding, other fields, organized (height > 1) or
// not, NaN points, either endianness. It is written here rather than taken from ROS's
// sensor_msgs::PointCloud2ConstIterator because that iterator reads one fixed C++ type per
// field (a float64 x read as float gives garbage) and knows nothing of byte order, and because
// the library must read bags' clouds without linking ROS (tests/ros/ checks it against the
// iterator on real messages).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "foothold/cloud/point_cloud.h"

namespace foothold {

/// sensor_msgs/PointField datatype codes.
enum class PointFieldType : std::uint8_t {
  kInt8 = 1,
  kUint8 = 2,
  kInt16 = 3,
  kUint16 = 4,
  kInt32 = 5,
  kUint32 = 6,
  kFloat32 = 7,
  kFloat64 = 8,
};

/// One sensor_msgs/PointField.
struct PointCloud2Field {
  std::string name;
  std::uint32_t offset = 0;   ///< Bytes from the start of the point.
  std::uint8_t datatype = 7;  ///< A PointFieldType code (7: float32).
  std::uint32_t count = 1;    ///< Elements of the field.
};

/// A sensor_msgs/PointCloud2 message's layout and data (a view: `data` is not owned).
struct PointCloud2Message {
  std::uint32_t height = 1;  ///< Rows; 1 for an unorganized cloud.
  std::uint32_t width = 0;   ///< Points per row.
  std::vector<PointCloud2Field> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0;  ///< Bytes per point.
  std::uint32_t row_step = 0;    ///< Bytes per row.
  std::span<const std::uint8_t> data;
};

/// The size in bytes of one element of a PointFieldType code; 0 for a code that is not one.
int PointFieldSize(std::uint8_t datatype);

/// The cloud the message holds, in the message's frame: height x width points, row-major.
///  - x, y, z are read from the fields of those names (their first element), of any datatype,
///    converted to float; a point with a coordinate that is NaN, infinite or beyond the float
///    range is invalid (all three coordinates NaN), so an organized cloud keeps its grid.
///  - An `rgb` or `rgba` field of 4 bytes (float32 or uint32, as PCL writes it) becomes the
///    colour, bit for bit (point_cloud.h's packing).
///  - `fields` lists every field in message order (type 'F', 'I' or 'U', size, count).
///  - No viewpoint (has_viewpoint false): the sensor is at the frame's origin.
///  - An empty message (width or height 0) gives an empty cloud (width 0, height 1).
/// @throws std::invalid_argument naming the field and the broken rule: no x, y or z field, or one
///     given twice; a datatype that is not 1-8; a count of 0; a field that ends beyond
///     point_step; a row_step below width * point_step; data shorter than
///     (height - 1) * row_step + width * point_step.
PointCloud DecodePointCloud2(const PointCloud2Message& message);

}  // namespace foothold
