// End-to-end: `foothold plan` over a map file and over a cloud of the built-in scene, its plan
// file, its pictures, and the outcomes and errors it reports (exit 1 without a plan, 2 for bad
// arguments, 3 for bad files).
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

class PlanCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::MakeTempDir("plan_cli"));
    ASSERT_EQ(Cli("scene --out " + Path("scan.pcd")).exit_code, 0);
    // A planner wants a dense map: many seeds, 5 cm cells.
    ASSERT_EQ(
        Cli("run " + Path("scan.pcd") +
            " --foot rect:0.2x0.1 --seeds 3000 --cell-size 0.05 --quiet --out " + Path("map.json"))
            .exit_code,
        0);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static test::CommandResult Cli(const std::string& args) {
    return test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' " + args);
  }
  static std::string Path(const std::string& name) { return "'" + (*dir_ / name).string() + "'"; }
  static nlohmann::json Json(const std::string& name) {
    std::ifstream in(*dir_ / name);
    return nlohmann::json::parse(in);
  }
  static fs::path* dir_;
};
fs::path* PlanCli::dir_ = nullptr;

TEST_F(PlanCli, PlansOverAMapAndOverTheCloud) {
  for (const std::string input : {"map.json", "scan.pcd"}) {
    const test::CommandResult r =
        Cli("plan " + Path(input) + " --start 0.55,-0.25,0 --start-z 0 --goal 2.2,-0.1 --out " +
            Path("plan.json") + " --png " + Path("plan.png") + " --view " + Path("plan.html"));
    ASSERT_EQ(r.exit_code, 0) << input << ": " << r.err;
    EXPECT_NE(r.err.find("plan: found:"), std::string::npos) << r.err;
    const nlohmann::json plan = Json("plan.json");
    EXPECT_EQ(plan["status"], "found");
    EXPECT_EQ(plan["foot"], "rect:0.2x0.1");
    ASSERT_GE(plan["steps"].size(), 6u);
    EXPECT_EQ(plan["steps"][0]["side"], "left");
    EXPECT_EQ(plan["steps"][1]["side"], "right");
    EXPECT_TRUE(plan["steps"][0]["start"].get<bool>());
    EXPECT_FALSE(plan["steps"][2]["start"].get<bool>());
    for (std::size_t i = 3; i < plan["steps"].size(); ++i) {
      EXPECT_NE(plan["steps"][i]["side"], plan["steps"][i - 1]["side"]) << input << " step " << i;
    }
    const nlohmann::json& last = plan["steps"].back();
    EXPECT_EQ(last["patch"].size(), 6u);  // the six patch fields
    EXPECT_EQ(last["map_index"].is_null(), input == "scan.pcd");
    EXPECT_GT(plan["stats"]["expansions"].get<int>(), 0);
    EXPECT_LE(plan["closest_distance"].get<double>(), 0.15);
    EXPECT_GT(fs::file_size(*dir_ / "plan.png"), 1000u);
    std::ifstream html(*dir_ / "plan.html");
    const std::string page((std::istreambuf_iterator<char>(html)),
                           std::istreambuf_iterator<char>());
    EXPECT_NE(page.find("\"side\":\"left\""), std::string::npos);
  }
}

TEST_F(PlanCli, NoPlanExitsOneWithTheReason) {
  const test::CommandResult r = Cli("plan " + Path("map.json") +
                                    " --start 0.55,-0.25,0 --goal 9,9 --out " + Path("none.json"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("plan: no plan: no stable foothold within"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("closest stance"), std::string::npos) << r.err;
  EXPECT_EQ(Json("none.json")["status"], "goal_cut_off");
  const test::CommandResult start = Cli(
      "plan " + Path("map.json") + " --start 9,9,0 --goal 1,0 --quiet --out " + Path("none.json"));
  EXPECT_EQ(start.exit_code, 1);
  EXPECT_EQ(Json("none.json")["status"], "no_start");
}

TEST_F(PlanCli, BadArgumentsAndFilesAreReported) {
  EXPECT_EQ(Cli("plan " + Path("map.json") + " --goal 1,0").exit_code, 2);  // no --start
  EXPECT_EQ(Cli("plan " + Path("map.json") + " --start 1,0 --goal 1,0").exit_code, 2);
  const test::CommandResult weight =
      Cli("plan " + Path("map.json") + " --start 0.5,0,0 --goal 1,0 --weight 0.5");
  EXPECT_NE(weight.exit_code, 0);
  EXPECT_NE(weight.err.find("heuristic_weight = 0.5"), std::string::npos) << weight.err;
  {
    std::ofstream robot(*dir_ / "robot.yaml");
    robot << "max_step_up: 0.2\n";
  }
  const test::CommandResult robot =
      Cli("plan " + Path("map.json") + " --start 0.5,0,0 --goal 1,0 --robot " + Path("robot.yaml"));
  EXPECT_EQ(robot.exit_code, 3) << robot.err;
  EXPECT_NE(robot.err.find("key 'max_step_up': unknown key"), std::string::npos) << robot.err;
  const test::CommandResult foot =
      Cli("plan " + Path("map.json") + " --start 0.5,0,0 --goal 1,0 --foot sphere:0.03");
  EXPECT_NE(foot.exit_code, 0);
  EXPECT_NE(foot.err.find("was made for the foot rect:0.2x0.1"), std::string::npos) << foot.err;
  EXPECT_EQ(Cli("plan " + Path("missing.json") + " --start 0.5,0,0 --goal 1,0").exit_code, 3);
}

}  // namespace
}  // namespace foothold
