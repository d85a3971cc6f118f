#include "ros1/node_io.h"

#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2/exceptions.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <utility>

#include "ros/ros1/ros1_messages.h"

namespace foothold::node::ros1 {

namespace messages = foothold::internal::ros1;

struct NodeIo::Impl {
  Impl() : private_handle("~"), listener(buffer, handle) {}
  ros::NodeHandle handle;
  ros::NodeHandle private_handle;
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener;
  ros::Subscriber subscriber;
  ros::Publisher markers;
  ros::Publisher map;
};

namespace {

// roscpp's queue between its receiving thread and the callback, which only copies the message
// into the node's mailbox (the node's drop policy): a few, so that a burst is not dropped
// unseen while the spinner waits for a core.
constexpr std::uint32_t kSubscriberQueue = 4;

// ros::init takes argc by reference and keeps a copy of the node name; it must run before any
// NodeHandle, so before Impl is made.
void Init(int& argc, char** argv, const std::string& name) { ros::init(argc, argv, name); }

template <typename T>
bool GetParam(const ros::NodeHandle& handle, const std::string& name, T* value,
              std::string* type_error) {
  if (!handle.hasParam(name)) return false;
  T got;
  if (!handle.getParam(name, got)) {
    *type_error = "~" + name + " is set but is not of the type it must be";
    return false;
  }
  *value = got;
  return true;
}

}  // namespace

NodeIo::NodeIo(int& argc, char** argv, const std::string& name) {
  Init(argc, argv, name);
  impl_ = std::make_unique<Impl>();
  impl_->markers = impl_->private_handle.advertise<visualization_msgs::MarkerArray>("markers", 1);
  impl_->map = impl_->private_handle.advertise<std_msgs::String>("map", 1, /*latch=*/true);
}

NodeIo::~NodeIo() = default;

bool NodeIo::Param(const std::string& name, std::string* value, std::string* type_error) const {
  return GetParam(impl_->private_handle, name, value, type_error);
}
bool NodeIo::Param(const std::string& name, int* value, std::string* type_error) const {
  return GetParam(impl_->private_handle, name, value, type_error);
}
bool NodeIo::Param(const std::string& name, double* value, std::string* type_error) const {
  // An integer parameter (rosparam writes 2, not 2.0) is taken as a double too.
  int whole = 0;
  std::string ignored;
  if (GetParam(impl_->private_handle, name, &whole, &ignored)) {
    *value = whole;
    return true;
  }
  return GetParam(impl_->private_handle, name, value, type_error);
}

void NodeIo::Subscribe(const std::string& topic, std::function<void(Cloud&&)> on_cloud) {
  impl_->subscriber = impl_->handle.subscribe<sensor_msgs::PointCloud2>(
      topic, kSubscriberQueue,
      [on_cloud = std::move(on_cloud)](const sensor_msgs::PointCloud2ConstPtr& m) {
        on_cloud(messages::FromMessage(*m));
      });
}

std::string NodeIo::Resolve(const std::string& topic) const {
  return impl_->handle.resolveName(topic);
}

bool NodeIo::Lookup(const std::string& target, const std::string& source, const Stamp& stamp,
                    double timeout_s, Transform* out, std::string* error) const {
  try {
    *out = messages::FromMessage(
        impl_->buffer.lookupTransform(target, source, messages::ToRosTime(stamp),
                                      ros::Duration(timeout_s)),
        false);
    return true;
  } catch (const tf2::TransformException& e) {
    *error = e.what();
    return false;
  }
}

void NodeIo::PublishMarkers(const std::string& frame_id, const Stamp& stamp,
                            const std::vector<Marker>& markers) {
  visualization_msgs::MarkerArray array;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const Marker& in = markers[i];
    visualization_msgs::Marker m;
    m.header.frame_id = frame_id;
    m.header.stamp = messages::ToRosTime(stamp);
    m.ns = in.ns;
    m.id = static_cast<int>(i);
    m.type = in.spheres ? visualization_msgs::Marker::SPHERE_LIST
                        : visualization_msgs::Marker::TRIANGLE_LIST;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    const double scale = in.spheres ? in.diameter_m : 1.0;
    m.scale.x = m.scale.y = m.scale.z = scale;
    m.color.r = in.rgba[0];
    m.color.g = in.rgba[1];
    m.color.b = in.rgba[2];
    m.color.a = in.rgba[3];
    m.points.resize(in.xyz.size() / 3);
    for (std::size_t p = 0; p < m.points.size(); ++p) {
      m.points[p].x = in.xyz[3 * p];
      m.points[p].y = in.xyz[3 * p + 1];
      m.points[p].z = in.xyz[3 * p + 2];
    }
    array.markers.push_back(std::move(m));
  }
  impl_->markers.publish(array);
}

void NodeIo::PublishMap(const std::string& text) {
  std_msgs::String m;
  m.data = text;
  impl_->map.publish(m);
}

void NodeIo::Info(const std::string& message) const { ROS_INFO_STREAM(message); }
void NodeIo::Warn(const std::string& message) const { ROS_WARN_STREAM(message); }
void NodeIo::Error(const std::string& message) const { ROS_ERROR_STREAM(message); }

void NodeIo::Spin() { ros::spin(); }
bool NodeIo::ok() const { return ros::ok(); }
void NodeIo::Shutdown() { ros::shutdown(); }

}  // namespace foothold::node::ros1
