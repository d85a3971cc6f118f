// End-to-end tests of `foothold run`: the built CLI on the simulated scene, its map file read
// back by `foothold contact`, the config and flag precedence, the thread-count independence of
// the output, batches of clouds, and its usage and input errors.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "foothold/io/cloud_io.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"
#include "support/run_command.h"
#include "support/test_data.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;

class RunCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::MakeTempDir("run_cli"));
    DepthCamera camera;
    camera.intrinsics = CameraIntrinsics::Scaled(160, 120);
    WriteCloud(SimulateScan(DefaultTerrain(), camera, 3).cloud, *dir_ / "scene.pcd");
    WriteCloud(SimulateScan(DefaultTerrain(), camera, 4).cloud, *dir_ / "other.pcd");
    PointCloud line;  // points on a line: no patch fits, so no foothold
    for (int i = 0; i < 200; ++i) line.points.emplace_back(0.01f * i, 0.0f, 1.0f);
    line.width = static_cast<std::uint32_t>(line.points.size());
    WriteCloud(line, *dir_ / "line.pcd");
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }

  static test::CommandResult Cli(const std::string& args) {
    return test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' " + args);
  }
  static std::string Path(const std::string& name) { return "'" + (*dir_ / name).string() + "'"; }
  static std::string Read(const std::string& name) {
    std::ifstream in(*dir_ / name, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static void Write(const std::string& name, const std::string& text) {
    std::ofstream(*dir_ / name, std::ios::binary) << text;
  }

  static fs::path* dir_;
};

fs::path* RunCli::dir_ = nullptr;

TEST_F(RunCli, WritesTheMapThePageAndThePicture) {
  const test::CommandResult r = Cli(
      "run " + Path("scene.pcd") + " --foot rect:0.20x0.10 --seeds 40 --out " + Path("map.json") +
      " --view " + Path("map.html") + " --png " + Path("map.png") + " --png-size 320,240");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  // Not a terminal: no progress bar, only the one-line summary.
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_NE(r.err.find("run: 40 seeds"), std::string::npos) << r.err;
  const nlohmann::json map = nlohmann::json::parse(Read("map.json"));
  EXPECT_EQ(map["foot"], "rect:0.2x0.1");
  EXPECT_EQ(map["up"], nlohmann::json({0.0, 0.0, 1.0}));
  EXPECT_EQ(map["seeds"], 40);
  ASSERT_FALSE(map["patches"].empty());
  EXPECT_TRUE(map["patches"][0].contains("contact"));
  EXPECT_TRUE(map["patches"][0].contains("score"));
  EXPECT_EQ(Read("map.html").rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(Read("map.png").substr(1, 3), "PNG");

  // The map is a patch file for `foothold contact`.
  const test::CommandResult contact =
      Cli("contact --patch " + Path("map.json") + " --foot rect:0.20x0.10");
  ASSERT_EQ(contact.exit_code, 0) << contact.err;
  EXPECT_EQ(nlohmann::json::parse(contact.out)["contacts"].size(), map["patches"].size());
}

TEST_F(RunCli, OutputIsTheSameForAnyThreadCountAndToStdout) {
  const test::CommandResult one =
      Cli("run " + Path("scene.pcd") + " --foot sphere:0.05 --seeds 30 --threads 1 --quiet");
  const test::CommandResult three =
      Cli("run " + Path("scene.pcd") + " --foot sphere:0.05 --seeds 30 --threads 3 --quiet");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(three.exit_code, 0) << three.err;
  EXPECT_TRUE(one.err.empty());
  EXPECT_EQ(one.out, three.out);
  EXPECT_EQ(nlohmann::json::parse(one.out)["foot"], "sphere:0.05");
  const test::CommandResult other =
      Cli("run " + Path("scene.pcd") + " --foot sphere:0.05 --seeds 30 --random-seed 5 --quiet");
  EXPECT_NE(other.out, one.out);
}

TEST_F(RunCli, FlagsOverrideTheConfig) {
  Write("config.yaml",
        "foot: sphere:0.04\nseed_count: 12\nmax_slope_deg: 20\nfit:\n"
        "  max_points: 128\n");
  const test::CommandResult from_config =
      Cli("run " + Path("scene.pcd") + " --config " + Path("config.yaml") + " --quiet");
  ASSERT_EQ(from_config.exit_code, 0) << from_config.err;
  const nlohmann::json a = nlohmann::json::parse(from_config.out);
  EXPECT_EQ(a["foot"], "sphere:0.04");
  EXPECT_EQ(a["seeds"], 12);
  const test::CommandResult overridden =
      Cli("run " + Path("scene.pcd") + " --config " + Path("config.yaml") +
          " --foot rect:0.2x0.1 --seeds 20 --up 0,0,2 --radius 0.13 --quiet");
  ASSERT_EQ(overridden.exit_code, 0) << overridden.err;
  const nlohmann::json b = nlohmann::json::parse(overridden.out);
  EXPECT_EQ(b["foot"], "rect:0.2x0.1");
  EXPECT_EQ(b["seeds"], 20);
  EXPECT_EQ(b["radius"], 0.13);
  EXPECT_EQ(b["up"], nlohmann::json({0.0, 0.0, 1.0}));
  // Given seeds.
  const test::CommandResult seeded = Cli("run " + Path("scene.pcd") +
                                         " --foot rect:0.2x0.1 --seed 1.5,-0.3,0 --seed "
                                         "1.2,0.2,0 --quiet");
  ASSERT_EQ(seeded.exit_code, 0) << seeded.err;
  EXPECT_EQ(nlohmann::json::parse(seeded.out)["seeds"], 2);
}

// A sole bigger than every patch finds no foothold: exit code 1, and the map is still written.
// (Spread seeds: ground seeds are at most one per ground cell of the 2 m radius, fewer than 10.)
TEST_F(RunCli, NoFootholdExits1WithAnEmptyMap) {
  const test::CommandResult r =
      Cli("run " + Path("scene.pcd") + " --foot rect:3x2 --seeds 10 --seed-method spread " +
          "--quiet --out " + Path("none.json"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json map = nlohmann::json::parse(Read("none.json"));
  EXPECT_TRUE(map["patches"].empty());
  EXPECT_EQ(map["seeds"], 10);
}

TEST_F(RunCli, UsageAndInputErrors) {
  // No foot: a usage error.
  EXPECT_EQ(Cli("run " + Path("scene.pcd")).exit_code, 2);
  EXPECT_EQ(Cli("run " + Path("scene.pcd") + " --foot rect:0.2x0.1 --seed 1,2").exit_code, 2);
  EXPECT_EQ(
      Cli("run " + Path("scene.pcd") + " --foot rect:0.2x0.1 --seeds 3 --seed 1,2,3").exit_code, 2);
  EXPECT_EQ(Cli("run " + Path("scene.pcd") + " --foot rect:0.2x0.1 --max-slope 100").exit_code, 2);
  // A bad foot, a missing cloud, a bad config: input errors naming the problem.
  const test::CommandResult foot = Cli("run " + Path("scene.pcd") + " --foot box:1");
  EXPECT_EQ(foot.exit_code, 3);
  EXPECT_NE(foot.err.find("box:1"), std::string::npos) << foot.err;
  EXPECT_EQ(Cli("run " + Path("missing.pcd") + " --foot rect:0.2x0.1").exit_code, 3);
  Write("bad.yaml", "seed_count: 3\nmax_slope: 20\n");
  const test::CommandResult config =
      Cli("run " + Path("scene.pcd") + " --foot rect:0.2x0.1 --config " + Path("bad.yaml"));
  EXPECT_EQ(config.exit_code, 3);
  EXPECT_NE(config.err.find("bad.yaml:2"), std::string::npos) << config.err;
  EXPECT_NE(config.err.find("'max_slope'"), std::string::npos) << config.err;
  const test::CommandResult up =
      Cli("run " + Path("scene.pcd") + " --foot rect:0.2x0.1 --up 0,0,0");
  EXPECT_EQ(up.exit_code, 3);
  EXPECT_NE(up.err.find("up"), std::string::npos) << up.err;
}

TEST_F(RunCli, ABatchWritesEachCloudsMapAsASingleRunWould) {
  const std::string common = " --foot rect:0.20x0.10 --seeds 20 --quiet";
  ASSERT_EQ(
      Cli("run " + Path("scene.pcd") + common + " --out " + Path("single-scene.json")).exit_code,
      0);
  ASSERT_EQ(
      Cli("run " + Path("other.pcd") + common + " --out " + Path("single-other.json")).exit_code,
      0);
  const test::CommandResult r =
      Cli("run " + Path("scene.pcd") + " " + Path("other.pcd") + common + " --out " +
          Path("batch-{stem}.json") + " --png " + Path("batch-{stem}.png") + " --png-size 160,120");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Read("batch-scene.json"), Read("single-scene.json"));
  EXPECT_EQ(Read("batch-other.json"), Read("single-other.json"));
  EXPECT_NE(Read("batch-scene.json"), Read("batch-other.json"));
  EXPECT_TRUE(fs::is_regular_file(*dir_ / "batch-scene.png"));
  EXPECT_TRUE(fs::is_regular_file(*dir_ / "batch-other.png"));

  // Without --quiet, one summary line per cloud, named by its place and file.
  const test::CommandResult loud =
      Cli("run " + Path("scene.pcd") + " " + Path("other.pcd") +
          " --foot rect:0.20x0.10 --seeds 20 --out " + Path("loud-{stem}.json"));
  ASSERT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_NE(loud.err.find("run: 1/2 " + (*dir_ / "scene.pcd").string() + ": 20 seeds"),
            std::string::npos)
      << loud.err;
  EXPECT_NE(loud.err.find("run: 2/2 " + (*dir_ / "other.pcd").string() + ": 20 seeds"),
            std::string::npos)
      << loud.err;
}

TEST_F(RunCli, ABatchExits1WhenAnyCloudHasNoFootholdAndStillWritesEveryMap) {
  const test::CommandResult r =
      Cli("run " + Path("scene.pcd") + " " + Path("line.pcd") +
          " --foot rect:0.20x0.10 --seeds 10 --quiet --out " + Path("mixed-{stem}.json"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(Read("mixed-scene.json"))["patches"].empty());
  EXPECT_TRUE(nlohmann::json::parse(Read("mixed-line.json"))["patches"].empty());
}

TEST_F(RunCli, BatchUsageAndInputErrors) {
  const std::string two = "run " + Path("scene.pcd") + " " + Path("other.pcd") +
                          " --foot rect:0.2x0.1 --seeds 3 --quiet";
  // Every output must be named per cloud: --out is required and holds {stem}, as do --view and
  // --png; two clouds with one stem would write the same files.
  const test::CommandResult stdout_batch = Cli(two);
  EXPECT_EQ(stdout_batch.exit_code, 2);
  EXPECT_NE(stdout_batch.err.find("{stem}"), std::string::npos) << stdout_batch.err;
  const test::CommandResult fixed = Cli(two + " --out " + Path("one.json"));
  EXPECT_EQ(fixed.exit_code, 2);
  EXPECT_NE(fixed.err.find("has no {stem}"), std::string::npos) << fixed.err;
  EXPECT_EQ(Cli(two + " --out " + Path("{stem}.json") + " --view " + Path("one.html")).exit_code,
            2);
  EXPECT_EQ(Cli(two + " --out " + Path("{stem}.json") + " --png " + Path("one.png")).exit_code, 2);
  const test::CommandResult same = Cli("run " + Path("scene.pcd") + " " + Path("scene.pcd") +
                                       " --foot rect:0.2x0.1 --out " + Path("{stem}.json"));
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_NE(same.err.find("\"scene\""), std::string::npos) << same.err;
  EXPECT_FALSE(fs::exists(*dir_ / "scene.json"));
  // A cloud that cannot be read stops the batch with an input error naming it, after the maps
  // of the clouds before it.
  const test::CommandResult missing =
      Cli("run " + Path("scene.pcd") + " " + Path("missing.pcd") +
          " --foot rect:0.2x0.1 --seeds 3 --quiet --out " + Path("partial-{stem}.json"));
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.err.find("missing.pcd"), std::string::npos) << missing.err;
  EXPECT_TRUE(fs::is_regular_file(*dir_ / "partial-scene.json"));
}

}  // namespace
}  // namespace foothold
