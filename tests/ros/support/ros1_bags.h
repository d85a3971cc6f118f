// Test support built as C++17 (ROS 1's headers do not compile as C++20): writing bags with
// rosbag's own writer, and reading a topic's points with ROS's own PointCloud2 iterator, an
// independent check of the library's decoder. Plain types only (src/ros/ros1/ros1_bag.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ros/ros1/ros1_bag.h"

namespace foothold::test {

/// Writes a bag with rosbag::Bag: each entry is a cloud or a /tf or /tf_static message.
class Ros1BagWriter {
 public:
  /// compression: "none", "bz2" or "lz4".
  Ros1BagWriter(const std::string& path, const std::string& compression);
  ~Ros1BagWriter();
  Ros1BagWriter(const Ros1BagWriter&) = delete;
  Ros1BagWriter& operator=(const Ros1BagWriter&) = delete;
  void WriteCloud(const std::string& topic, const internal::ros1::Cloud& cloud);
  /// One tf2_msgs/TFMessage on /tf_static (when the transforms are static) or /tf.
  void WriteTransforms(const internal::ros1::Stamp& bag_time,
                       const std::vector<internal::ros1::Transform>& transforms);
  /// A std_msgs/String (a topic of another type).
  void WriteString(const std::string& topic, const internal::ros1::Stamp& bag_time,
                   const std::string& text);

 private:
  struct Impl;
  Impl* impl_;
};

/// The x, y, z of every point of each message of `topic`, read with
/// sensor_msgs::PointCloud2ConstIterator<float> (float32 x y z only).
std::vector<std::vector<std::array<float, 3>>> ReadXyzWithRosIterator(const std::string& path,
                                                                      const std::string& topic);

/// The whole message (layout and bytes) of each message of `topic`, read with rosbag.
std::vector<internal::ros1::Cloud> ReadRosClouds(const std::string& path, const std::string& topic);

}  // namespace foothold::test
