// End-to-end: `foothold evaluate` on a map of the built scene against its truth file, and the
// input errors it reports (exit 3 naming the file).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_data.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;

class EvaluateCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::MakeTempDir("evaluate_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  static test::CommandResult Cli(const std::string& args) {
    return test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' " + args);
  }
  std::string Path(const std::string& name) const { return "'" + (dir_ / name).string() + "'"; }

  fs::path dir_;
};

TEST_F(EvaluateCli, JudgesAMapOfTheSceneAgainstItsTruth) {
  ASSERT_EQ(Cli("scene --out " + Path("scan.pcd") + " --truth " + Path("truth.json") +
                " --width 320 --height 240")
                .exit_code,
            0);
  ASSERT_EQ(
      Cli("run " + Path("scan.pcd") + " --foot rect:0.20x0.10 --quiet --out " + Path("map.json"))
          .exit_code,
      0);
  const test::CommandResult r = Cli("evaluate " + Path("map.json") + " --truth " +
                                    Path("truth.json") + " --json " + Path("evaluation.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("precision (truly safe / stable)"), std::string::npos) << r.out;
  std::ifstream in(dir_ / "evaluation.json");
  const nlohmann::json e = nlohmann::json::parse(in);
  EXPECT_GT(e["stable"].get<int>(), 10);
  EXPECT_GE(e["precision"].get<double>(), 0.95);
  EXPECT_GT(e["coverage"].get<double>(), 0.5);
  EXPECT_EQ(e["patches"].size(), e["footholds"].get<std::size_t>());
  EXPECT_EQ(e["options"]["coverage_distance"], 0.10);
}

TEST_F(EvaluateCli, BadInputsAreInputErrorsNamingTheFile) {
  ASSERT_EQ(Cli("scene --out " + Path("scan.pcd") + " --truth " + Path("truth.json") +
                " --width 64 --height 48")
                .exit_code,
            0);
  // Few seeds on a small scan may find no foothold (exit 1); the map is written either way.
  ASSERT_NE(Cli("run " + Path("scan.pcd") + " --foot rect:0.20x0.10 --seeds 5 --quiet --out " +
                Path("map.json"))
                .exit_code,
            2);
  std::ofstream(dir_ / "broken.json") << "{\"primitives\": [";
  const test::CommandResult broken =
      Cli("evaluate " + Path("map.json") + " --truth " + Path("broken.json"));
  EXPECT_EQ(broken.exit_code, 3);
  EXPECT_NE(broken.err.find("broken.json"), std::string::npos) << broken.err;
  std::ofstream(dir_ / "no_camera.json") << "{\"primitives\": [], \"seed\": 1}";
  const test::CommandResult no_camera =
      Cli("evaluate " + Path("map.json") + " --truth " + Path("no_camera.json"));
  EXPECT_EQ(no_camera.exit_code, 3);
  EXPECT_NE(no_camera.err.find("truth.camera"), std::string::npos) << no_camera.err;
  EXPECT_EQ(Cli("evaluate " + Path("missing.json") + " --truth " + Path("truth.json")).exit_code,
            3);
  EXPECT_EQ(Cli("evaluate " + Path("map.json")).exit_code, 2);  // --truth is required
  // A spherical foot's map: only rectangular soles are judged.
  ASSERT_NE(Cli("run " + Path("scan.pcd") + " --foot sphere:0.05 --seeds 5 --quiet --out " +
                Path("ball.json"))
                .exit_code,
            2);
  const test::CommandResult ball =
      Cli("evaluate " + Path("ball.json") + " --truth " + Path("truth.json"));
  EXPECT_EQ(ball.exit_code, 3);
  EXPECT_NE(ball.err.find("rectangular soles only"), std::string::npos) << ball.err;
}

}  // namespace
}  // namespace foothold
