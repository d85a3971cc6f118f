// The sensor_msgs/PointCloud2 messages of one topic of a ROS 1 bag, as clouds, one at a time.
// Read with ROS's own bag library (rosbag_storage: every compression and version 2.0 layout it
// reads), decoded by DecodePointCloud2 (cloud/point_cloud2.h).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "foothold/cloud/point_cloud.h"
#include "foothold/ros/bag_info.h"

namespace foothold {

/// Which messages of the topic to read: index first, first + every, ... below last (indices
/// count the topic's messages in bag order from 0, as Python's range(first, last, every)).
struct BagSelection {
  std::size_t first = 0;
  std::size_t last = std::numeric_limits<std::size_t>::max();
  std::size_t every = 1;  ///< >= 1.
  /// Whether message `index` is selected.
  bool Selects(std::size_t index) const {
    return index >= first && index < last && (index - first) % every == 0;
  }
  /// How many of `messages` messages are selected.
  std::size_t Count(std::size_t messages) const;
  /// @throws std::invalid_argument naming the field: every == 0, or last <= first.
  void Validate() const;
};

/// One selected message.
struct BagCloud {
  std::size_t index = 0;  ///< The message's index on its topic (0-based, bag order).
  BagStamp stamp;         ///< Its header stamp (when the sensor saw it).
  BagStamp bag_time;      ///< When it was recorded.
  std::string frame_id;   ///< Its header frame: the sensor frame S of the points.
  /// The cloud in frame_id; empty when the message cannot be decoded (then `skip_reason`).
  std::optional<PointCloud> cloud_S;
  std::string skip_reason;
};

/// The number of messages on `topic` (read from the bag's index, no message is decoded).
/// @throws as ReadBagClouds does for the file and the topic.
std::size_t CountBagClouds(const std::filesystem::path& path, const std::string& topic);

/// Calls `visit` with each selected PointCloud2 message of `topic`, in bag order, one at a time
/// (a bag of many frames is never held in memory); returns the topic's message count.
/// A message whose layout DecodePointCloud2 rejects (no x/y/z field, data too short, ...) is
/// visited with no cloud and its reason, for the caller to count.
/// @throws foothold::ParseError naming the file as ReadBagInfo does;
///     std::invalid_argument when `topic` is not in the bag (the message lists its PointCloud2
///     topics) or is not of type sensor_msgs/PointCloud2, or when `selection` is invalid.
std::size_t ReadBagClouds(const std::filesystem::path& path, const std::string& topic,
                          const BagSelection& selection,
                          const std::function<void(BagCloud&)>& visit);

}  // namespace foothold
