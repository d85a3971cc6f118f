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

}  // namespace foothold::internal
