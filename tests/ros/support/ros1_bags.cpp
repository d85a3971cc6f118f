#include "ros/support/ros1_bags.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include "ros/ros1/ros1_messages.h"

namespace foothold::test {

struct Ros1BagWriter::Impl {
  rosbag::Bag bag;
};

Ros1BagWriter::Ros1BagWriter(const std::string& path, const std::string& compression)
    : impl_(new Impl) {
  impl_->bag.open(path, rosbag::bagmode::Write);
  impl_->bag.setCompression(compression == "lz4"   ? rosbag::compression::LZ4
                            : compression == "bz2" ? rosbag::compression::BZ2
                                                   : rosbag::compression::Uncompressed);
}

Ros1BagWriter::~Ros1BagWriter() {
  impl_->bag.close();
  delete impl_;
}

void Ros1BagWriter::WriteCloud(const std::string& topic, const internal::ros1::Cloud& c) {
  impl_->bag.write(topic, internal::ros1::ToRosTime(c.bag_time), internal::ros1::ToMessage(c));
}

void Ros1BagWriter::WriteTransforms(const internal::ros1::Stamp& bag_time,
                                    const std::vector<internal::ros1::Transform>& transforms) {
  tf2_msgs::TFMessage msg;
  bool is_static = false;
  for (const internal::ros1::Transform& t : transforms) {
    msg.transforms.push_back(internal::ros1::ToMessage(t));
    is_static = t.is_static;
  }
  impl_->bag.write(is_static ? "/tf_static" : "/tf", internal::ros1::ToRosTime(bag_time), msg);
}

void Ros1BagWriter::WriteString(const std::string& topic, const internal::ros1::Stamp& bag_time,
                                const std::string& text) {
  std_msgs::String msg;
  msg.data = text;
  impl_->bag.write(topic, internal::ros1::ToRosTime(bag_time), msg);
}

std::vector<std::vector<std::array<float, 3>>> ReadXyzWithRosIterator(const std::string& path,
                                                                      const std::string& topic) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::vector<std::vector<std::array<float, 3>>> out;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topic))) {
    const sensor_msgs::PointCloud2::ConstPtr msg = m.instantiate<sensor_msgs::PointCloud2>();
    std::vector<std::array<float, 3>> points;
    sensor_msgs::PointCloud2ConstIterator<float> x(*msg, "x"), y(*msg, "y"), z(*msg, "z");
    for (; x != x.end(); ++x, ++y, ++z) points.push_back({*x, *y, *z});
    out.push_back(points);
  }
  return out;
}

std::vector<internal::ros1::Cloud> ReadRosClouds(const std::string& path,
                                                 const std::string& topic) {
  const internal::ros1::Bag bag(path);
  std::vector<internal::ros1::Cloud> out;
  bag.ForEachCloud(
      topic, [](std::size_t) { return true; },
      [&out](std::size_t, internal::ros1::Cloud& c) { out.push_back(c); });
  return out;
}

}  // namespace foothold::test
