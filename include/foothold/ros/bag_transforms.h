// The transforms of a ROS 1 bag (its /tf and /tf_static tf2_msgs/TFMessage messages) in a tf2
// buffer that spans all their stamps: the sensor's pose at any message's stamp, as tf2 computes it
// (interpolated between the transforms around the stamp; static ones at any time).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foothold/geometry/pose.h"
#include "foothold/ros/bag_info.h"

namespace foothold {

/// A pose looked up, or why not.
struct PoseLookup {
  std::optional<Pose> X_TS;  ///< The pose of the source frame in the target frame.
  std::string error;         ///< tf2's reason when there is no pose.
};

/// A bag's transform tree.
class BagTransforms {
 public:
  /// Reads every /tf and /tf_static message of the bag at `path`.
  /// @throws foothold::ParseError as ReadBagInfo does.
  static BagTransforms Read(const std::filesystem::path& path);

  BagTransforms(BagTransforms&&) noexcept;
  BagTransforms& operator=(BagTransforms&&) noexcept;
  ~BagTransforms();

  /// The transforms read (one per TransformStamped of /tf and /tf_static).
  std::size_t size() const;
  bool empty() const { return size() == 0; }
  /// The transforms tf2 would refuse, not stored: an empty or leading-slash-only frame, a
  /// frame its own parent, a non-finite value, a quaternion not of unit norm (to 1e-5), and a
  /// second transform of one frame at one stamp (the first is kept). tf2 would print each one.
  std::size_t skipped() const;
  /// Every frame named in the transforms, sorted.
  std::vector<std::string> frames() const;
  /// X_TS, the pose of frame `source` in frame `target` at `stamp` (tf2's lookupTransform; a
  /// leading '/' of a frame name is ignored, as ROS 1 bags of old name frames "/odom").
  /// No pose (an unknown frame, frames not connected, a stamp outside the transforms' times) is
  /// a PoseLookup with tf2's reason, not an exception.
  PoseLookup Lookup(const std::string& target, const std::string& source,
                    const BagStamp& stamp) const;

 private:
  struct Impl;
  explicit BagTransforms(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace foothold
