// Opening a bag through the ROS 1 doorway (ros1/ros1_bag.h), its errors turned into foothold's
// (common/error.h).
#pragma once

#include <filesystem>
#include <functional>

#include "ros/ros1/ros1_bag.h"

namespace foothold::internal {

/// Runs `read` on the bag at `path`, opened for reading. A missing file and rosbag's errors
/// become foothold::ParseError naming the file.
void ReadBag(const std::filesystem::path& path, const std::function<void(const ros1::Bag&)>& read);

}  // namespace foothold::internal
