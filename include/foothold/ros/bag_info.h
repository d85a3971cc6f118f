// What a ROS 1 bag holds: its topics with their types and message counts, the transforms in its
// /tf and /tf_static, and the layout of its PointCloud2 topics (foothold info BAG).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "foothold/cloud/point_cloud2.h"

namespace foothold {

/// A ROS time: seconds and nanoseconds since the epoch (a header stamp or a bag time).
struct BagStamp {
  std::uint32_t sec = 0;
  std::uint32_t nsec = 0;  ///< 0 to 999 999 999.
  /// The time in seconds (double: about 0.2 us resolution today).
  double seconds() const { return sec + 1e-9 * nsec; }
  /// "sec.nnnnnnnnn", exact (the {stamp} of output file names).
  std::string ToString() const;
  friend bool operator==(const BagStamp&, const BagStamp&) = default;
};

/// One topic of a bag.
struct BagTopicInfo {
  std::string name;
  std::string type;  ///< e.g. "sensor_msgs/PointCloud2".
  std::size_t messages = 0;
};

/// One parent -> child transform of the bag's /tf (or /tf_static) messages.
struct BagTransformInfo {
  std::string parent;
  std::string child;
  bool is_static = false;  ///< From /tf_static.
  std::size_t messages = 0;
};

/// The layout of the first message of a PointCloud2 topic.
struct BagCloudLayout {
  std::string topic;
  std::string frame_id;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t point_step = 0;
  std::uint32_t row_step = 0;
  bool is_bigendian = false;
  bool is_dense = false;
  std::vector<PointCloud2Field> fields;
};

/// A bag's contents.
struct BagInfo {
  std::string path;
  std::uint64_t size_bytes = 0;
  std::uint32_t version = 0;                 ///< 200 for format 2.0.
  BagStamp start;                            ///< The bag time of its first message.
  BagStamp end;                              ///< ... and of its last.
  std::vector<BagTopicInfo> topics;          ///< By topic name.
  std::vector<BagTransformInfo> transforms;  ///< By parent, then child.
  std::vector<BagCloudLayout> clouds;        ///< One per PointCloud2 topic with messages.
};

/// Reads what the bag at `path` holds (its index, the /tf and /tf_static messages, and the first
/// message of each PointCloud2 topic).
/// @throws foothold::ParseError naming the file: missing, not a bag, unreadable or corrupt
///     (rosbag's own message says which).
BagInfo ReadBagInfo(const std::filesystem::path& path);

}  // namespace foothold
