// End-to-end with bags: `foothold run BAG` gives the footholds `foothold run` gives on the same
// frame written to PCD; `foothold map BAG --world-frame` over a walk written as a bag with /tf
// gives the map of the same frames with their trajectory; frame selection, output names,
// `foothold info BAG`, and the errors.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "foothold/io/cloud_io.h"
#include "foothold/io/pcd.h"
#include "foothold/io/pose_file.h"
#include "foothold/ros/bag_clouds.h"
#include "ros/support/ros1_bags.h"
#include "ros/support/transforms.h"
#include "support/run_command.h"
#include "support/test_data.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;

test::CommandResult Cli(const std::string& args) {
  return test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' " + args);
}

nlohmann::json Json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(BagCli, RunOnTheRealBagEqualsRunOnItsFrameAsPcd) {
  FOOTHOLD_REAL_DATA_FILE(bag, "bags/PointCloud2.bag");
  const fs::path dir = test::MakeTempDir("bag_cli_real");
  ReadBagClouds(bag, "/pointcloud2", {}, [&](BagCloud& c) {
    ASSERT_TRUE(c.cloud_S.has_value());
    WritePcd(*c.cloud_S, dir / "frame.pcd");
  });
  const std::string foot = " --foot rect:0.2x0.1 --threads 1 --quiet";
  const test::CommandResult a = Cli("run '" + bag.string() + "' --topic /pointcloud2" + foot +
                                    " --out '" + (dir / "{stem}-{stamp}.json").string() + "'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const test::CommandResult b = Cli("run '" + (dir / "frame.pcd").string() + "'" + foot +
                                    " --out '" + (dir / "pcd.json").string() + "'");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const nlohmann::json from_bag = Json(dir / "PointCloud2-1495810421.650581000.json");
  const nlohmann::json from_pcd = Json(dir / "pcd.json");
  EXPECT_EQ(from_bag["patches"], from_pcd["patches"]);
  // Flat outdoor ground (SOURCES.md: tilted 1.7 degrees): with the defaults, 47 footholds in the
  // map, 46 of them under 10 degrees and 30 of those stable (2026-12-22). A shortcut that skipped
  // the sphere and cylinder candidates of flat neighborhoods once left 37 and 26: their plane
  // refits fail the coverage test on the rings' gaps.
  std::size_t flat = 0, flat_stable = 0;
  for (const nlohmann::json& p : from_bag["patches"]) {
    if (p["slope"].get<double>() >= 10.0 * M_PI / 180.0) continue;
    ++flat;
    flat_stable += p["contact"]["stable"].get<bool>() ? 1 : 0;
  }
  EXPECT_GE(flat, 44u);
  EXPECT_GE(flat_stable, 28u);
  EXPECT_EQ(from_bag["outcomes"], from_pcd["outcomes"]);
  EXPECT_EQ(from_bag["up"], from_pcd["up"]);

  const test::CommandResult info = Cli("info --json '" + bag.string() + "'");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const nlohmann::json j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["topics"][0]["name"], "/pointcloud2");
  EXPECT_EQ(j["clouds"][0]["width"], 124914);
  EXPECT_EQ(j["clouds"][0]["fields"][4]["name"], "ring");
}

// A walk of the built-in scene as a bag: its frames on /camera/points in frame "camera", their
// poses on /tf (world -> base) and /tf_static (base -> camera), and a last frame stamped after
// the last transform, which has no pose.
class BagWalk : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::MakeTempDir("bag_cli_walk"));
    const test::CommandResult r =
        Cli("scene --walk 3 --width 320 --height 240 --out '" + (*dir_ / "walk").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<StampedPose> trajectory = ReadTumTrajectory(*dir_ / "walk/trajectory.txt");
    ASSERT_EQ(trajectory.size(), 3u);
    // base -> camera: a fixed mount; world -> base: the trajectory with the mount taken off.
    const Pose X_BC(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(0.05, 0.0, 0.4));
    test::Ros1BagWriter writer((*dir_ / "walk.bag").string(), "lz4");
    writer.WriteTransforms({100, 0}, {test::TransformOf("base", "camera", {0, 0}, X_BC, true)});
    for (std::uint32_t i = 0; i < 4; ++i) {
      const std::uint32_t k = std::min<std::uint32_t>(i, 2);
      const internal::ros1::Stamp stamp{100 + i, 0};
      if (i < 3) {
        writer.WriteTransforms(
            stamp, {test::TransformOf("world", "base", stamp, trajectory[k].X_WS * X_BC.Inverse(),
                                      false)});
      }
      const PointCloud cloud = ReadCloud(*dir_ / ("walk/frame-00000" + std::to_string(k) + ".pcd"));
      writer.WriteCloud("/camera/points", Message(cloud, stamp));
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }

  // An organized float32 x y z message of the cloud, 16 bytes a point.
  static internal::ros1::Cloud Message(const PointCloud& cloud, internal::ros1::Stamp stamp) {
    internal::ros1::Cloud m;
    m.stamp = stamp;
    m.bag_time = stamp;
    m.frame_id = "camera";
    m.width = cloud.width;
    m.height = cloud.height;
    m.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
    m.point_step = 16;
    m.row_step = 16 * m.width;
    m.data.resize(16 * cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      std::memcpy(m.data.data() + 16 * i, cloud.points[i].data(), 12);
    }
    return m;
  }

  static std::string Path(const std::string& name) { return "'" + (*dir_ / name).string() + "'"; }
  static fs::path* dir_;
};
fs::path* BagWalk::dir_ = nullptr;

TEST_F(BagWalk, MapFromTheBagsTfEqualsMapFromTheTrajectory) {
  const std::string common = " --foot rect:0.2x0.1 --threads 1 --up 0,0,1 --out ";
  const test::CommandResult bag =
      Cli("map " + Path("walk.bag") + " --topic /camera/points --world-frame world" + common +
          Path("bag_map.json"));
  ASSERT_EQ(bag.exit_code, 0) << bag.err;
  EXPECT_NE(bag.err.find("used 3 of 4 selected messages (4 on /camera/points); skipped 0 for "
                         "their layout, 1 without a pose; the first: message 3: no pose in "
                         "world: Lookup would require extrapolation"),
            std::string::npos)
      << bag.err;
  const test::CommandResult files =
      Cli("map " + Path("walk/frame-000000.pcd") + " " + Path("walk/frame-000001.pcd") + " " +
          Path("walk/frame-000002.pcd") + " --poses " + Path("walk/trajectory.txt") + common +
          Path("file_map.json"));
  ASSERT_EQ(files.exit_code, 0) << files.err;
  const nlohmann::json a = Json(*dir_ / "bag_map.json");
  const nlohmann::json b = Json(*dir_ / "file_map.json");
  ASSERT_EQ(a["patches"].size(), b["patches"].size());
  EXPECT_GT(a["patches"].size(), 50u);
  for (std::size_t i = 0; i < a["patches"].size(); ++i) {
    const auto& pa = a["patches"][i]["t"];
    const auto& pb = b["patches"][i]["t"];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(pa[k].get<double>(), pb[k].get<double>(), 1e-6);
  }
  // Without --up, a world frame's +z is up.
  const test::CommandResult up = Cli("map " + Path("walk.bag") +
                                     " --topic /camera/points --world-frame world --foot "
                                     "rect:0.2x0.1 --frames 0:1 --out " +
                                     Path("up.json"));
  ASSERT_EQ(up.exit_code, 0) << up.err;
  EXPECT_EQ(Json(*dir_ / "up.json")["up"], (nlohmann::json{0.0, 0.0, 1.0}));
}

TEST_F(BagWalk, RunSelectsFramesAndNamesTheirOutputs) {
  const test::CommandResult r =
      Cli("run " + Path("walk.bag") +
          " --topic /camera/points --frames 1: --every 2 --foot rect:0.2x0.1 --quiet --out " +
          Path("run-{index}.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(*dir_ / "run-1.json"));
  EXPECT_TRUE(fs::exists(*dir_ / "run-3.json"));
  EXPECT_FALSE(fs::exists(*dir_ / "run-0.json"));
  EXPECT_FALSE(fs::exists(*dir_ / "run-2.json"));
  // With --world-frame, up is the world's +z in the camera frame at the frame's stamp.
  const test::CommandResult w = Cli("run " + Path("walk.bag") +
                                    " --topic /camera/points --frames 0:1 --world-frame world "
                                    "--foot rect:0.2x0.1 --quiet --out " +
                                    Path("w.json"));
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const std::vector<StampedPose> trajectory = ReadTumTrajectory(*dir_ / "walk/trajectory.txt");
  const Eigen::Vector3d expected = trajectory[0].X_WS.R().transpose() * Eigen::Vector3d::UnitZ();
  const nlohmann::json up = Json(*dir_ / "w.json")["up"];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(up[k].get<double>(), expected[k], 1e-9);
}

TEST_F(BagWalk, BadBagArgumentsFailCleanly) {
  const std::string bag = Path("walk.bag");
  const std::string foot = " --foot rect:0.2x0.1 ";
  test::CommandResult r = Cli("run " + bag + foot);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--topic"), std::string::npos) << r.err;
  r = Cli("run " + bag + foot + "--topic /camera/points --out " + Path("x.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("has no {stamp} or {index}"), std::string::npos) << r.err;
  r = Cli("run " + bag + foot + "--topic /camera/points --frames 3:1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("B must be greater than A"), std::string::npos) << r.err;
  r = Cli("run " + bag + foot + "--topic /camera/points --frames x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("must be A:B"), std::string::npos) << r.err;
  r = Cli("run " + bag + foot + "--topic /tf --frames 0:1");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("is of type tf2_msgs/TFMessage, not sensor_msgs/PointCloud2"),
            std::string::npos)
      << r.err;
  r = Cli("map " + bag + foot + "--topic /camera/points --world-frame moon");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("no frame to map"), std::string::npos) << r.err;
  r = Cli("map " + bag + foot + "--topic /camera/points");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("has transforms (frames base, camera, world): name the world frame"),
            std::string::npos)
      << r.err;
  r = Cli("info " + Path("missing.bag"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("missing.bag: no such file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace foothold
