// The pipeline on real sensor clouds (../shared/data/real, SOURCES.md there), checked for what a
// roboticist would expect: on a flat floor, planar patches with millimetre residuals and stable
// full-sole contacts with positive residuals of a few millimetres; on rough or curved ground
// (cinder blocks, a carpeted stair), curved patch types and partial contacts; the same map for
// the same random seed and any thread count.
//
// Each cloud's up (gravity's opposite in its frame) and viewpoint: tilted-steps.pcd is z up with
// the sensor at (0.248, 0.012, 1.806) (SOURCES.md); terrain_med.pcd is not gravity-aligned, its
// up is the mean normal of its ground patches, (-0.174, 0.012, 0.985) (measured with this
// pipeline at --max-slope 90), sensor at (-0.029, -0.007, 0.088); 0000_cloud.pcd is IMU-levelled
// with +x down, so up = (-1, 0, 0); region_growing_rgb_tutorial.pcd is a camera-frame cloud (y
// down, z forward) of a tilted camera whose floor normal is (0.066, -0.844, -0.532) (measured the
// same way), viewpoint the camera (the origin); table_scene_mug_stereo_textured.pcd is a
// camera-frame stereo cloud whose table top has the normal (0.013, -0.836, -0.549) (measured the
// same way).
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/io/cloud_io.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/pipeline/pipeline.h"
#include "support/test_data.h"

namespace foothold {
namespace {

struct Summary {
  int footholds = 0;
  int planes = 0;
  int curved = 0;
  int partial = 0;         ///< point or line contacts
  int surface = 0;         ///< of the planes: full-sole contacts
  int stable_surface = 0;  ///< of those: stable (not risky, footprint seen and supported)
  std::vector<double> plane_residuals_m;
  std::vector<double> plane_positive_residuals_m;
};

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The footholds of the map that `keep` accepts.
template <typename Keep>
Summary Summarize(const PipelineResult& result, Keep keep) {
  Summary s;
  for (const SeedResult& seed : result.seeds) {
    if (!seed.map_index.has_value() || !keep(seed)) continue;
    ++s.footholds;
    const Contact& contact = *seed.contact->contact;
    if (contact.set.type != ContactType::kSurface) ++s.partial;
    if (seed.fit.fit.patch->surface() != SurfaceType::kPlane) {
      ++s.curved;
      continue;
    }
    ++s.planes;
    s.surface += contact.set.type == ContactType::kSurface;
    s.stable_surface += contact.stable && contact.set.type == ContactType::kSurface;
    s.plane_residuals_m.push_back(seed.fit.fit.rms_distance_m);
    s.plane_positive_residuals_m.push_back(contact.residual->rms_m);
  }
  std::cout << s.footholds << " footholds: " << s.planes << " planes (median residual "
            << 1e3 * Median(s.plane_residuals_m) << " mm, median positive residual "
            << 1e3 * Median(s.plane_positive_residuals_m) << " mm, " << s.stable_surface
            << " stable full-sole contacts), " << s.curved << " curved, " << s.partial
            << " partial contacts\n";
  return s;
}

PipelineResult RunOn(const std::filesystem::path& path, const PipelineOptions& options) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  return RunPipeline(ReadCloud(path), *foot, options);
}

void ExpectFlatFloor(const Summary& s) {
  EXPECT_GE(s.footholds, 10);
  // Most are planes; the others are nearly flat paraboloids where the neighborhood takes in
  // a chair leg, a box edge or a wall.
  EXPECT_GE(s.planes, 0.45 * s.footholds);
  // Every plane gives a full-sole contact; a few are not stable, each for a footprint reason (a
  // cell of the sole over unseen ground, too little support, or points high above the sole: a
  // chair leg, a box edge) or a risky positive residual.
  EXPECT_EQ(s.surface, s.planes);
  EXPECT_GE(s.stable_surface, 0.9 * s.planes);
  EXPECT_LT(Median(s.plane_residuals_m), 0.006);
  const double pr = Median(s.plane_positive_residuals_m);
  EXPECT_GT(pr, 0.0005);
  EXPECT_LT(pr, 0.008);
}

TEST(PipelineReal, TiltedStepsFloorIsPlanarWithFullSoleContacts) {
  FOOTHOLD_REAL_DATA_FILE(path, "tilted-steps.pcd");
  PipelineOptions options;
  options.seed_count = 200;
  options.viewpoint_W = Eigen::Vector3d(0.248, 0.012, 1.806);
  options.threads = 0;
  const PipelineResult result = RunOn(path, options);
  // The floor: z ~ -0.02 m, level.
  const Summary floor = Summarize(result, [](const SeedResult& s) {
    return std::abs(s.contact->contact->X_WS.t().z() + 0.02) < 0.03 &&
           s.slope_rad < 3.0 * M_PI / 180.0;
  });
  ExpectFlatFloor(floor);
  EXPECT_GE(floor.planes, 0.7 * floor.footholds);
}

TEST(PipelineReal, CameraFrameFloorIsPlanarWithFullSoleContacts) {
  FOOTHOLD_REAL_DATA_FILE(path, "region_growing_rgb_tutorial.pcd");
  PipelineOptions options;
  options.seed_count = 200;
  options.up_W = Eigen::Vector3d(0.066, -0.844, -0.532);
  options.threads = 0;
  const PipelineResult result = RunOn(path, options);
  // The floor within 2.5 m of the camera (farther, the depth noise reaches centimetres).
  const Summary floor = Summarize(result, [](const SeedResult& s) {
    return s.slope_rad < 5.0 * M_PI / 180.0 && s.contact->contact->X_WS.t().norm() < 2.5;
  });
  ExpectFlatFloor(floor);
  // With the default up (+z, for world-frame clouds) the floor is too steep everywhere.
  PipelineOptions wrong = options;
  wrong.up_W = Eigen::Vector3d::UnitZ();
  EXPECT_LT(RunOn(path, wrong).map.patches().size(), result.map.patches().size() / 4);
}

TEST(PipelineReal, CinderBlocksGiveCurvedPatchesAndPartialContacts) {
  FOOTHOLD_REAL_DATA_FILE(path, "terrain_med.pcd");
  PipelineOptions options;
  options.seed_count = 200;
  options.up_W = Eigen::Vector3d(-0.174, 0.012, 0.985);
  options.viewpoint_W = Eigen::Vector3d(-0.029, -0.007, 0.088);
  options.threads = 0;
  const Summary s = Summarize(RunOn(path, options), [](const SeedResult&) { return true; });
  EXPECT_GE(s.footholds, 10);
  EXPECT_GE(s.curved, 1);
  EXPECT_GE(s.partial, 1);
}

TEST(PipelineReal, CarpetedStairGivesCurvedPatchesAndPartialContacts) {
  FOOTHOLD_REAL_DATA_FILE(path, "0000_cloud.pcd");
  PipelineOptions options;
  options.seed_count = 200;
  options.up_W = Eigen::Vector3d(-1.0, 0.0, 0.0);
  options.threads = 0;
  const Summary s = Summarize(RunOn(path, options), [](const SeedResult&) { return true; });
  EXPECT_GE(s.footholds, 10);
  EXPECT_GE(s.curved, s.footholds / 2);
  EXPECT_GE(s.partial, s.footholds / 4);
}

// A stereo cloud of a table top with a mug, 1 m from the camera, with holes where the stereo
// matching found no texture (and behind the mug): validation rejects 201 of 300 seeds (measured:
// 149 by coverage, 43 by residual, 9 by curvature extent; the one rejected neighborhood examined
// by hand has a hole of ~10 empty coverage cells), and what is left on the table are level,
// nearly flat patches (noise-level curvature makes most cylindric) with ~1 mm residuals and
// stable contacts. Measured at 300 seeds: 4 footholds in the map, residuals 0.8-5.1 mm, positive
// residuals 0.6-0.7 mm.
TEST(PipelineReal, TableTopGivesLevelFlatFootholds) {
  FOOTHOLD_REAL_DATA_FILE(path, "table_scene_mug_stereo_textured.pcd");
  PipelineOptions options;
  options.seed_count = 300;
  // Spread seeds: 300 of them over the points put about a hundred on the table, where the
  // default ground seeds have only 76 places (the table's ground cells; 2 footholds).
  options.seed_method = SeedMethod::kSpread;
  options.up_W = Eigen::Vector3d(0.013, -0.836, -0.549);
  options.threads = 0;
  const PipelineResult result = RunOn(path, options);
  const Summary table = Summarize(result, [](const SeedResult& s) {
    return s.slope_rad < 5.0 * M_PI / 180.0 && s.contact->contact->X_WS.t().z() < 1.15;
  });
  EXPECT_GE(table.footholds, 3);
  int flat = 0;
  for (const SeedResult& seed : result.seeds) {
    if (!seed.map_index.has_value() || seed.slope_rad >= 5.0 * M_PI / 180.0) continue;
    const Contact& contact = *seed.contact->contact;
    if (contact.X_WS.t().z() >= 1.15) continue;
    EXPECT_TRUE(contact.stable);
    EXPECT_LT(contact.residual->rms_m, 0.002);
    const Patch& patch = *seed.fit.fit.patch;
    const double bend = patch.k().cwiseAbs().maxCoeff() * patch.boundary().CircumscribedRadius();
    flat += seed.fit.fit.rms_distance_m < 0.002 && bend < 0.2;
  }
  EXPECT_GE(flat, table.footholds - 1);
}

TEST(PipelineReal, SameRandomSeedAndAnyThreadCountGiveTheSameMap) {
  FOOTHOLD_REAL_DATA_FILE(path, "region_growing_rgb_tutorial.pcd");
  const PointCloud cloud = ReadCloud(path);
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineOptions options;
  options.seed_count = 80;
  options.up_W = Eigen::Vector3d(0.066, -0.844, -0.532);
  options.random_seed = 11;
  options.threads = 1;
  const std::string a = MapFileToJson(RunPipeline(cloud, *foot, options), *foot).dump();
  options.threads = 0;
  const std::string b = MapFileToJson(RunPipeline(cloud, *foot, options), *foot).dump();
  EXPECT_EQ(a, b);
  options.random_seed = 12;
  EXPECT_NE(MapFileToJson(RunPipeline(cloud, *foot, options), *foot).dump(), a);
}

// The defaults, as a new user runs them: no up (EstimateUp finds it), ground seeds, the
// sensor-aware validation. What a roboticist would mark by hand on each shared cloud, measured at
// 300 seeds (docs/pipeline.md; stable footholds in the map, and of those under 10 degrees of
// slope), with about half of it required here:
//  - tilted-steps.pcd (lidar, a floor with a block staircase): 152, 148, nearly all on the floor
//    (of 11 footholds found on the block tops, 1 or 2 keep a map cell);
//  - terrain_med.pcd (lidar, a cinder-block field): 70, 56, on the ground and the block tops;
//  - 0000_cloud.pcd (Kinect v2 looking down at a carpeted stair): 29, 27, on the treads and floor;
//  - region_growing_rgb_tutorial.pcd (Kinect, an office floor): 120, 118;
//  - TUM_depth.png (Kinect, an office floor and a desk): 52, 49.
// Nine in ten stable footholds are level (a slope under 10 degrees: floors, treads, block tops;
// the others on a chair or a box; on the cinder-block field, whose blocks are tilted, 80%), none
// is risky or over unseen ground, and their positive residuals are millimetres.
TEST(PipelineReal, DefaultsFindTheSupportSurfacesWithoutUp) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  const struct {
    const char* file;
    std::optional<Eigen::Vector3d> viewpoint_W;
    int min_stable;
    double min_level_share;  // of the stable footholds, those under 10 degrees of slope
  } cases[] = {
      {"tilted-steps.pcd", Eigen::Vector3d(0.248, 0.012, 1.806), 70, 0.9},
      {"terrain_med.pcd", Eigen::Vector3d(-0.029, -0.007, 0.088), 35, 0.7},
      {"0000_cloud.pcd", std::nullopt, 14, 0.9},
      {"region_growing_rgb_tutorial.pcd", std::nullopt, 50, 0.9},
      {"TUM_depth.png", std::nullopt, 25, 0.9},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    FOOTHOLD_REAL_DATA_FILE(path, c.file);
    CloudReadOptions read;
    read.depth_units_per_meter = 5000.0;
    read.intrinsics = PinholeIntrinsics{525.0, 525.0, 319.5, 239.5};
    const PointCloud cloud = ReadCloud(path, read);
    PipelineOptions options;
    options.viewpoint_W = c.viewpoint_W;
    options.threads = 0;
    const PipelineResult result = RunPipeline(cloud, *foot, options);
    EXPECT_NE(result.up.source, UpSource::kGiven);
    int stable = 0, level = 0;
    std::vector<double> positive_residuals_m;
    for (const SeedResult& seed : result.seeds) {
      if (!seed.map_index.has_value() || !seed.contact->contact->stable) continue;
      ++stable;
      level += seed.slope_rad < 10.0 * M_PI / 180.0;
      EXPECT_FALSE(seed.contact->contact->residual->risky);
      EXPECT_EQ(seed.footprint.unseen, 0u);
      positive_residuals_m.push_back(seed.contact->contact->residual->rms_m);
    }
    std::cout << c.file << ": " << stable << " stable footholds (" << level
              << " under 10 degrees), median positive residual "
              << 1e3 * Median(positive_residuals_m) << " mm; " << result.up.explanation << "\n";
    EXPECT_GE(stable, c.min_stable);
    EXPECT_GE(level, c.min_level_share * stable);
    EXPECT_LT(Median(positive_residuals_m), 0.008);
  }
}

}  // namespace
}  // namespace foothold
