#include "foothold/cloud/point_cloud2.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string_view>

#include "foothold/common/error.h"

namespace foothold {
namespace {

// Reads `size` bytes at `at` as an unsigned integer in the host's byte order, swapping them
// when the message's byte order is not the host's.
template <typename Unsigned>
Unsigned Load(const std::uint8_t* at, bool swap) {
  std::array<std::uint8_t, sizeof(Unsigned)> bytes;
  std::memcpy(bytes.data(), at, sizeof(Unsigned));
  if (swap) std::reverse(bytes.begin(), bytes.end());
  return std::bit_cast<Unsigned>(bytes);
}

// One element of the given datatype at `at`, as a double.
double ReadElement(const std::uint8_t* at, PointFieldType type, bool swap) {
  switch (type) {
    case PointFieldType::kInt8:
      return std::bit_cast<std::int8_t>(at[0]);
    case PointFieldType::kUint8:
      return at[0];
    case PointFieldType::kInt16:
      return std::bit_cast<std::int16_t>(Load<std::uint16_t>(at, swap));
    case PointFieldType::kUint16:
      return Load<std::uint16_t>(at, swap);
    case PointFieldType::kInt32:
      return std::bit_cast<std::int32_t>(Load<std::uint32_t>(at, swap));
    case PointFieldType::kUint32:
      return Load<std::uint32_t>(at, swap);
    case PointFieldType::kFloat32:
      return std::bit_cast<float>(Load<std::uint32_t>(at, swap));
    case PointFieldType::kFloat64:
      return std::bit_cast<double>(Load<std::uint64_t>(at, swap));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

char TypeLetter(PointFieldType type) {
  switch (type) {
    case PointFieldType::kFloat32:
    case PointFieldType::kFloat64:
      return 'F';
    case PointFieldType::kInt8:
    case PointFieldType::kInt16:
    case PointFieldType::kInt32:
      return 'I';
    default:
      return 'U';
  }
}

std::string FieldName(std::size_t i) { return "fields[" + std::to_string(i) + "]"; }

// Checks one field's datatype, count and extent against point_step.
void CheckField(const PointCloud2Field& field, std::size_t i, std::uint32_t point_step) {
  const int size = PointFieldSize(field.datatype);
  RequireValue(size > 0, FieldName(i) + ".datatype", static_cast<int>(field.datatype),
               "must be a sensor_msgs/PointField type, 1-8 (field \"" + field.name + "\")");
  RequireValue(field.count > 0, FieldName(i) + ".count", field.count,
               "must be > 0 (field \"" + field.name + "\")");
  const std::uint64_t end =
      std::uint64_t{field.offset} + std::uint64_t{field.count} * static_cast<std::uint64_t>(size);
  RequireValue(end <= point_step, FieldName(i) + ".offset", field.offset,
               "field \"" + field.name + "\" ends at byte " + std::to_string(end) +
                   ", beyond point_step = " + std::to_string(point_step));
}

}  // namespace

int PointFieldSize(std::uint8_t datatype) {
  switch (static_cast<PointFieldType>(datatype)) {
    case PointFieldType::kInt8:
    case PointFieldType::kUint8:
      return 1;
    case PointFieldType::kInt16:
    case PointFieldType::kUint16:
      return 2;
    case PointFieldType::kInt32:
    case PointFieldType::kUint32:
    case PointFieldType::kFloat32:
      return 4;
    case PointFieldType::kFloat64:
      return 8;
  }
  return 0;
}

PointCloud DecodePointCloud2(const PointCloud2Message& message) {
  PointCloud cloud;
  std::array<std::optional<std::size_t>, 3> xyz;
  std::optional<std::size_t> colour;
  for (std::size_t i = 0; i < message.fields.size(); ++i) {
    const PointCloud2Field& field = message.fields[i];
    CheckField(field, i, message.point_step);
    const auto type = static_cast<PointFieldType>(field.datatype);
    cloud.fields.push_back({field.name, TypeLetter(type), PointFieldSize(field.datatype),
                            static_cast<int>(field.count)});
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (field.name != std::string_view(&"xyz"[axis], 1)) continue;
      RequireValue(!xyz[axis].has_value(), FieldName(i) + ".name", field.name,
                   "given twice (also " + FieldName(xyz[axis].value_or(0)) + ")");
      xyz[axis] = i;
    }
    if ((field.name == "rgb" || field.name == "rgba") && !colour.has_value() &&
        (type == PointFieldType::kFloat32 || type == PointFieldType::kUint32)) {
      colour = i;
    }
  }
  for (std::size_t axis = 0; axis < 3; ++axis) {
    RequireValue(xyz[axis].has_value(), "fields", message.fields.size(),
                 std::string("has no \"") + "xyz"[axis] + "\" field (a cloud needs x, y and z)");
  }
  if (message.width == 0 || message.height == 0) {
    cloud.width = 0;
    cloud.height = 1;
    return cloud;
  }
  const std::uint64_t row_bytes = std::uint64_t{message.width} * message.point_step;
  RequireValue(message.row_step >= row_bytes, "row_step", message.row_step,
               "must be >= width * point_step = " + std::to_string(row_bytes));
  const std::uint64_t needed = std::uint64_t{message.height - 1} * message.row_step + row_bytes;
  RequireValue(message.data.size() >= needed, "data.size()", message.data.size(),
               "must be >= (height - 1) * row_step + width * point_step = " +
                   std::to_string(needed) + " bytes");

  const bool swap = message.is_bigendian != (std::endian::native == std::endian::big);
  const std::size_t n = std::size_t{message.width} * message.height;
  cloud.width = message.width;
  cloud.height = message.height;
  cloud.points.resize(n);
  if (colour.has_value()) cloud.rgba.resize(n);
  const float kNaN = std::numeric_limits<float>::quiet_NaN();
  const double kFloatMax = std::numeric_limits<float>::max();
  std::array<std::uint32_t, 3> offsets;
  std::array<PointFieldType, 3> types;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const PointCloud2Field& field = message.fields[*xyz[axis]];
    offsets[axis] = field.offset;
    types[axis] = static_cast<PointFieldType>(field.datatype);
  }
  for (std::uint32_t row = 0; row < message.height; ++row) {
    const std::uint8_t* row_data = message.data.data() + std::size_t{row} * message.row_step;
    for (std::uint32_t col = 0; col < message.width; ++col) {
      const std::uint8_t* point = row_data + std::size_t{col} * message.point_step;
      const std::size_t k = std::size_t{row} * message.width + col;
      Eigen::Vector3f& p = cloud.points[k];
      bool valid = true;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const double v = ReadElement(point + offsets[axis], types[axis], swap);
        valid = valid && std::isfinite(v) && std::abs(v) <= kFloatMax;
        p[static_cast<Eigen::Index>(axis)] = static_cast<float>(v);
      }
      if (!valid) p.setConstant(kNaN);
      if (colour.has_value()) {
        cloud.rgba[k] = Load<std::uint32_t>(point + message.fields[*colour].offset, swap);
      }
    }
  }
  return cloud;
}

}  // namespace foothold
