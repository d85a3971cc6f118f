#include "foothold/ros/bag_info.h"

#include <cstdio>
#include <map>
#include <utility>

#include "ros/bag_file.h"
#include "ros/ros1_convert.h"

namespace foothold {

std::string BagStamp::ToString() const {
  char text[32];
  std::snprintf(text, sizeof(text), "%u.%09u", sec, nsec);
  return text;
}

BagInfo ReadBagInfo(const std::filesystem::path& path) {
  BagInfo info;
  info.path = path.string();
  internal::ReadBag(path, [&info](const internal::ros1::Bag& bag) {
    info.size_bytes = bag.size_bytes();
    info.version = bag.version();
    if (bag.messages() > 0) {
      info.start = internal::ToBagStamp(bag.begin_time());
      info.end = internal::ToBagStamp(bag.end_time());
    }
    std::map<std::string, BagTopicInfo> topics;
    for (const internal::ros1::Connection& c : bag.connections()) {
      topics[c.topic] = {c.topic, c.type, 0};
    }
    for (auto& [name, topic] : topics) {
      topic.messages = bag.Count(name);
      info.topics.push_back(topic);
      if (topic.type != "sensor_msgs/PointCloud2" || topic.messages == 0) continue;
      bag.ForEachCloud(
          name, [](std::size_t index) { return index == 0; },
          [&](std::size_t, internal::ros1::Cloud& c) {
            if (!c.instantiated) return;
            info.clouds.push_back({name, c.frame_id, c.width, c.height, c.point_step, c.row_step,
                                   c.is_bigendian, c.is_dense,
                                   internal::ToPointCloud2Fields(c.fields)});
          });
    }
    std::map<std::pair<std::string, std::string>, BagTransformInfo> edges;
    bag.ForEachTransform([&edges](const internal::ros1::Transform& t) {
      BagTransformInfo& e = edges[{t.parent, t.child}];
      e.parent = t.parent;
      e.child = t.child;
      e.is_static = e.is_static || t.is_static;
      ++e.messages;
    });
    for (auto& [key, edge] : edges) info.transforms.push_back(edge);
  });
  return info;
}

}  // namespace foothold
