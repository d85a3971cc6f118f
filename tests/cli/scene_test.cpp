// End-to-end: the built `foothold scene` writes the simulated scan and its ground truth; the
// cloud is read back and compared with the library's scan.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "foothold/io/cloud_io.h"
#include "foothold/scene/simulate_scan.h"
#include "support/run_command.h"
#include "support/test_data.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;

class SceneCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::MakeTempDir("scene_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  static test::CommandResult Run(const std::string& args) {
    return test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' scene " + args);
  }
  std::string Path(const std::string& name) const { return "'" + (dir_ / name).string() + "'"; }

  fs::path dir_;
};

std::string Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_F(SceneCli, WritesTheLibrarysScanAndItsTruth) {
  const test::CommandResult r = Run("--out " + Path("scan.pcd") + " --truth " + Path("truth.json") +
                                    " --seed 3 --width 64 --height 48");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("64x48 cloud"), std::string::npos) << r.out;

  const PointCloud cloud = ReadCloud(dir_ / "scan.pcd");
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(64, 48);
  const SimulatedScan expected = SimulateScan(DefaultTerrain(), camera, 3);
  ASSERT_EQ(cloud.width, 64u);
  ASSERT_EQ(cloud.height, 48u);
  ASSERT_EQ(cloud.size(), expected.cloud.size());
  EXPECT_TRUE(cloud.has_viewpoint);
  EXPECT_TRUE(cloud.sensor_origin.isApprox(Eigen::Vector3d(0, 0, 1), 1e-6));
  EXPECT_TRUE(cloud.sensor_orientation.isApprox(expected.cloud.sensor_orientation, 1e-6));
  int valid = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    const Eigen::Vector3f& q = expected.cloud.points[i];
    ASSERT_EQ(p.allFinite(), q.allFinite()) << i;
    if (!q.allFinite()) continue;
    ++valid;
    EXPECT_EQ(p, q) << i;  // float32 on file: bit for bit
  }

  std::ifstream truth_file(dir_ / "truth.json");
  const nlohmann::json truth = nlohmann::json::parse(truth_file);
  EXPECT_EQ(truth["seed"], 3);
  EXPECT_EQ(truth["status_counts"]["valid"], valid);
  ASSERT_EQ(truth["pixels"]["primitive_id"].size(), 64u * 48u);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(truth["pixels"]["primitive_id"][i], expected.element[i]) << i;
  }
  EXPECT_EQ(truth["primitives"].size(), DefaultTerrain().elements().size());
  EXPECT_EQ(truth["camera"]["width"], 64);
}

TEST_F(SceneCli, SeedMakesTheScanReproducible) {
  ASSERT_EQ(Run("--out " + Path("a.ply") + " --seed 9 --width 48 --height 36").exit_code, 0);
  ASSERT_EQ(Run("--out " + Path("b.ply") + " --seed 9 --width 48 --height 36").exit_code, 0);
  ASSERT_EQ(Run("--out " + Path("c.ply") + " --seed 10 --width 48 --height 36").exit_code, 0);
  EXPECT_EQ(Bytes(dir_ / "a.ply"), Bytes(dir_ / "b.ply"));
  EXPECT_NE(Bytes(dir_ / "a.ply"), Bytes(dir_ / "c.ply"));
  EXPECT_EQ(ReadCloud(dir_ / "a.ply").size(), 48u * 36u);
}

TEST_F(SceneCli, ExactScanLiesOnTheTruth) {
  ASSERT_EQ(Run("--out " + Path("exact.pcd") + " --exact --width 40 --height 30").exit_code, 0);
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(40, 30);
  camera.noise = DepthNoiseModel::Exact();
  const SimulatedScan truth = SimulateScan(DefaultTerrain(), camera, 1);
  const PointCloud cloud = ReadCloud(dir_ / "exact.pcd");
  int valid = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.points[i].allFinite()) continue;
    ++valid;
    EXPECT_LT((cloud.points[i] - truth.true_point_W[i]).norm(), 1e-5f) << i;
  }
  EXPECT_GT(valid, 1000);
}

TEST_F(SceneCli, BadArgumentsAndFiles) {
  EXPECT_EQ(Run("").exit_code, 2);  // --out is required
  EXPECT_EQ(Run("--out " + Path("a.pcd") + " --width 0").exit_code, 2);
  EXPECT_EQ(Run("--out " + Path("a.pcd") + " --height -3").exit_code, 2);
  EXPECT_EQ(Run("--out " + Path("a.pcd") + " --seed abc").exit_code, 2);
  const test::CommandResult xyz = Run("--out " + Path("a.xyz") + " --width 8 --height 6");
  EXPECT_EQ(xyz.exit_code, 3);
  EXPECT_NE(xyz.err.find("a.xyz"), std::string::npos) << xyz.err;
  EXPECT_EQ(Run("--out " + Path("no/such/folder/a.pcd") + " --width 8 --height 6").exit_code, 3);
  const test::CommandResult truth = Run("--out " + Path("a.pcd") + " --truth " +
                                        Path("no/such/t.json") + " --width 8 --height 6");
  EXPECT_EQ(truth.exit_code, 3);
  EXPECT_NE(truth.err.find("t.json"), std::string::npos) << truth.err;
}

}  // namespace
}  // namespace foothold
