// C++17 (see ros1_bag.h): rosbag_storage and tf2 behind plain types.
#include "ros1_bag.h"
#include "ros1_messages.h"

#include <exception>

#include <ros/exception.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

namespace foothold::internal::ros1 {
namespace {

// Runs `f`, turning rosbag's and ROS's exceptions into BagError.
template <typename F>
auto Guarded(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const ros::Exception& e) {
    throw BagError(e.what());
  }
}

}  // namespace

struct Bag::Impl {
  rosbag::Bag bag;
};

Bag::Bag(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Guarded([&] { impl_->bag.open(path, rosbag::bagmode::Read); });
}

Bag::~Bag() = default;

std::uint64_t Bag::size_bytes() const { return impl_->bag.getSize(); }

std::uint32_t Bag::version() const {
  return 100 * impl_->bag.getMajorVersion() + impl_->bag.getMinorVersion();
}

std::size_t Bag::messages() const {
  return Guarded([&] { return static_cast<std::size_t>(rosbag::View(impl_->bag).size()); });
}

Stamp Bag::begin_time() const {
  return Guarded([&] { return FromRosTime(rosbag::View(impl_->bag).getBeginTime()); });
}

Stamp Bag::end_time() const {
  return Guarded([&] { return FromRosTime(rosbag::View(impl_->bag).getEndTime()); });
}

std::vector<Connection> Bag::connections() const {
  return Guarded([&] {
    std::vector<Connection> out;
    for (const rosbag::ConnectionInfo* c : rosbag::View(impl_->bag).getConnections()) {
      out.push_back({c->topic, c->datatype});
    }
    return out;
  });
}

std::size_t Bag::Count(const std::string& topic) const {
  return Guarded([&] {
    return static_cast<std::size_t>(rosbag::View(impl_->bag, rosbag::TopicQuery(topic)).size());
  });
}

void Bag::ForEachCloud(const std::string& topic, const std::function<bool(std::size_t)>& want,
                       const std::function<void(std::size_t, Cloud&)>& visit) const {
  Guarded([&] {
    std::size_t index = 0;
    for (const rosbag::MessageInstance& m : rosbag::View(impl_->bag, rosbag::TopicQuery(topic))) {
      const std::size_t k = index++;
      if (!want(k)) continue;
      const sensor_msgs::PointCloud2::ConstPtr msg = m.instantiate<sensor_msgs::PointCloud2>();
      Cloud cloud = msg != nullptr ? FromMessage(*msg) : Cloud();
      cloud.bag_time = FromRosTime(m.getTime());
      cloud.md5sum = m.getMD5Sum();
      visit(k, cloud);
    }
  });
}

void Bag::ForEachTransform(const std::function<void(const Transform&)>& visit) const {
  Guarded([&] {
    for (const char* topic : {"/tf_static", "/tf"}) {
      const bool is_static = std::string(topic) == "/tf_static";
      for (const rosbag::MessageInstance& m : rosbag::View(impl_->bag, rosbag::TopicQuery(topic))) {
        const tf2_msgs::TFMessage::ConstPtr msg = m.instantiate<tf2_msgs::TFMessage>();
        if (msg == nullptr) continue;
        for (const geometry_msgs::TransformStamped& t : msg->transforms) {
          visit(FromMessage(t, is_static));
        }
      }
    }
  });
}

struct TfBuffer::Impl {
  explicit Impl(double cache_s) : buffer(ros::Duration(cache_s)) {}
  tf2::BufferCore buffer;
};

TfBuffer::TfBuffer(double cache_s) : impl_(std::make_unique<Impl>(cache_s)) {}

TfBuffer::~TfBuffer() = default;

bool TfBuffer::Set(const Transform& t) {
  return impl_->buffer.setTransform(ToMessage(t), "bag", t.is_static);
}

bool TfBuffer::Lookup(const std::string& target, const std::string& source, const Stamp& stamp,
                      Transform* out, std::string* error) const {
  try {
    *out = FromMessage(impl_->buffer.lookupTransform(target, source, ToRosTime(stamp)), false);
    return true;
  } catch (const tf2::TransformException& e) {
    *error = e.what();
    return false;
  }
}

}  // namespace foothold::internal::ros1
