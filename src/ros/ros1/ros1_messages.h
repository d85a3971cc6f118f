// The plain types of ros1_bag.h to and from ROS 1's messages (internal, C++17 only: it includes
// ROS headers). Used by ros1_bag.cpp and by the tests' bag writer (tests/ros/support/).
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <sensor_msgs/PointCloud2.h>

#include "ros1_bag.h"

namespace foothold::internal::ros1 {

inline Stamp FromRosTime(const ros::Time& t) { return {t.sec, t.nsec}; }

inline ros::Time ToRosTime(const Stamp& s) { return ros::Time(s.sec, s.nsec); }

/// A TransformStamped as a Transform (is_static as given: the topic says it, not the message).
inline Transform FromMessage(const geometry_msgs::TransformStamped& m, bool is_static) {
  Transform t;
  t.parent = m.header.frame_id;
  t.child = m.child_frame_id;
  t.stamp = FromRosTime(m.header.stamp);
  t.translation[0] = m.transform.translation.x;
  t.translation[1] = m.transform.translation.y;
  t.translation[2] = m.transform.translation.z;
  t.rotation_xyzw[0] = m.transform.rotation.x;
  t.rotation_xyzw[1] = m.transform.rotation.y;
  t.rotation_xyzw[2] = m.transform.rotation.z;
  t.rotation_xyzw[3] = m.transform.rotation.w;
  t.is_static = is_static;
  return t;
}

inline geometry_msgs::TransformStamped ToMessage(const Transform& t) {
  geometry_msgs::TransformStamped m;
  m.header.frame_id = t.parent;
  m.header.stamp = ToRosTime(t.stamp);
  m.child_frame_id = t.child;
  m.transform.translation.x = t.translation[0];
  m.transform.translation.y = t.translation[1];
  m.transform.translation.z = t.translation[2];
  m.transform.rotation.x = t.rotation_xyzw[0];
  m.transform.rotation.y = t.rotation_xyzw[1];
  m.transform.rotation.z = t.rotation_xyzw[2];
  m.transform.rotation.w = t.rotation_xyzw[3];
  return m;
}

/// A PointCloud2 as a Cloud (instantiated; bag_time and md5sum are the bag's, not the message's).
inline Cloud FromMessage(const sensor_msgs::PointCloud2& m) {
  Cloud c;
  c.instantiated = true;
  c.stamp = FromRosTime(m.header.stamp);
  c.frame_id = m.header.frame_id;
  c.height = m.height;
  c.width = m.width;
  for (const sensor_msgs::PointField& f : m.fields) {
    c.fields.push_back({f.name, f.offset, f.datatype, f.count});
  }
  c.is_bigendian = m.is_bigendian != 0;
  c.is_dense = m.is_dense != 0;
  c.point_step = m.point_step;
  c.row_step = m.row_step;
  c.data = m.data;
  return c;
}

inline sensor_msgs::PointCloud2 ToMessage(const Cloud& c) {
  sensor_msgs::PointCloud2 m;
  m.header.stamp = ToRosTime(c.stamp);
  m.header.frame_id = c.frame_id;
  m.height = c.height;
  m.width = c.width;
  for (const Field& f : c.fields) {
    sensor_msgs::PointField field;
    field.name = f.name;
    field.offset = f.offset;
    field.datatype = f.datatype;
    field.count = f.count;
    m.fields.push_back(field);
  }
  m.is_bigendian = c.is_bigendian;
  m.is_dense = c.is_dense;
  m.point_step = c.point_step;
  m.row_step = c.row_step;
  m.data = c.data;
  return m;
}

}  // namespace foothold::internal::ros1
