// Opening a bag through the ROS 1 doorway (ros1/ros1_bag.h), its errors turned into foothold's
// (common/error.h).
#pragma once

#include <filesystem>
#include <functional>

#include <vector>

#include "foothold/cloud/point_cloud2.h"
#include "foothold/ros/bag_info.h"
#include "ros/ros1/ros1_bag.h"

namespace foothold::internal {

/// Runs `read` on the bag at `path`, opened for reading. A missing file and rosbag's errors
/// become foothold::ParseError naming the file.
void ReadBag(const std::filesystem::path& path, const std::function<void(const ros1::Bag&)>& read);

inline BagStamp ToBagStamp(const ros1::Stamp& s) { return {s.sec, s.nsec}; }

/// The message's fields as DecodePointCloud2 takes them.
std::vector<PointCloud2Field> ToPointCloud2Fields(const std::vector<ros1::Field>& fields);

/// The message's layout and bytes as DecodePointCloud2 takes them (a view of `cloud.data`).
PointCloud2Message ToPointCloud2Message(const ros1::Cloud& cloud);

}  // namespace foothold::internal
