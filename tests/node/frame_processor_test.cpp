// What the node makes of a cloud: in frames mode the map `foothold run` makes of it (up from the
// world frame when the cloud has a pose), in map mode the mapper's map over the clouds, both with
// the node's fields and the markers of that map; the config and the parameters layered as in
// the CLI; and the errors.
#include "frame_processor.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/mapping/mapper_json.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/pipeline/pipeline.h"
#include "mapping/mapping_test_util.h"
#include "support/test_data.h"
#include "support/thrown_message.h"

namespace foothold::node {
namespace {

constexpr const char* kFoot = "rect:0.20x0.10";

NodeOptions WithFoot(const std::string& foot, int threads = 1) {
  NodeOptions o;
  o.foot = foot;
  o.threads = threads;
  return o;
}

NodeOptions Frames() { return WithFoot(kFoot); }

// The map without the node's own fields.
nlohmann::json WithoutNodeFields(nlohmann::json map) {
  for (const char* field : {"frame_id", "stamp", "cloud"}) {
    EXPECT_TRUE(map.contains(field)) << field;
    map.erase(field);
  }
  return map;
}

TEST(FrameProcessor, FramesModeIsTheMapOfRunPipeline) {
  const test::WalkFrames walk = test::MakeWalk(WalkOptions{.frames = 1}, 320, 240);
  const Pose& X_WC = walk.truth.cameras[0].X_WC;
  const PointCloud cloud_C = test::SensorCloud(walk.scans[0], X_WC);
  FrameProcessor processor(Frames());
  const std::unique_ptr<Foot> foot = ParseFoot(kFoot);
  PipelineOptions options;
  options.threads = 1;

  // Without a pose: up is estimated, as `foothold run` does on a camera-frame cloud.
  const FrameOutput a = processor.Process({cloud_C, "camera", "12.000000500", 4, std::nullopt});
  EXPECT_EQ(WithoutNodeFields(a.map), MapFileToJson(RunPipeline(cloud_C, *foot, options), *foot));
  EXPECT_EQ(a.map["frame_id"], "camera");
  EXPECT_EQ(a.map["stamp"], "12.000000500");
  EXPECT_EQ(a.map["cloud"], 4);
  EXPECT_GT(a.footholds, 10u);
  EXPECT_EQ(a.footholds, a.map["patches"].size());
  EXPECT_NE(a.summary.find("cloud 4 (12.000000500): "), std::string::npos) << a.summary;
  EXPECT_EQ(a.markers.size(), 5u);
  EXPECT_EQ(a.markers[0].points_W.size(), 3u * 48 * 11 * a.footholds);

  // With a pose: up is the world's +z in the camera's frame.
  const FrameOutput b = processor.Process({cloud_C, "camera", "12.1", 5, X_WC});
  options.up_W = X_WC.R().transpose() * Eigen::Vector3d::UnitZ();
  EXPECT_EQ(WithoutNodeFields(b.map), MapFileToJson(RunPipeline(cloud_C, *foot, options), *foot));
}

TEST(FrameProcessor, MapModeIsTheMappersMapInTheWorldFrame) {
  const test::WalkFrames walk = test::MakeWalk(WalkOptions{.frames = 3}, 320, 240);
  NodeOptions o = Frames();
  o.mode = NodeMode::kMap;
  o.world_frame = "odom";
  o.region_m = 4.0;
  o.marker_resolution = 3;
  FrameProcessor processor(o);
  MapperOptions options;
  options.pipeline.threads = 1;
  options.pipeline.up_W = Eigen::Vector3d::UnitZ();
  options.region_radius_m = 4.0;
  Mapper mapper(*ParseFoot(kFoot), options);
  for (std::size_t i = 0; i < 3; ++i) {
    const Pose& X_WC = walk.truth.cameras[i].X_WC;
    const PointCloud cloud_C = test::SensorCloud(walk.scans[i], X_WC);
    const FrameOutput out = processor.Process({cloud_C, "camera", std::to_string(i), i, X_WC});
    const MapUpdate u = mapper.Add(cloud_C, X_WC);
    nlohmann::json expected = MapperMapFileJson(mapper);
    nlohmann::json update = MapUpdateToJson(u);
    nlohmann::json got = WithoutNodeFields(out.map);
    // The frame's wall times differ from run to run.
    for (nlohmann::json* j : {&update, &got["update"]}) {
      j->erase("ms");
      j->erase("fusion_ms");
    }
    expected["update"] = update;
    EXPECT_EQ(got, expected) << i;
    EXPECT_EQ(out.map["frame_id"], "odom");
    EXPECT_EQ(out.footholds, u.map_size);
    EXPECT_EQ(out.markers[0].points_W.size(), 3u * 24 * 5 * out.footholds);  // resolution 3
  }
  EXPECT_EQ(test::ThrownMessage([&] {
              processor.Process({test::SensorCloud(walk.scans[0], walk.truth.cameras[0].X_WC),
                                 "camera", "3", 3, std::nullopt});
            }),
            "cloud.X_WS = none: a cloud needs its pose in the world frame in map mode");
}

TEST(FrameProcessor, ConfigThenParameters) {
  const std::filesystem::path dir = test::MakeTempDir("frame_processor");
  const std::filesystem::path config = dir / "node.yaml";
  std::ofstream(config) << "foot: sphere:0.03\nseed_count: 40\nradius_m: 0.09\nthreads: 2\n";
  NodeOptions o;
  o.config = config.string();
  {
    const FrameProcessor p(o);
    EXPECT_EQ(p.foot(), "sphere:0.03");
    EXPECT_EQ(p.pipeline_options().seed_count, 40u);
    EXPECT_EQ(p.pipeline_options().radius_m, 0.09);
    EXPECT_EQ(p.pipeline_options().threads, 2);
  }
  o.foot = kFoot;
  o.seeds = 25;
  o.threads = 1;
  const FrameProcessor p(o);
  EXPECT_EQ(p.foot(), kFoot);
  EXPECT_EQ(p.pipeline_options().seed_count, 25u);
  EXPECT_EQ(p.pipeline_options().radius_m, 0.09);
  EXPECT_EQ(p.pipeline_options().threads, 1);
  // Without a config, the CLI's defaults: every core.
  EXPECT_EQ(FrameProcessor(WithFoot(kFoot, 0)).pipeline_options().threads, 0);
}

TEST(FrameProcessor, RejectsAMissingOrBadFootAndABadConfig) {
  EXPECT_NE(test::ThrownMessage([] { FrameProcessor{NodeOptions{}}; }).find("~foot = : must name"),
            std::string::npos);
  EXPECT_NE(
      test::ThrownMessage([] { FrameProcessor{WithFoot("wheel:2")}; }).find("~foot = wheel:2: "),
      std::string::npos);
  const std::filesystem::path dir = test::MakeTempDir("frame_processor_bad");
  std::ofstream(dir / "bad.yaml") << "radius_m: -1\n";
  NodeOptions o = Frames();
  o.config = (dir / "bad.yaml").string();
  EXPECT_THROW(FrameProcessor{o}, ParseError);
  o.config = (dir / "missing.yaml").string();
  EXPECT_THROW(FrameProcessor{o}, ParseError);
}

}  // namespace
}  // namespace foothold::node
