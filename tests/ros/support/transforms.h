// Transforms for the bags the ROS tests write (C++20 side: foothold's Pose and Eigen).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "foothold/geometry/pose.h"
#include "ros/ros1/ros1_bag.h"

namespace foothold::test {

/// The stamp of a time t_s >= 0 (s), to the nearest nanosecond.
inline internal::ros1::Stamp StampAt(double t_s) {
  const double sec = std::floor(t_s);
  return {static_cast<std::uint32_t>(sec),
          static_cast<std::uint32_t>(std::llround((t_s - sec) * 1e9))};
}

/// X_parent,child as a /tf (or /tf_static) transform; `q` as given (not normalized).
inline internal::ros1::Transform TransformOf(const std::string& parent, const std::string& child,
                                             const internal::ros1::Stamp& stamp,
                                             const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                             bool is_static) {
  internal::ros1::Transform t;
  t.parent = parent;
  t.child = child;
  t.stamp = stamp;
  for (int i = 0; i < 3; ++i) t.translation[i] = p[i];
  t.rotation_xyzw[0] = q.x();
  t.rotation_xyzw[1] = q.y();
  t.rotation_xyzw[2] = q.z();
  t.rotation_xyzw[3] = q.w();
  t.is_static = is_static;
  return t;
}

inline internal::ros1::Transform TransformOf(const std::string& parent, const std::string& child,
                                             const internal::ros1::Stamp& stamp, const Pose& X,
                                             bool is_static) {
  return TransformOf(parent, child, stamp, X.t(), Eigen::Quaterniond(X.R()), is_static);
}

}  // namespace foothold::test
