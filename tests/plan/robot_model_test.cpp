#include "foothold/plan/robot_model.h"

#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "support/test_data.h"

namespace foothold {
namespace {

std::string ParseMessage(const std::string& text) {
  try {
    ParseRobotModel(text, "robot.yaml");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no throw";
}

TEST(RobotModel, DefaultIsValidAndRoundTripsThroughYaml) {
  const RobotModel robot;
  EXPECT_NO_THROW(robot.Validate());
  const RobotModel back = ParseRobotModel(RobotModelToYaml(robot), "default");
  EXPECT_EQ(RobotModelToYaml(back), RobotModelToYaml(robot));
  EXPECT_EQ(back.foot, "rect:0.2x0.1");
}

TEST(RobotModel, TheShippedRobotFileIsTheDefault) {
  const RobotModel shipped = ReadRobotModel(test::SourceDir() / "config" / "robot.yaml");
  EXPECT_EQ(RobotModelToYaml(shipped), RobotModelToYaml(RobotModel{}));
}

TEST(RobotModel, KeysOverrideTheDefaults) {
  const RobotModel r = ParseRobotModel(
      "foot: sphere:0.03\nstance_width_m: 0.3\nmax_forward_m: 0.5\ncost:\n  step_cost: 0.4\n",
      "robot.yaml");
  EXPECT_EQ(r.foot, "sphere:0.03");
  EXPECT_EQ(r.stance_width_m, 0.3);
  EXPECT_EQ(r.max_forward_m, 0.5);
  EXPECT_EQ(r.cost.step_cost, 0.4);
  EXPECT_EQ(r.max_step_up_m, RobotModel{}.max_step_up_m);
}

TEST(RobotModel, BadFilesFailNamingTheKey) {
  EXPECT_NE(
      ParseMessage("stance_width: 0.2\n").find("robot.yaml:1: key 'stance_width': unknown key"),
      std::string::npos)
      << ParseMessage("stance_width: 0.2\n");
  EXPECT_NE(
      ParseMessage("max_forward_m: far\n").find("key 'max_forward_m': 'far' must be a number"),
      std::string::npos);
  EXPECT_NE(ParseMessage("cost:\n  step: 1\n").find("key 'cost.step': unknown key"),
            std::string::npos);
  EXPECT_NE(ParseMessage("max_step_up_m: -0.1\n").find("max_step_up_m = -0.1: must be"),
            std::string::npos);
  EXPECT_NE(ParseMessage("max_yaw_change_deg: 120\n").find("max_yaw_change_deg = 120"),
            std::string::npos);
  EXPECT_NE(ParseMessage("stance_width_m: 0.5\n").find("stance_width_m = 0.5: must be in"),
            std::string::npos);
  EXPECT_NE(ParseMessage("foot: hoof\n").find("foot = hoof"), std::string::npos);
  EXPECT_NE(ParseMessage("a: [1,\n").find("robot.yaml:"), std::string::npos);
  EXPECT_NE(ParseMessage("cost:\n  yaw_weight: -1\n").find("cost.yaw_weight = -1"),
            std::string::npos);
  EXPECT_THROW(ReadRobotModel("/nonexistent/robot.yaml"), ParseError);
}

}  // namespace
}  // namespace foothold
