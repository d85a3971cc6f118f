#include "foothold/ros/bag_clouds.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "foothold/cloud/point_cloud2.h"
#include "foothold/common/error.h"
#include "ros/bag_file.h"
#include "ros/ros1_convert.h"

namespace foothold {

std::size_t BagSelection::Count(std::size_t messages) const {
  const std::size_t end = std::min(last, messages);
  return end <= first ? 0 : (end - first + every - 1) / every;
}

void BagSelection::Validate() const {
  RequireValue(every >= 1, "BagSelection.every", every, "must be >= 1");
  RequireValue(last > first, "BagSelection.last", last,
               "must be > first = " + std::to_string(first));
}

namespace {

// Checks that `topic` is a sensor_msgs/PointCloud2 topic of the bag.
void CheckCloudTopic(const internal::ros1::Bag& bag, const std::string& topic,
                     const std::filesystem::path& path) {
  std::string type;
  std::set<std::string> clouds;
  for (const internal::ros1::Connection& c : bag.connections()) {
    if (c.topic == topic) type = c.type;
    if (c.type == "sensor_msgs/PointCloud2") clouds.insert(c.topic);
  }
  if (type.empty()) {
    std::string names;
    for (const std::string& name : clouds) names += (names.empty() ? "" : ", ") + name;
    ThrowInvalid("topic", topic,
                 "not in " + path.string() + " (its sensor_msgs/PointCloud2 topics: " +
                     (names.empty() ? "none" : names) + ")");
  }
  RequireValue(type == "sensor_msgs/PointCloud2", "topic", topic,
               "is of type " + type + ", not sensor_msgs/PointCloud2");
}

}  // namespace

std::size_t CountBagClouds(const std::filesystem::path& path, const std::string& topic) {
  std::size_t messages = 0;
  internal::ReadBag(path, [&](const internal::ros1::Bag& bag) {
    CheckCloudTopic(bag, topic, path);
    messages = bag.Count(topic);
  });
  return messages;
}

std::size_t ReadBagClouds(const std::filesystem::path& path, const std::string& topic,
                          const BagSelection& selection,
                          const std::function<void(BagCloud&)>& visit) {
  selection.Validate();
  std::size_t messages = 0;
  internal::ReadBag(path, [&](const internal::ros1::Bag& bag) {
    CheckCloudTopic(bag, topic, path);
    messages = bag.Count(topic);
    bag.ForEachCloud(
        topic, [&selection](std::size_t index) { return selection.Selects(index); },
        [&](std::size_t index, internal::ros1::Cloud& c) {
          BagCloud cloud;
          cloud.index = index;
          cloud.bag_time = internal::ToBagStamp(c.bag_time);
          if (!c.instantiated) {
            cloud.skip_reason = "not a sensor_msgs/PointCloud2 (md5 " + c.md5sum + ")";
            visit(cloud);
            return;
          }
          cloud.stamp = internal::ToBagStamp(c.stamp);
          cloud.frame_id = c.frame_id;
          try {
            cloud.cloud_S = DecodePointCloud2(internal::ToPointCloud2Message(c));
          } catch (const std::invalid_argument& e) {
            cloud.skip_reason = e.what();
          }
          visit(cloud);
        });
  });
  return messages;
}

}  // namespace foothold
