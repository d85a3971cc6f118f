// foothold_node's one doorway to roscpp. ROS 1's headers do not compile as C++20 (see
// src/ros/ros1/ros1_bag.h), so node_io.cpp is built as C++17 and this header, which the C++20
// side includes too, holds only plain types: clouds and transforms as src/ros/ros1/ros1_bag.h
// copies them out of their messages, and markers as plain lists.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ros/ros1/ros1_bag.h"

namespace foothold::node::ros1 {

using Cloud = foothold::internal::ros1::Cloud;
using Stamp = foothold::internal::ros1::Stamp;
using Transform = foothold::internal::ros1::Transform;

/// One visualization_msgs/Marker of a MarkerArray.
struct Marker {
  std::string ns;
  bool spheres = false;     ///< SPHERE_LIST (else TRIANGLE_LIST).
  std::vector<double> xyz;  ///< Points, 3 values each (m).
  double diameter_m = 0.0;  ///< A sphere list's sphere diameter.
  float rgba[4] = {0, 0, 0, 1};
};

/// The node's ROS side: ros::init, its private parameters, one PointCloud2 subscriber, a tf2
/// buffer with its listener, the markers' publisher (~markers) and the latched map (~map).
class NodeIo {
 public:
  /// ros::init with `name`; removes the ROS remapping arguments from argv.
  NodeIo(int& argc, char** argv, const std::string& name);
  ~NodeIo();
  NodeIo(const NodeIo&) = delete;
  NodeIo& operator=(const NodeIo&) = delete;

  /// The private parameter ~name, when it is set and of that type (else `value` is unchanged
  /// and the result false; `type_error` says so when it is set with another type).
  bool Param(const std::string& name, std::string* value, std::string* type_error) const;
  bool Param(const std::string& name, int* value, std::string* type_error) const;
  bool Param(const std::string& name, double* value, std::string* type_error) const;

  /// Subscribes to `topic` (resolved in the node's namespace: remap it); `on_cloud` runs on the
  /// spinner's thread, and should only hand the cloud over.
  void Subscribe(const std::string& topic, std::function<void(Cloud&&)> on_cloud);
  /// The resolved name of a topic (for messages).
  std::string Resolve(const std::string& topic) const;

  /// X_target,source at `stamp` from tf, waiting up to `timeout_s` for it: true and `out`, or
  /// false and tf2's reason in `error`.
  bool Lookup(const std::string& target, const std::string& source, const Stamp& stamp,
              double timeout_s, Transform* out, std::string* error) const;

  /// Publishes the markers (ids 0, 1, ... in order, ADD) on ~markers.
  void PublishMarkers(const std::string& frame_id, const Stamp& stamp,
                      const std::vector<Marker>& markers);
  /// Publishes `text` on the latched ~map.
  void PublishMap(const std::string& text);

  void Info(const std::string& message) const;
  void Warn(const std::string& message) const;
  void Error(const std::string& message) const;

  /// Runs the callbacks until the node is shut down (Ctrl-C, rosnode kill); then ok() is false.
  void Spin();
  bool ok() const;
  /// Asks the node to shut down (Spin returns).
  void Shutdown();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foothold::node::ros1
