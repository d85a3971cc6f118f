#include "ros/bag_file.h"

#include <system_error>

#include "foothold/common/error.h"

namespace foothold::internal {

void ReadBag(const std::filesystem::path& path, const std::function<void(const ros1::Bag&)>& read) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw ParseError(path.string() + ": no such file");
  }
  try {
    const ros1::Bag bag(path.string());
    read(bag);
  } catch (const ros1::BagError& e) {
    throw ParseError(path.string() + ": not a readable ROS 1 bag: " + e.what());
  }
}

std::vector<PointCloud2Field> ToPointCloud2Fields(const std::vector<ros1::Field>& fields) {
  std::vector<PointCloud2Field> out;
  out.reserve(fields.size());
  for (const ros1::Field& f : fields) out.push_back({f.name, f.offset, f.datatype, f.count});
  return out;
}

PointCloud2Message ToPointCloud2Message(const ros1::Cloud& cloud) {
  PointCloud2Message message;
  message.height = cloud.height;
  message.width = cloud.width;
  message.fields = ToPointCloud2Fields(cloud.fields);
  message.is_bigendian = cloud.is_bigendian;
  message.point_step = cloud.point_step;
  message.row_step = cloud.row_step;
  message.data = cloud.data;
  return message;
}

}  // namespace foothold::internal
