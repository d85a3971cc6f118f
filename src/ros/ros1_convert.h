// The ROS 1 doorway's plain types (ros1/ros1_bag.h) as foothold's: stamps, clouds for
// DecodePointCloud2 and transforms as poses. Used by the bag readers and by foothold_node.
#pragma once

#include <vector>

#include "foothold/cloud/point_cloud2.h"
#include "foothold/geometry/pose.h"
#include "foothold/ros/bag_info.h"
#include "ros/ros1/ros1_bag.h"

namespace foothold::internal {

inline BagStamp ToBagStamp(const ros1::Stamp& s) { return {s.sec, s.nsec}; }

/// The message's fields as DecodePointCloud2 takes them.
std::vector<PointCloud2Field> ToPointCloud2Fields(const std::vector<ros1::Field>& fields);

/// The message's layout and bytes as DecodePointCloud2 takes them (a view of `cloud.data`).
PointCloud2Message ToPointCloud2Message(const ros1::Cloud& cloud);

/// X_parent,child of the transform; its quaternion is normalized (tf2 stores those within 1e-5
/// of unit length).
Pose ToPose(const ros1::Transform& t);

}  // namespace foothold::internal
