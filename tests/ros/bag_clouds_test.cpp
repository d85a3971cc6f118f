// Bags' clouds: the real lidar bag read equal to ROS's own PointCloud2 iterator on the same
// message; bags written with rosbag's writer (every compression, layouts of both byte orders,
// a message without z) read back exactly; the selection; every bad input failing cleanly.
#include "foothold/ros/bag_clouds.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/cloud/point_cloud2.h"
#include "foothold/common/error.h"
#include "foothold/ros/bag_info.h"
#include "ros/support/ros1_bags.h"
#include "support/test_data.h"
#include "support/thrown_message.h"

namespace foothold {
namespace {

using internal::ros1::Cloud;
using test::ThrownMessage;

constexpr const char* kRealBag = "bags/PointCloud2.bag";

std::vector<BagCloud> ReadAll(const std::filesystem::path& path, const std::string& topic,
                              const BagSelection& selection = {}) {
  std::vector<BagCloud> out;
  ReadBagClouds(path, topic, selection, [&out](BagCloud& c) { out.push_back(std::move(c)); });
  return out;
}

TEST(BagClouds, TheRealLidarSweepEqualsRosOwnIterator) {
  FOOTHOLD_REAL_DATA_FILE(bag, kRealBag);
  const std::vector<BagCloud> clouds = ReadAll(bag, "/pointcloud2");
  ASSERT_EQ(clouds.size(), 1u);
  const BagCloud& c = clouds[0];
  ASSERT_TRUE(c.cloud_S.has_value()) << c.skip_reason;
  EXPECT_EQ(c.index, 0u);
  EXPECT_EQ(c.frame_id, "near_field");
  EXPECT_EQ(c.stamp.sec, 1495810421u);  // SOURCES.md: header stamp 1495810421.65
  EXPECT_NEAR(c.stamp.seconds(), 1495810421.65, 0.01);
  EXPECT_NEAR(c.bag_time.seconds(), 1517003767.09, 0.01);
  const PointCloud& cloud = *c.cloud_S;
  EXPECT_EQ(cloud.width, 124914u);
  EXPECT_EQ(cloud.height, 1u);
  std::vector<std::string> names;
  for (const FieldInfo& f : cloud.fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "intensity", "ring"}));
  const auto ros = test::ReadXyzWithRosIterator(bag.string(), "/pointcloud2");
  ASSERT_EQ(ros.size(), 1u);
  ASSERT_EQ(ros[0].size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(cloud.points[i], Eigen::Vector3f(ros[0][i][0], ros[0][i][1], ros[0][i][2])) << i;
  }
}

TEST(BagInfo, TheRealBagsTopicsAndLayout) {
  FOOTHOLD_REAL_DATA_FILE(bag, kRealBag);
  const BagInfo info = ReadBagInfo(bag);
  EXPECT_EQ(info.version, 200u);
  EXPECT_EQ(info.size_bytes, 2371166u);
  ASSERT_EQ(info.topics.size(), 1u);
  EXPECT_EQ(info.topics[0].name, "/pointcloud2");
  EXPECT_EQ(info.topics[0].type, "sensor_msgs/PointCloud2");
  EXPECT_EQ(info.topics[0].messages, 1u);
  EXPECT_TRUE(info.transforms.empty());
  ASSERT_EQ(info.clouds.size(), 1u);
  const BagCloudLayout& l = info.clouds[0];
  EXPECT_EQ(l.frame_id, "near_field");
  EXPECT_EQ(l.width, 124914u);
  EXPECT_EQ(l.point_step, 32u);
  EXPECT_EQ(l.row_step, 3997248u);
  EXPECT_FALSE(l.is_bigendian);
  ASSERT_EQ(l.fields.size(), 5u);
  EXPECT_EQ(l.fields[4].name, "ring");
  EXPECT_EQ(l.fields[4].offset, 20u);
  EXPECT_EQ(l.fields[4].datatype, 4);
}

// A random cloud message: float64 or float32 x y z, little- or big-endian, organized or not.
Cloud RandomMessage(std::mt19937& rng, std::uint32_t k) {
  Cloud c;
  c.instantiated = true;
  c.stamp = {1000 + k, 250000000};
  c.bag_time = {2000 + k, 0};
  c.frame_id = "camera";
  const bool f64 = k % 2 == 1;
  const int size = f64 ? 8 : 4;
  c.is_bigendian = k % 3 == 1;
  c.height = 1 + k % 3;
  c.width = 20;
  c.fields = {
      {"z", 0, static_cast<std::uint8_t>(f64 ? 8 : 7), 1},
      {"x", static_cast<std::uint32_t>(size), static_cast<std::uint8_t>(f64 ? 8 : 7), 1},
      {"y", static_cast<std::uint32_t>(2 * size + 2), static_cast<std::uint8_t>(f64 ? 8 : 7), 1}};
  c.point_step = static_cast<std::uint32_t>(3 * size + 4);
  c.row_step = c.width * c.point_step;
  c.data.resize(std::size_t{c.row_step} * c.height);
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto& b : c.data) b = static_cast<std::uint8_t>(byte(rng));
  return c;
}

PointCloud2Message View(const Cloud& c) {
  PointCloud2Message m;
  m.height = c.height;
  m.width = c.width;
  m.is_bigendian = c.is_bigendian;
  m.point_step = c.point_step;
  m.row_step = c.row_step;
  m.data = c.data;
  for (const auto& f : c.fields) m.fields.push_back({f.name, f.offset, f.datatype, f.count});
  return m;
}

void ExpectSameCloud(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!IsValidPoint(a.points[i])) {
      ASSERT_FALSE(IsValidPoint(b.points[i])) << i;
      continue;
    }
    ASSERT_EQ(a.points[i], b.points[i]) << i;
  }
}

TEST(BagClouds, WrittenBagsReadBackInEveryCompression) {
  const std::filesystem::path dir = test::MakeTempDir("bag_clouds_written");
  for (const std::string compression : {"none", "bz2", "lz4"}) {
    std::mt19937 rng(7);
    const std::filesystem::path path = dir / (compression + ".bag");
    std::vector<Cloud> written;
    {
      test::Ros1BagWriter writer(path.string(), compression);
      for (std::uint32_t k = 0; k < 6; ++k) {
        written.push_back(RandomMessage(rng, k));
        if (k == 4) written.back().fields.pop_back();  // no y: skipped, with the reason
        writer.WriteCloud("/camera/points", written.back());
        writer.WriteString("/chatter", {2000 + k, 1}, "hello");
      }
    }
    const std::vector<BagCloud> clouds = ReadAll(path, "/camera/points");
    ASSERT_EQ(clouds.size(), 6u) << compression;
    for (std::size_t k = 0; k < clouds.size(); ++k) {
      EXPECT_EQ(clouds[k].index, k);
      EXPECT_EQ(clouds[k].stamp, (BagStamp{1000 + static_cast<std::uint32_t>(k), 250000000}));
      EXPECT_EQ(clouds[k].bag_time.sec, 2000 + k);
      EXPECT_EQ(clouds[k].frame_id, "camera");
      if (k == 4) {
        EXPECT_FALSE(clouds[k].cloud_S.has_value());
        EXPECT_EQ(clouds[k].skip_reason,
                  "fields = 2: has no \"y\" field (a cloud needs x, y and z)");
        continue;
      }
      ASSERT_TRUE(clouds[k].cloud_S.has_value()) << clouds[k].skip_reason;
      ExpectSameCloud(*clouds[k].cloud_S, DecodePointCloud2(View(written[k])));
    }
  }
}

TEST(BagClouds, TheSelectionPicksFirstEveryBelowLast) {
  const std::filesystem::path path = test::MakeTempDir("bag_clouds_selection") / "s.bag";
  {
    std::mt19937 rng(1);
    test::Ros1BagWriter writer(path.string(), "none");
    for (std::uint32_t k = 0; k < 10; ++k) writer.WriteCloud("/p", RandomMessage(rng, k));
  }
  auto indices = [&](BagSelection s) {
    std::vector<std::size_t> out;
    for (const BagCloud& c : ReadAll(path, "/p", s)) out.push_back(c.index);
    return out;
  };
  EXPECT_EQ(indices({}), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(indices({2, 9, 3}), (std::vector<std::size_t>{2, 5, 8}));
  EXPECT_EQ(indices({7, 100, 1}), (std::vector<std::size_t>{7, 8, 9}));
  for (const BagSelection s :
       {BagSelection{}, BagSelection{2, 9, 3}, BagSelection{7, 100, 1}, BagSelection{12, 20, 1}}) {
    EXPECT_EQ(s.Count(10), indices(s).size());
  }
  EXPECT_EQ(ReadBagClouds(path, "/p", {3, 4, 1}, [](BagCloud&) {}), 10u);
  EXPECT_EQ(CountBagClouds(path, "/p"), 10u);
}

TEST(BagClouds, BadInputsFailCleanly) {
  const std::filesystem::path dir = test::MakeTempDir("bag_clouds_bad");
  const std::filesystem::path path = dir / "b.bag";
  {
    test::Ros1BagWriter writer(path.string(), "lz4");
    writer.WriteString("/chatter", {1, 0}, "hi");
    std::mt19937 rng(3);
    // A topic whose name holds another's: both are listed.
    writer.WriteCloud("/points2", RandomMessage(rng, 0));
    writer.WriteCloud("/points", RandomMessage(rng, 0));
  }
  auto none = [](BagCloud&) {};
  const std::string not_in = "topic = /lidar: not in " + path.string() +
                             " (its sensor_msgs/PointCloud2 topics: /points, /points2)";
  EXPECT_EQ(ThrownMessage([&] { ReadBagClouds(path, "/lidar", {}, none); }), not_in);
  EXPECT_EQ(ThrownMessage([&] { CountBagClouds(path, "/lidar"); }), not_in);
  EXPECT_EQ(ThrownMessage([&] { ReadBagClouds(path, "/chatter", {}, none); }),
            "topic = /chatter: is of type std_msgs/String, not sensor_msgs/PointCloud2");
  EXPECT_EQ(ThrownMessage([&] {
              ReadBagClouds(path, "/points", {0, 5, 0}, none);
            }),
            "BagSelection.every = 0: must be >= 1");
  EXPECT_EQ(ThrownMessage([&] {
              ReadBagClouds(path, "/points", {5, 5, 1}, none);
            }),
            "BagSelection.last = 5: must be > first = 5");
  EXPECT_EQ(ThrownMessage([&] { ReadBagClouds(dir / "missing.bag", "/points", {}, none); }),
            (dir / "missing.bag").string() + ": no such file");
  EXPECT_THROW(ReadBagClouds(dir / "missing.bag", "/points", {}, none), ParseError);
  const std::filesystem::path text = dir / "text.bag";
  std::ofstream(text) << "not a bag\n";
  const std::string message = ThrownMessage([&] { ReadBagInfo(text); });
  EXPECT_EQ(message.rfind(text.string() + ": not a readable ROS 1 bag: ", 0), 0u) << message;
  EXPECT_THROW(ReadBagInfo(text), ParseError);
  // A bag cut short (its index lost) is an error too, not a crash.
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::filesystem::path cut = dir / "cut.bag";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_THROW(ReadBagClouds(cut, "/points", {}, none), ParseError);
}

}  // namespace
}  // namespace foothold
