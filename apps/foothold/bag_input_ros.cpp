// foothold built with ROS 1: bags through foothold::ros (ros/bag_*.h).
#include <charconv>
#include <cstdio>
#include <iostream>
#include <limits>

#include <nlohmann/json.hpp>

#include "bag_input.h"
#include "foothold/ros/bag_clouds.h"
#include "foothold/ros/bag_info.h"
#include "foothold/ros/bag_transforms.h"

namespace foothold::cli {
namespace {

// --frames "A:B" (either side may be empty) into a selection with --every.
BagSelection Selection(const BagInput& input) {
  BagSelection s;
  s.every = input.every;
  if (input.frames.empty()) return s;
  const std::size_t colon = input.frames.find(':');
  auto bad = [&input] {
    return CLI::ValidationError("--frames", "\"" + input.frames +
                                                "\": must be A:B, message indices from 0 (B "
                                                "excluded), e.g. 10:20, :5 or 30:");
  };
  if (colon == std::string::npos) throw bad();
  auto number = [&bad](std::string_view text, std::size_t fallback) {
    if (text.empty()) return fallback;
    std::size_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) throw bad();
    return value;
  };
  const std::string_view text(input.frames);
  s.first = number(text.substr(0, colon), 0);
  s.last = number(text.substr(colon + 1), std::numeric_limits<std::size_t>::max());
  if (s.last <= s.first) {
    throw CLI::ValidationError("--frames", "\"" + input.frames + "\": B must be greater than A");
  }
  return s;
}

void RequireTopic(const BagInput& input) {
  if (input.topic.empty()) {
    throw CLI::RequiredError("--topic (a bag's sensor_msgs/PointCloud2 topic)");
  }
}

}  // namespace

std::size_t CountBagFrames(const std::string& path, const BagInput& input) {
  RequireTopic(input);
  return Selection(input).Count(CountBagClouds(path, input.topic));
}

BagCounts ForEachBagFrame(const std::string& path, const BagInput& input,
                          const std::function<void(BagFrame&)>& visit) {
  RequireTopic(input);
  const BagSelection selection = Selection(input);
  std::optional<BagTransforms> tf;
  if (!input.world_frame.empty()) tf = BagTransforms::Read(path);
  BagCounts counts;
  auto skip = [&counts](std::size_t* count, const BagCloud& c, const std::string& why) {
    ++*count;
    if (counts.first_skip.empty()) {
      counts.first_skip = "message " + std::to_string(c.index) + ": " + why;
    }
  };
  counts.messages = ReadBagClouds(path, input.topic, selection, [&](BagCloud& c) {
    ++counts.selected;
    if (!c.cloud_S.has_value()) return skip(&counts.bad_layout, c, c.skip_reason);
    BagFrame frame;
    if (tf.has_value()) {
      const PoseLookup lookup = tf->Lookup(input.world_frame, c.frame_id, c.stamp);
      if (!lookup.X_TS.has_value()) {
        return skip(&counts.no_pose, c, "no pose in " + input.world_frame + ": " + lookup.error);
      }
      frame.X_WS = lookup.X_TS;
    }
    ++counts.used;
    frame.index = c.index;
    frame.stamp = c.stamp.ToString();
    frame.frame_id = c.frame_id;
    frame.cloud_S = std::move(*c.cloud_S);
    visit(frame);
  });
  return counts;
}

void RequireWorldFrameForPosedBag(const std::string& path, const BagInput& input) {
  if (!input.world_frame.empty()) return;
  const BagTransforms tf = BagTransforms::Read(path);
  if (tf.empty()) return;
  std::string frames;
  for (const std::string& f : tf.frames()) frames += (frames.empty() ? "" : ", ") + f;
  throw CLI::ValidationError("--world-frame", path + " has transforms (frames " + frames +
                                                  "): name the world frame its clouds are "
                                                  "posed in, e.g. --world-frame odom");
}

void PrintBagInfo(const std::string& path, bool json) {
  const BagInfo info = ReadBagInfo(path);
  if (json) {
    nlohmann::ordered_json j;
    j["file"] = info.path;
    j["format"] = "rosbag";
    j["version"] = std::to_string(info.version / 100) + "." + std::to_string(info.version % 100);
    j["size_bytes"] = info.size_bytes;
    j["start"] = info.start.ToString();
    j["end"] = info.end.ToString();
    j["topics"] = nlohmann::ordered_json::array();
    for (const BagTopicInfo& t : info.topics) {
      j["topics"].push_back({{"name", t.name}, {"type", t.type}, {"messages", t.messages}});
    }
    j["transforms"] = nlohmann::ordered_json::array();
    for (const BagTransformInfo& t : info.transforms) {
      j["transforms"].push_back({{"parent", t.parent},
                                 {"child", t.child},
                                 {"static", t.is_static},
                                 {"messages", t.messages}});
    }
    j["clouds"] = nlohmann::ordered_json::array();
    for (const BagCloudLayout& c : info.clouds) {
      nlohmann::ordered_json fields = nlohmann::ordered_json::array();
      for (const PointCloud2Field& f : c.fields) {
        fields.push_back(
            {{"name", f.name}, {"offset", f.offset}, {"datatype", f.datatype}, {"count", f.count}});
      }
      j["clouds"].push_back({{"topic", c.topic},
                             {"frame_id", c.frame_id},
                             {"width", c.width},
                             {"height", c.height},
                             {"point_step", c.point_step},
                             {"row_step", c.row_step},
                             {"is_bigendian", c.is_bigendian},
                             {"is_dense", c.is_dense},
                             {"fields", fields}});
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::ostream& out = std::cout;
  out << "file:       " << info.path << "\n";
  out << "format:     ROS 1 bag " << info.version / 100 << "." << info.version % 100 << ", "
      << info.size_bytes << " bytes\n";
  out << "bag time:   " << info.start.ToString() << " to " << info.end.ToString() << "\n";
  out << "topics:\n";
  for (const BagTopicInfo& t : info.topics) {
    out << "  " << t.name << "  " << t.type << "  " << t.messages << " messages\n";
  }
  out << "transforms: " << (info.transforms.empty() ? "none (no /tf, /tf_static)" : "") << "\n";
  for (const BagTransformInfo& t : info.transforms) {
    out << "  " << t.parent << " -> " << t.child << (t.is_static ? "  static" : "") << "  "
        << t.messages << " messages\n";
  }
  for (const BagCloudLayout& c : info.clouds) {
    out << "cloud " << c.topic << ": frame " << c.frame_id << ", " << c.width << "x" << c.height
        << ", point_step " << c.point_step << ", row_step " << c.row_step
        << (c.is_bigendian ? ", big-endian" : "") << (c.is_dense ? ", dense" : "") << "\n  fields:";
    for (const PointCloud2Field& f : c.fields) {
      out << " " << f.name << "@" << f.offset << " (type " << static_cast<int>(f.datatype)
          << (f.count != 1 ? " x" + std::to_string(f.count) : "") << ")";
    }
    out << "\n";
  }
}

}  // namespace foothold::cli
