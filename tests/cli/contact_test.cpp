// End-to-end tests of `foothold contact`: the built CLI on patch files, its JSON read back.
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

const char* const kPatches = R"({"patches": [
  {"surface": "plane", "boundary": "rectangle", "k": [0, 0], "d": [0.15, 0.08],
   "r": [0, 0, 0.3], "t": [0, 0, 0]},
  {"surface": "plane", "boundary": "circle", "k": [0, 0], "d": [0.05],
   "r": [0, 0, 0], "t": [1, 0, 0]},
  {"surface": "sphere", "boundary": "circle", "k": [-3.0], "d": [0.15],
   "r": [0, 0, 0], "t": [2, 0, 0.1]}]})";

class ContactCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::MakeTempDir("contact_cli");
    patches_ = dir_ / "patches.json";
    std::ofstream(patches_) << kPatches;
  }
  void TearDown() override { fs::remove_all(dir_); }

  static test::CommandResult Run(const std::string& args) {
    return test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' contact " + args);
  }
  std::string Patches() const { return "--patch '" + patches_.string() + "'"; }

  fs::path dir_;
  fs::path patches_;
};

TEST_F(ContactCli, OneObjectPerPatchInOrder) {
  const test::CommandResult r = Run(Patches() + " --foot rect:0.20x0.10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  ASSERT_EQ(out["contacts"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(out["contacts"][i]["patch"], i);

  // A 20 x 10 cm sole fits the 30 x 16 cm rectangle near yaw 0 and pi, as a full surface.
  const nlohmann::json& flat = out["contacts"][0];
  EXPECT_TRUE(flat["contained"].get<bool>());
  ASSERT_FALSE(flat["yaw_intervals"].empty());
  EXPECT_EQ(flat["contact"]["type"], "surface");
  EXPECT_TRUE(flat["contact"]["stable"].get<bool>());
  EXPECT_NEAR(flat["contact"]["support_area"].get<double>(), 0.02, 1e-12);

  // It does not fit a 5 cm circle at any yaw: no contact, with a reason.
  const nlohmann::json& small = out["contacts"][1];
  EXPECT_FALSE(small["contained"].get<bool>());
  EXPECT_TRUE(small["contact"].is_null());
  EXPECT_FALSE(small["reason"].get<std::string>().empty());

  // A dome touches at its apex: one point, not stable for a flat sole.
  const nlohmann::json& dome = out["contacts"][2];
  EXPECT_EQ(dome["contact"]["type"], "points");
  EXPECT_FALSE(dome["contact"]["stable"].get<bool>());
}

TEST_F(ContactCli, AYawOutsideTheValidSetGivesANullContactWithItsReason) {
  const test::CommandResult r = Run(Patches() + " --foot rect:0.20x0.10 --yaw 1.5707963");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  const nlohmann::json& flat = out["contacts"][0];
  EXPECT_TRUE(flat["contained"].get<bool>());
  EXPECT_TRUE(flat["contact"].is_null());
  EXPECT_NE(flat["reason"].get<std::string>().find("yaw"), std::string::npos) << flat["reason"];
}

TEST_F(ContactCli, ASphericalFootTurnsFreely) {
  const test::CommandResult r = Run(Patches() + " --foot sphere:0.03");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  const nlohmann::json& flat = out["contacts"][0]["yaw_intervals"];
  ASSERT_EQ(flat.size(), 1u);
  EXPECT_EQ(flat[0][0].get<double>(), 0.0);
  EXPECT_NEAR(flat[0][1].get<double>(), 2 * M_PI, 1e-15);
}

TEST_F(ContactCli, BadInputsExitWithInputErrorOnStderr) {
  test::CommandResult r = Run(Patches() + " --foot rect:-0.2x0.1");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("rect:-0.2x0.1"), std::string::npos) << r.err;
  r = Run("--patch '" + (dir_ / "missing.json").string() + "' --foot sphere:0.05");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
  r = Run(Patches());
  EXPECT_EQ(r.exit_code, 2) << "missing --foot is a usage error";
}

}  // namespace
}  // namespace foothold
