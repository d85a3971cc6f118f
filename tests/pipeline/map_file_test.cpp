// The map file (map_file.h): its fields, its round trip, and that it is a patch file.
#include "foothold/pipeline/map_file.h"

#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/io/patch_json.h"
#include "pipeline/scene_cloud.h"
#include "support/test_data.h"

namespace foothold {
namespace {

class MapFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    foot_ = ParseFoot("rect:0.20x0.10");
    PipelineOptions options;
    options.seed_count = 40;
    result_ = std::make_unique<PipelineResult>(
        RunPipeline(test::SceneScan(160, 120).cloud, *foot_, options));
    json_ = MapFileToJson(*result_, *foot_);
  }
  std::unique_ptr<Foot> foot_;
  std::unique_ptr<PipelineResult> result_;
  nlohmann::json json_;
};

TEST_F(MapFileTest, HasTheDocumentedFields) {
  EXPECT_EQ(json_["foot"], "rect:0.2x0.1");
  EXPECT_EQ(json_["up"], nlohmann::json({0.0, 0.0, 1.0}));
  EXPECT_EQ(json_["seeds"], 40);
  int total = 0;
  for (const char* k : {"foothold", "no_patch", "rejected", "too_steep", "no_contact"}) {
    total += json_["outcomes"][k].get<int>();
  }
  EXPECT_EQ(total, 40);
  EXPECT_EQ(json_["outcomes"]["foothold"].get<int>() - json_["outcomes"]["outranked"].get<int>(),
            static_cast<int>(json_["patches"].size()));
  ASSERT_FALSE(json_["patches"].empty());
  for (const nlohmann::json& p : json_["patches"]) {
    for (const char* k : {"surface", "boundary", "k", "d", "r", "t", "seed", "num_points", "valid",
                          "residual", "coverage", "fit_status", "contained", "yaw_intervals",
                          "contact", "slope", "score", "score_terms", "foothold"}) {
      EXPECT_TRUE(p.contains(k)) << k;
    }
    EXPECT_TRUE(p["valid"].get<bool>());
    for (const char* k :
         {"pose", "points_world", "type", "stable", "margin", "positive_residual"}) {
      EXPECT_TRUE(p["contact"].contains(k)) << k;
    }
    EXPECT_GT(p["score"].get<double>(), 0.0);
  }
}

TEST_F(MapFileTest, RoundTrips) {
  const MapFile back = MapFileFromJson(json_);
  EXPECT_EQ(back.foot, "rect:0.2x0.1");
  EXPECT_EQ(back.map.patches().size(), result_->map.patches().size());
  EXPECT_EQ(back.map.ToJson(), result_->map.ToJson());
  EXPECT_EQ(back.extra["seeds"], 40);
  const std::filesystem::path dir = test::MakeTempDir("map_file");
  WriteMapFile(dir / "map.json", *result_, *foot_);
  EXPECT_EQ(ReadMapFile(dir / "map.json").map.ToJson(), result_->map.ToJson());
  // The text: the JSON indented by 2 with a final newline, from the result or its JSON.
  std::ifstream in(dir / "map.json", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, json_.dump(2) + "\n");
  EXPECT_EQ(MapFileText(*result_, *foot_), text);
  EXPECT_EQ(MapFileText(json_), text);
  WriteMapFile(dir / "again.json", json_);
  EXPECT_EQ(ReadMapFile(dir / "again.json").map.ToJson(), result_->map.ToJson());
  try {
    WriteMapFile(dir / "no-such-dir" / "map.json", json_);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-dir"), std::string::npos) << e.what();
  }
  // A patch file: every foothold reads back as a patch with its fields.
  const PatchFile patches = ReadPatches(dir / "map.json");
  ASSERT_EQ(patches.patches.size(), json_["patches"].size());
  EXPECT_EQ(patches.extra["foot"], "rect:0.2x0.1");
  std::ofstream(dir / "bad.json") << "{\"up\": [0, 0, 1], \"cell_size\": 0.1, \"patches\": 3}";
  EXPECT_THROW(ReadMapFile(dir / "bad.json"), ParseError);
  std::ofstream(dir / "broken.json") << "{";
  EXPECT_THROW(ReadMapFile(dir / "broken.json"), ParseError);
  EXPECT_THROW(ReadMapFile(dir / "missing.json"), ParseError);
  std::filesystem::remove_all(dir);
}

// A foothold's typed parts are read back as strictly as they are written: a bad field is named
// by its JSON path, after the file.
TEST_F(MapFileTest, ABadFootholdFieldIsNamed) {
  ASSERT_FALSE(json_["patches"].empty());
  nlohmann::json bent = json_;
  bent["patches"][0]["contact"]["pose"]["t"][1] = "a";
  const std::filesystem::path dir = test::MakeTempDir("map_file_bad");
  std::ofstream(dir / "bent.json") << bent.dump();
  try {
    ReadMapFile(dir / "bent.json");
    ADD_FAILURE() << "no throw";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "bent.json: patches[0].contact.pose.t[1] = \"a\": must be a number"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace foothold
