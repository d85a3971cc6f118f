// The multi-frame mapper (mapping/mapper.h): one frame gives the pipeline's own map; a frame seen
// twice duplicates nothing; changes replace what they show; the rolling region keeps the map's
// size flat; the result does not depend on the thread count; bad options fail cleanly.
#include "foothold/mapping/mapper.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/geometry/so3.h"
#include "foothold/mapping/mapper_json.h"
#include "foothold/scene/primitives.h"
#include "mapping/mapping_test_util.h"
#include "support/thrown_message.h"

namespace foothold {
namespace {

using test::ThrownMessage;

MapperOptions ZUp() {
  MapperOptions o;
  o.pipeline.up_W = Eigen::Vector3d::UnitZ();
  return o;
}

const Foot& Sole() {
  static const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  return *foot;
}

TEST(MapperOptions, EveryRuleFailsWithItsName) {
  const auto fails = [](const std::function<void(MapperOptions&)>& edit) {
    MapperOptions o;
    edit(o);
    return ThrownMessage([&] { o.Validate(); });
  };
  EXPECT_EQ(fails([](MapperOptions&) {}), "(no throw)");
  EXPECT_EQ(fails([](MapperOptions& o) { o.pipeline.max_slope_deg = 95; }),
            "pipeline.max_slope_deg = 95: must be in (0, 90] (degrees)");
  EXPECT_EQ(fails([](MapperOptions& o) {
              o.pipeline.seed_points_W.push_back({0, 0, 0});
            }),
            "pipeline.seed_points_W.size() = 1: must be 0 (each frame picks its own seeds)");
  EXPECT_EQ(fails([](MapperOptions& o) { o.pipeline.viewpoint_W = Eigen::Vector3d::Zero(); }),
            "pipeline.viewpoint_W = given: must be absent (each frame's normals point to its own "
            "sensor)");
  EXPECT_EQ(fails([](MapperOptions& o) { o.region_radius_m = 0; }),
            "region_radius_m = 0: must be > 0 (m; infinity keeps every foothold)");
  EXPECT_EQ(fails([](MapperOptions& o) { o.same_surface_angle_deg = 90; }),
            "same_surface_angle_deg = 90: must be in (0, 90) (degrees)");
  EXPECT_EQ(fails([](MapperOptions& o) { o.surface_sigmas = 0; }),
            "surface_sigmas = 0: must be finite and > 0");
  EXPECT_EQ(fails([](MapperOptions& o) { o.pose_error_m = -1; }),
            "pose_error_m = -1: must be finite and >= 0 (m)");
  EXPECT_EQ(fails([](MapperOptions& o) { o.pose_error_deg = 11; }),
            "pose_error_deg = 11: must be in [0, 10] (degrees)");
  EXPECT_EQ(fails([](MapperOptions& o) { o.merge_distance_m = std::nan(""); }),
            "merge_distance_m = nan: must be finite and >= 0 (m; 0: half the cell size)");
  EXPECT_EQ(fails([](MapperOptions& o) { o.min_seen_points = 0; }),
            "min_seen_points = 0: must be >= 1");
  EXPECT_EQ(fails([](MapperOptions& o) { o.min_consistent_share = 1; }),
            "min_consistent_share = 1: must be in [0, 1)");
  EXPECT_EQ(fails([](MapperOptions& o) { o.max_judge_points = 0; }),
            "max_judge_points = 0: must be >= 1");
  MapperOptions bad;
  bad.region_radius_m = -1;
  EXPECT_THROW(Mapper(Sole(), bad), std::invalid_argument);
}

TEST(Mapper, HasNoMapBeforeTheFirstFrame) {
  const Mapper mapper(Sole(), ZUp());
  EXPECT_THROW(mapper.map(), std::logic_error);
  EXPECT_EQ(mapper.frames(), 0u);
}

// One frame already in W (identity pose): the mapper's map is the pipeline's, entry for entry,
// less the footholds that repeat one of the same surface within the merge distance.
TEST(Mapper, OneFrameGivesThePipelinesMap) {
  const test::WalkFrames walk = test::MakeWalk(WalkOptions{.frames = 1}, 320, 240);
  Mapper mapper(Sole(), ZUp());
  const MapUpdate u = mapper.Add(walk.scans[0].cloud, Pose());
  PipelineOptions pipeline = ZUp().pipeline;
  const PipelineResult direct = RunPipeline(walk.scans[0].cloud, Sole(), pipeline);
  const PatchMap& map = mapper.map();
  ASSERT_GT(map.patches().size(), 20u);
  EXPECT_EQ(u.footholds, direct.map.patches().size());
  EXPECT_EQ(map.patches().size() + u.merged, direct.map.patches().size());
  EXPECT_EQ(u.added, direct.map.patches().size());
  EXPECT_EQ(u.replaced + u.outranked + u.changed + u.evicted, 0u);
  EXPECT_EQ(test::DuplicatePairs(map, 0.5 * map.cell_size_m()), 0u);
  std::size_t found = 0;
  for (const MapPatch& p : map.patches()) {
    for (const MapPatch& q : direct.map.patches()) {
      if (p.p_W == q.p_W && p.score == q.score) ++found;
    }
    EXPECT_EQ(p.extra["frame"], 0);
  }
  EXPECT_EQ(found, map.patches().size());
  EXPECT_EQ(mapper.cell_size_m(), direct.map.cell_size_m());
  EXPECT_EQ(mapper.up().source, UpSource::kGiven);
}

// The same frame again: every foothold is seen again, nothing is added or doubled.
TEST(Mapper, TheSameFrameTwiceDuplicatesNothing) {
  const test::WalkFrames walk = test::MakeWalk(WalkOptions{.frames = 1}, 320, 240);
  const Pose& X_WC = walk.truth.cameras[0].X_WC;
  const PointCloud cloud_C = test::SensorCloud(walk.scans[0], X_WC);
  Mapper mapper(Sole(), MapperOptions{});
  const MapUpdate first = mapper.Add(cloud_C, X_WC);
  const MapUpdate second = mapper.Add(cloud_C, X_WC);
  EXPECT_EQ(second.footholds, first.footholds);
  EXPECT_EQ(second.merged, second.footholds);
  EXPECT_EQ(second.added + second.replaced + second.changed, 0u);
  EXPECT_EQ(second.map_size, first.map_size);
  EXPECT_NEAR(second.surface_offset_m, 0.0, 1e-9);
  EXPECT_FALSE(second.pose_suspect);
  for (const MapPatch& p : mapper.map().patches()) EXPECT_GE(p.extra["observations"], 2);
  // Up was found on the first frame in its camera frame and carried into W: the scene's +z.
  EXPECT_EQ(mapper.up().source, UpSource::kSurfaces);
  EXPECT_GT(mapper.up().up_W.z(), std::cos(2.0 * M_PI / 180.0));
}

TEST(Mapper, TheResultDoesNotDependOnTheThreadCount) {
  const test::WalkFrames walk = test::MakeWalk(WalkOptions{.frames = 3}, 320, 240);
  std::vector<std::vector<std::pair<Eigen::Vector3d, double>>> maps;
  for (int threads : {1, 2}) {
    MapperOptions o;
    o.pipeline.threads = threads;
    Mapper mapper(Sole(), o);
    for (std::size_t i = 0; i < 3; ++i) {
      const Pose& X_WC = walk.truth.cameras[i].X_WC;
      mapper.Add(test::SensorCloud(walk.scans[i], X_WC), X_WC);
    }
    maps.emplace_back();
    for (const MapPatch& p : mapper.map().patches()) maps.back().emplace_back(p.p_W, p.score);
  }
  EXPECT_EQ(maps[0], maps[1]);
}

// Frames analysed out of order (as on several machines) and fused in order give Add's map; an
// analysis made with other options is refused.
TEST(Mapper, AnalysedFramesFusedInOrderGiveAddsMap) {
  const test::WalkFrames walk = test::MakeWalk(WalkOptions{.frames = 3}, 320, 240);
  std::vector<PointCloud> clouds;
  for (std::size_t i = 0; i < 3; ++i) {
    clouds.push_back(test::SensorCloud(walk.scans[i], walk.truth.cameras[i].X_WC));
  }
  const MapperOptions options;
  Mapper added(Sole(), options);
  for (std::size_t i = 0; i < 3; ++i) added.Add(clouds[i], walk.truth.cameras[i].X_WC);
  const UpEstimate up = MapperWorldUp(clouds[0], walk.truth.cameras[0].X_WC, options);
  std::vector<FrameAnalysis> analyses(3);
  for (std::size_t i = 3; i-- > 0;) {
    analyses[i] = AnalyzeFrame(clouds[i], walk.truth.cameras[i].X_WC, Sole(), options, up.up_W);
  }
  // Each analysis goes through its JSON, as CBOR (what the Dask path sends between machines).
  Mapper fused(Sole(), options);
  fused.set_up(up);
  for (const FrameAnalysis& a : analyses) {
    const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(FrameAnalysisToJson(a));
    fused.Fuse(FrameAnalysisFromJson(nlohmann::json::from_cbor(bytes)));
  }
  ASSERT_EQ(fused.map().patches().size(), added.map().patches().size());
  for (std::size_t i = 0; i < fused.map().patches().size(); ++i) {
    EXPECT_EQ(fused.map().patches()[i].p_W, added.map().patches()[i].p_W);
    EXPECT_EQ(fused.map().patches()[i].extra, added.map().patches()[i].extra);
  }
  EXPECT_EQ(fused.up().explanation, added.up().explanation);
  EXPECT_THROW(fused.set_up(up), std::logic_error);
  MapperOptions coarse = options;
  coarse.pipeline.cell_size_m = 0.3;
  const FrameAnalysis other =
      AnalyzeFrame(clouds[0], walk.truth.cameras[0].X_WC, Sole(), coarse, up.up_W);
  EXPECT_THROW(fused.Fuse(other), std::invalid_argument);
  FrameAnalysis tilted = analyses[0];
  tilted.up_W = Eigen::Vector3d::UnitX();
  EXPECT_THROW(fused.Fuse(tilted), std::invalid_argument);
  EXPECT_THROW(AnalyzeFrame(clouds[0], Pose(), Sole(), options, Eigen::Vector3d::Zero()),
               std::invalid_argument);
  nlohmann::json bad = FrameAnalysisToJson(analyses[0]);
  bad["judge_points"].push_back(1.0);
  EXPECT_EQ(ThrownMessage([&] { FrameAnalysisFromJson(bad); }),
            "FrameAnalysis.judge_points.size() = " + std::to_string(bad["judge_points"].size()) +
                ": must be a multiple of 3 (x y z ...)");
  bad.erase("sensor");
  EXPECT_EQ(ThrownMessage([&] { FrameAnalysisFromJson(bad); }).find("FrameAnalysis.judge_points"),
            0u);
  nlohmann::json no_sensor = FrameAnalysisToJson(analyses[0]);
  no_sensor.erase("sensor");
  EXPECT_EQ(ThrownMessage([&] { FrameAnalysisFromJson(no_sensor); }),
            "FrameAnalysis.sensor = (missing): is required");
}

// A box on the ground, seen, then taken away (and the other way round): the frame that shows the
// change replaces what it shows.
TEST(Mapper, AChangeTheFrameShowsIsReplaced) {
  Terrain bare;
  bare.Add("ground", GroundPlane(0.0));
  Terrain boxed = bare;
  boxed.Add("box", Box(Pose(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.1, 0.0, 0.1)),
                       Eigen::Vector3d(0.25, 0.25, 0.1)));
  const WalkOptions still{.frames = 1,
                          .eye_height_m = 1.0,
                          .pitch_deg = 45.0,
                          .start_x_m = 0.0,
                          .end_x_m = 0.0,
                          .sway_m = 0.0,
                          .yaw_sway_deg = 0.0};
  const test::WalkFrames with_box = test::MakeWalk(still, 320, 240, boxed);
  const test::WalkFrames without = test::MakeWalk(still, 320, 240, bare, 7);
  const Pose& X_WC = with_box.truth.cameras[0].X_WC;
  const auto on_box = [](const MapPatch& p) {
    return std::abs(p.p_W.x() - 1.1) < 0.25 && std::abs(p.p_W.y()) < 0.25;
  };
  for (bool removed : {true, false}) {
    Mapper mapper(Sole(), ZUp());
    const test::WalkFrames& before = removed ? with_box : without;
    const test::WalkFrames& after = removed ? without : with_box;
    mapper.Add(test::SensorCloud(before.scans[0], X_WC), X_WC);
    const std::size_t high_before =
        std::count_if(mapper.map().patches().begin(), mapper.map().patches().end(),
                      [](const MapPatch& p) { return p.p_W.z() > 0.1; });
    EXPECT_EQ(high_before > 0, removed);
    const MapUpdate u = mapper.Add(test::SensorCloud(after.scans[0], X_WC), X_WC);
    std::cout << (removed ? "removed" : "added") << ": replaced " << u.replaced << ", changed "
              << u.changed << ", merged " << u.merged << "\n";
    EXPECT_GT(u.replaced + u.changed, 0u);
    for (const MapPatch& p : mapper.map().patches()) {
      if (!on_box(p)) continue;
      // Over the box's footprint only its top is true after the change (or the ground once the
      // box is gone).
      if (removed) {
        EXPECT_LT(p.p_W.z(), 0.05) << p.p_W.transpose();
      } else {
        EXPECT_GT(p.p_W.z(), 0.15) << p.p_W.transpose();
      }
    }
  }
}

// A long walk over flat ground: with the region, the map's cell count stays bounded.
TEST(Mapper, TheRollingRegionKeepsTheMapSizeFlat) {
  Terrain flat;
  flat.Add("ground", GroundPlane(0.0));
  WalkOptions walk{.frames = 40,
                   .eye_height_m = 0.8,
                   .pitch_deg = 40.0,
                   .start_x_m = 0.0,
                   .end_x_m = 8.0,
                   .sway_m = 0.2,
                   .yaw_sway_deg = 10.0};
  const test::WalkFrames frames = test::MakeWalk(walk, 160, 120, flat);
  MapperOptions o = ZUp();
  o.region_radius_m = 2.0;
  Mapper mapper(Sole(), o);
  std::vector<std::size_t> sizes;
  std::size_t evicted = 0;
  for (std::size_t i = 0; i < frames.scans.size(); ++i) {
    const Pose& X_WC = frames.truth.cameras[i].X_WC;
    const MapUpdate u = mapper.Add(test::SensorCloud(frames.scans[i], X_WC), X_WC);
    sizes.push_back(u.map_size);
    evicted += u.evicted;
  }
  const double cell = mapper.cell_size_m();
  // The disc of radius R holds at most pi (R / c + sqrt 2)^2 cells.
  const double bound = M_PI * std::pow(o.region_radius_m / cell + std::sqrt(2.0), 2);
  const std::size_t largest = *std::max_element(sizes.begin(), sizes.end());
  std::cout << "map sizes: frame 10 " << sizes[10] << ", 20 " << sizes[20] << ", 39 " << sizes[39]
            << ", largest " << largest << " (bound " << bound << "), evicted " << evicted << "\n";
  EXPECT_LE(static_cast<double>(largest), bound);
  EXPECT_GT(evicted, 100u);
  // Flat: the second half of the walk holds no more than the first half's largest map.
  const std::size_t first_half = *std::max_element(sizes.begin(), sizes.begin() + 20);
  const std::size_t second_half = *std::max_element(sizes.begin() + 20, sizes.end());
  EXPECT_LE(second_half, first_half + first_half / 10);
  // Every foothold is within the region of the last sensor position.
  for (const MapPatch& p : mapper.map().patches()) {
    EXPECT_LE((mapper.map().Ground(p.p_W) - mapper.map().Ground(mapper.sensor_W())).norm(),
              o.region_radius_m);
  }
}

}  // namespace
}  // namespace foothold
