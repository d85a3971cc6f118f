// End-to-end tests of `foothold fit`: the built CLI on simulated and sampled clouds, its JSON
// read back, and its usage and input errors.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "foothold/io/cloud_io.h"
#include "foothold/io/patch_json.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"
#include "support/run_command.h"
#include "support/test_data.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;

class FitCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::MakeTempDir("fit_cli"));
    DepthCamera camera;
    camera.intrinsics = CameraIntrinsics::Scaled(160, 120);
    WriteCloud(SimulateScan(DefaultTerrain(), camera, 3).cloud, *dir_ / "scene.pcd");
    // A 30 x 30 cm plane at z = 0.2, 1 cm grid, sensor above it.
    PointCloud plane;
    for (int i = 0; i <= 30; ++i) {
      for (int j = 0; j <= 30; ++j) plane.points.emplace_back(0.01f * i, 0.01f * j, 0.2f);
    }
    plane.width = static_cast<std::uint32_t>(plane.points.size());
    plane.sensor_origin = {0.15, 0.15, 1.0};
    plane.has_viewpoint = true;
    WriteCloud(plane, *dir_ / "plane.pcd");
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }

  static test::CommandResult Run(const std::string& args) {
    return test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' fit " + args);
  }
  static std::string Path(const std::string& name) { return "'" + (*dir_ / name).string() + "'"; }

  static fs::path* dir_;
};

fs::path* FitCli::dir_ = nullptr;

TEST_F(FitCli, SpreadSeedsGivePatchRecordsThatContactReads) {
  const test::CommandResult r = Run(Path("scene.pcd") + " --seeds 20 --out " + Path("fit.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const PatchFile file = ReadPatches(*dir_ / "fit.json");
  std::ifstream in(*dir_ / "fit.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["patches"].size() + j["failed"].size(), 20u);
  EXPECT_EQ(file.patches.size(), j["patches"].size());
  EXPECT_NEAR(j["radius"].get<double>(), 0.123, 1e-3);
  int valid = 0;
  for (const nlohmann::json& p : j["patches"]) {
    ASSERT_TRUE(p.contains("seed") && p.contains("num_points") && p.contains("covariance"));
    if (p["valid"].get<bool>()) {
      ++valid;
      EXPECT_LE(p["residual"].get<double>(), 0.01);
      EXPECT_GE(p["coverage"].get<double>(), 0.75);
    } else {
      EXPECT_TRUE(p.contains("rejected_by"));
    }
  }
  EXPECT_GE(valid, 10);

  // The output is a patch file: `foothold contact` places a foot on each patch.
  const test::CommandResult c =
      test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH +
                       "' contact --foot rect:0.20x0.10 --patch " + Path("fit.json"));
  const nlohmann::json contacts = nlohmann::json::parse(c.out)["contacts"];
  EXPECT_EQ(contacts.size(), file.patches.size());
  bool any_contact = false;
  for (const nlohmann::json& contact : contacts) any_contact |= !contact["contact"].is_null();
  EXPECT_EQ(c.exit_code, any_contact ? 0 : 1) << c.err;
}

TEST_F(FitCli, TheSameArgumentsGiveTheSameOutputOnAnyThreadCount) {
  const test::CommandResult one = Run(Path("scene.pcd") + " --seeds 12 --threads 1");
  const test::CommandResult two = Run(Path("scene.pcd") + " --seeds 12 --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
}

TEST_F(FitCli, WholeCloudAndSnappedSeeds) {
  const test::CommandResult whole = Run(Path("plane.pcd") + " --whole --boundary rectangle");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const nlohmann::json w = nlohmann::json::parse(whole.out);
  ASSERT_EQ(w["patches"].size(), 1u);
  EXPECT_EQ(w["patches"][0]["surface"], "plane");
  EXPECT_EQ(w["patches"][0]["boundary"], "rectangle");
  EXPECT_EQ(w["patches"][0]["num_points"], 31 * 31);
  EXPECT_TRUE(w["patches"][0]["valid"].get<bool>());
  EXPECT_TRUE(w["radius"].is_null());
  // The viewpoint comes from the file; the normal points up, to the sensor.
  EXPECT_EQ(w["viewpoint"], nlohmann::json({0.15, 0.15, 1.0}));
  EXPECT_GT(PatchFromJson(w["patches"][0]).NormalWorld({0.0, 0.0}).z(), 0.99);

  const test::CommandResult seeded =
      Run(Path("plane.pcd") + " --seed 0.151,0.149,0.3 --seed 0,0,0 --radius 0.0505");
  ASSERT_EQ(seeded.exit_code, 0) << seeded.err;
  const nlohmann::json s = nlohmann::json::parse(seeded.out);
  ASSERT_EQ(s["patches"].size(), 2u);
  EXPECT_NEAR(s["patches"][0]["seed"][0].get<double>(), 0.15, 1e-6);  // snapped to the grid
  EXPECT_NEAR(s["patches"][0]["seed"][2].get<double>(), 0.2, 1e-6);
  EXPECT_EQ(s["patches"][0]["num_points"], 81);  // the disk of radius 5 cells (float grid: 5.05)
  EXPECT_EQ(s["radius"], 0.0505);
}

TEST_F(FitCli, TheFootSetsTheRadius) {
  const test::CommandResult r =
      Run(Path("plane.pcd") + " --seed 0.15,0.15,0.2 --foot sphere:0.05 --surface plane");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out)["radius"].get<double>(), 1.1 * 0.05);
}

TEST_F(FitCli, UsageErrorsExit2) {
  for (const std::string& args :
       {Path("plane.pcd") + " --seed 1,2", Path("plane.pcd") + " --seed a,b,c",
        Path("plane.pcd") + " --seed 0,0,0 --seeds 3", Path("plane.pcd") + " --whole --seeds 3",
        Path("plane.pcd") + " --surface bowl", Path("plane.pcd") + " --radius -1",
        Path("plane.pcd") + " --radius 0.1 --foot rect:0.2x0.1", std::string("")}) {
    const test::CommandResult r = Run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
  }
}

TEST_F(FitCli, InputErrorsExit3NamingTheProblem) {
  const test::CommandResult missing = Run(Path("nope.pcd"));
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.err.find("nope.pcd"), std::string::npos) << missing.err;
  const test::CommandResult foot = Run(Path("plane.pcd") + " --foot rect:-1x2");
  EXPECT_EQ(foot.exit_code, 3);
  EXPECT_NE(foot.err.find("rect:-1x2"), std::string::npos) << foot.err;
  const test::CommandResult coverage = Run(Path("plane.pcd") + " --min-coverage 2");
  EXPECT_EQ(coverage.exit_code, 3);
  EXPECT_NE(coverage.err.find("min_coverage"), std::string::npos) << coverage.err;
}

}  // namespace
}  // namespace foothold
