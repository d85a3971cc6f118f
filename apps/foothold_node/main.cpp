// foothold_node: foothold beside a robot's other ROS 1 nodes. It subscribes to a PointCloud2
// topic (~cloud_topic, default "points": remap it), takes each cloud's pose in ~world_frame from
// tf when one is set, runs the pipeline on every ~every-th cloud (or grows one map over them,
// ~mode map) and publishes
//   ~markers  visualization_msgs/MarkerArray: patches, soles and contact points, in the colours
//             of foothold's viewer (view/map_markers.h), in the map's frame;
//   ~map      std_msgs/String, latched: the map file's JSON (frame_processor.h).
// One worker runs the pipeline; a cloud that arrives while it works waits in a mailbox of one
// (cloud_mailbox.h), and a newer cloud replaces it: the node drops clouds rather than queue
// them when it is slower than the sensor, and says how many it dropped. docs/ros.md has the
// parameters and a launch file.

#include <chrono>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cloud_mailbox.h"
#include "foothold/cloud/point_cloud2.h"
#include "frame_processor.h"
#include "node_options.h"
#include "ros/ros1_convert.h"
#include "ros1/node_io.h"

namespace foothold::node {
namespace {

// The parameter server through NodeIo, its type errors thrown.
class RosParams : public NodeParams {
 public:
  explicit RosParams(const ros1::NodeIo& io) : io_(io) {}
  bool Get(const std::string& name, std::string* value) const override { return Read(name, value); }
  bool Get(const std::string& name, int* value) const override { return Read(name, value); }
  bool Get(const std::string& name, double* value) const override { return Read(name, value); }

 private:
  template <typename T>
  bool Read(const std::string& name, T* value) const {
    std::string error;
    const bool got = io_.Param(name, value, &error);
    if (!error.empty()) throw std::invalid_argument(error);
    return got;
  }
  const ros1::NodeIo& io_;
};

constexpr std::chrono::seconds kDropReportPeriod{10};

struct Received {
  ros1::Cloud cloud;
  std::size_t index = 0;
};

std::vector<ros1::Marker> ToRos(const std::vector<MapMarker>& markers) {
  std::vector<ros1::Marker> out;
  for (const MapMarker& m : markers) {
    ros1::Marker r;
    r.ns = m.ns;
    r.spheres = m.shape == MapMarkerShape::kSphereList;
    r.diameter_m = m.diameter_m;
    for (int c = 0; c < 4; ++c) r.rgba[c] = m.rgba[static_cast<std::size_t>(c)];
    r.xyz.reserve(3 * m.points_W.size());
    for (const Eigen::Vector3d& p : m.points_W) r.xyz.insert(r.xyz.end(), {p.x(), p.y(), p.z()});
    out.push_back(std::move(r));
  }
  return out;
}

// Takes clouds from the mailbox until it closes: decode, pose, process, publish.
void Work(ros1::NodeIo& io, FrameProcessor& processor, CloudMailbox<Received>& mailbox) {
  const NodeOptions& options = processor.options();
  std::size_t reported_drops = 0;
  std::chrono::steady_clock::time_point reported_at;
  while (std::optional<Received> item = mailbox.Take()) {
    if (!io.ok()) break;  // shutting down: the cloud still waiting is not worked on
    const ros1::Cloud& c = item->cloud;
    NodeCloud cloud;
    cloud.frame_id = c.frame_id;
    cloud.stamp = internal::ToBagStamp(c.stamp).ToString();
    cloud.index = item->index;
    try {
      cloud.cloud_S = DecodePointCloud2(internal::ToPointCloud2Message(c));
    } catch (const std::exception& e) {
      io.Warn("cloud " + std::to_string(item->index) + " skipped: " + e.what());
      continue;
    }
    if (!options.world_frame.empty()) {
      ros1::Transform X;
      std::string error;
      if (!io.Lookup(options.world_frame, c.frame_id, c.stamp, options.tf_timeout_s, &X, &error)) {
        io.Warn("cloud " + std::to_string(item->index) + " skipped: no pose of " + c.frame_id +
                " in " + options.world_frame + ": " + error);
        continue;
      }
      cloud.X_WS = internal::ToPose(X);
    }
    try {
      FrameOutput out = processor.Process(cloud);
      out.map["dropped"] = mailbox.dropped();
      io.PublishMarkers(out.map["frame_id"].get<std::string>(), c.stamp, ToRos(out.markers));
      io.PublishMap(out.map.dump());
      io.Info(out.summary);
      if (!out.warning.empty()) io.Warn(out.warning);
    } catch (const std::exception& e) {
      io.Warn("cloud " + std::to_string(item->index) + " skipped: " + e.what());
    }
    // The first drop is reported at once, later ones at most every kDropReportPeriod.
    const std::size_t dropped = mailbox.dropped();
    const auto now = std::chrono::steady_clock::now();
    if (dropped > reported_drops &&
        (reported_drops == 0 || now - reported_at >= kDropReportPeriod)) {
      io.Warn("dropped " + std::to_string(dropped) + " of " + std::to_string(mailbox.received()) +
              " clouds so far: the pipeline is slower than the sensor (raise ~every, or lower "
              "~seeds)");
      reported_drops = dropped;
      reported_at = now;
    }
  }
}

int Run(int argc, char** argv) {
  ros1::NodeIo io(argc, argv, "foothold");
  NodeOptions options;
  std::unique_ptr<FrameProcessor> processor;
  try {
    options = ReadNodeOptions(RosParams(io));
    processor = std::make_unique<FrameProcessor>(options);
  } catch (const std::exception& e) {
    io.Error(std::string("foothold_node: ") + e.what());
    return 2;
  }
  CloudMailbox<Received> mailbox;
  std::size_t received = 0;
  io.Subscribe(options.cloud_topic, [&](ros1::Cloud&& cloud) {
    const std::size_t index = received++;
    if (index % static_cast<std::size_t>(options.every) != 0) return;
    mailbox.Put({std::move(cloud), index});
  });
  io.Info("foothold_node: " + std::string(options.mode == NodeMode::kMap ? "map" : "frames") +
          " mode on " + io.Resolve(options.cloud_topic) + ", foot " + processor->foot() +
          (options.world_frame.empty() ? "" : ", world frame " + options.world_frame) +
          (options.every > 1 ? ", every " + std::to_string(options.every) + " clouds" : ""));
  std::thread worker([&] { Work(io, *processor, mailbox); });
  io.Spin();
  mailbox.Close();
  worker.join();
  return 0;
}

}  // namespace
}  // namespace foothold::node

int main(int argc, char** argv) { return foothold::node::Run(argc, argv); }
