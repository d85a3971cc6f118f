// End-to-end: the built `foothold info` on real and bad files.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_data.h"

namespace foothold {
namespace {

std::string Cli() { return FOOTHOLD_CLI_PATH; }

std::string Quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

TEST(CliInfo, RealCompressedPcdAsText) {
  FOOTHOLD_REAL_DATA_FILE(path, "region_growing_rgb_tutorial.pcd");
  const test::CommandResult r = test::RunCommand(Cli() + " info " + Quoted(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("points:       307200\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("valid points: 259847\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("organization: 640x480\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bounds (m):   x ["), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rgb (F 4 1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("orientation (w x y z) (0, 1, 0, 0)"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(CliInfo, RealPcdAsJson) {
  FOOTHOLD_REAL_DATA_FILE(path, "tilted-steps.pcd");
  const test::CommandResult r = test::RunCommand(Cli() + " info --json " + Quoted(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"], 181648);
  EXPECT_EQ(j["valid_points"], 181648);
  EXPECT_EQ(j["organized"], false);
  EXPECT_EQ(j["height"], 1);
  EXPECT_TRUE(j["viewpoint"].is_null());
  ASSERT_EQ(j["fields"].size(), 3u);
  EXPECT_EQ(j["fields"][0]["name"], "x");
  EXPECT_EQ(j["fields"][0]["type"], "F");
  EXPECT_EQ(j["fields"][0]["size"], 4);
  const double floor_z = -0.02;  // SOURCES.md: the floor is at z ~ -0.02, blocks above it.
  EXPECT_LT(j["bounds"]["min"][2].get<double>(), floor_z);
  EXPECT_GT(j["bounds"]["max"][2].get<double>(), 0.36);
}

TEST(CliInfo, RealDepthImage) {
  FOOTHOLD_REAL_DATA_FILE(path, "TUM_depth.png");
  const test::CommandResult r = test::RunCommand(
      Cli() + " info --json --depth-scale 5000 --intrinsics 525,525,319.5,239.5 " + Quoted(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "png");
  EXPECT_EQ(j["valid_points"], 248250);
  EXPECT_EQ(j["width"], 640);
  EXPECT_EQ(j["height"], 480);
  // Without intrinsics the depth image cannot be back-projected: an input error naming the flag.
  const test::CommandResult no = test::RunCommand(Cli() + " info " + Quoted(path));
  EXPECT_EQ(no.exit_code, 3);
  EXPECT_NE(no.err.find("--intrinsics"), std::string::npos) << no.err;
  EXPECT_NE(no.err.find(path.string()), std::string::npos) << no.err;
}

TEST(CliInfo, MissingFile) {
  const std::string missing = "/nonexistent/foothold/cloud.pcd";
  const test::CommandResult r = test::RunCommand(Cli() + " info " + missing);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
}

TEST(CliInfo, BadFiles) {
  const std::filesystem::path dir = test::MakeTempDir("cli_info");
  const std::filesystem::path bad = dir / "bad.pcd";
  std::ofstream(bad) << "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n"
                        "DATA ascii\n1 2\n";
  test::CommandResult r = test::RunCommand(Cli() + " info " + Quoted(bad));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(bad.string() + ":2: no field z"), std::string::npos) << r.err;
  const std::filesystem::path text = dir / "notes.txt";
  std::ofstream(text) << "hello\n";
  r = test::RunCommand(Cli() + " info " + Quoted(text));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("unknown cloud format"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

TEST(CliInfo, UsageErrors) {
  EXPECT_EQ(test::RunCommand(Cli() + " info").exit_code, 2);  // CLOUD is required.
  EXPECT_EQ(test::RunCommand(Cli() + " info x.png --intrinsics 1,2").exit_code, 2);
  EXPECT_EQ(test::RunCommand(Cli() + " info x.png --depth-scale abc").exit_code, 2);
}

}  // namespace
}  // namespace foothold
