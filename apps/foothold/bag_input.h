// The ROS 1 bag as a CLI input (foothold run / map / info BAG): --topic, --frames A:B, --every K
// and --world-frame, and the frames a bag gives, each with the sensor's pose when asked.
// bag_input_ros.cpp reads bags (foothold::ros); where foothold was built without ROS 1,
// bag_input_none.cpp says so for any .bag named.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "foothold/cloud/point_cloud.h"
#include "foothold/geometry/pose.h"

namespace foothold::cli {

/// Whether `path` names a ROS 1 bag (ends in .bag).
bool IsBagPath(const std::string& path);

/// What selects a bag's frames.
struct BagInput {
  std::string topic;        ///< A sensor_msgs/PointCloud2 topic.
  std::string frames;       ///< "A:B" (message indices, B excluded; either may be left out).
  std::size_t every = 1;    ///< Every K-th message of the range.
  std::string world_frame;  ///< When set, each frame's pose in it from the bag's tf.
};

/// Adds --topic, --frames and --every to `cmd`; --world-frame with `world_help` when not empty.
void AddBagOptions(CLI::App* cmd, BagInput* input, const std::string& world_help);

/// One frame of a bag.
struct BagFrame {
  std::size_t index = 0;  ///< The message's index on its topic.
  std::string stamp;      ///< Its header stamp, "sec.nnnnnnnnn".
  std::string frame_id;
  PointCloud cloud_S;        ///< In frame_id.
  std::optional<Pose> X_WS;  ///< The sensor in the world frame, when one was asked for.
};

/// What became of the messages.
struct BagCounts {
  std::size_t messages = 0;  ///< On the topic.
  std::size_t selected = 0;
  std::size_t used = 0;
  std::size_t bad_layout = 0;  ///< Skipped: not a cloud DecodePointCloud2 reads.
  std::size_t no_pose = 0;     ///< Skipped: no transform to the world frame at the stamp.
  std::string first_skip;      ///< Why the first skipped message was skipped.
};

/// How many frames the input selects from the bag (before any skip).
/// @throws CLI::ValidationError for a bad --frames; as ReadBagClouds for the bag.
std::size_t CountBagFrames(const std::string& path, const BagInput& input);

/// Visits each selected frame in bag order; skipped messages are counted, not visited.
/// @throws CLI::RequiredError without --topic; as ReadBagClouds and BagTransforms::Read.
BagCounts ForEachBagFrame(const std::string& path, const BagInput& input,
                          const std::function<void(BagFrame&)>& visit);

/// For `foothold map`: a bag whose clouds are not in one world frame needs --world-frame.
/// @throws CLI::ValidationError naming --world-frame, and the bag's tf frames, when the bag has
///     transforms and no world frame was given.
void RequireWorldFrameForPosedBag(const std::string& path, const BagInput& input);

/// The summary line of the counts, e.g. "used 3 of 4 messages on /points (1 skipped: no
/// pose in odom: ...)".
std::string DescribeBagCounts(const BagInput& input, const BagCounts& counts);

/// Prints what a bag holds (foothold info BAG), as text or JSON.
void PrintBagInfo(const std::string& path, bool json);

}  // namespace foothold::cli
