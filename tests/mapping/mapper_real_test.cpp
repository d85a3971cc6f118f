// The mapper on the real posed sequence ../shared/data/real/sequences/7scenes_redkitchen (20
// Kinect depth frames with KinectFusion poses; SOURCES.md): one map without duplicates, the floor
// and the counter top once each, covered better than by any one frame.
#include <algorithm>
#include <iostream>
#include <memory>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/io/cloud_io.h"
#include "foothold/io/depth_image.h"
#include "foothold/io/pose_file.h"
#include "foothold/mapping/mapper.h"
#include "mapping/mapping_test_util.h"
#include "support/test_data.h"

namespace foothold {
namespace {

struct Level {
  std::size_t footholds = 0;
  std::size_t stable = 0;
  double lo_m = std::numeric_limits<double>::infinity();
  double hi_m = -std::numeric_limits<double>::infinity();
};

// The map's footholds on the floor (height within 0.1 m of `floor_m` along up) and on the
// counter top (0.85 to 0.98 m above the floor's median foothold; SOURCES.md: about 0.9 m; the
// objects on it stand higher).
std::pair<Level, Level> Levels(const PatchMap& map, const Eigen::Vector3d& up, double floor_m) {
  Level floor, counter;
  std::vector<double> floor_heights;
  for (const MapPatch& p : map.patches()) {
    const double h = up.dot(p.p_W);
    if (std::abs(h - floor_m) < 0.1) floor_heights.push_back(h);
  }
  if (!floor_heights.empty()) {
    std::nth_element(floor_heights.begin(), floor_heights.begin() + floor_heights.size() / 2,
                     floor_heights.end());
    floor_m = floor_heights[floor_heights.size() / 2];
  }
  for (const MapPatch& p : map.patches()) {
    const double h = up.dot(p.p_W);
    Level* level = std::abs(h - floor_m) < 0.1                  ? &floor
                   : (h - floor_m > 0.85 && h - floor_m < 0.98) ? &counter
                                                                : nullptr;
    if (level == nullptr) continue;
    ++level->footholds;
    level->stable += p.contact->contact->stable;
    level->lo_m = std::min(level->lo_m, h);
    level->hi_m = std::max(level->hi_m, h);
  }
  return {floor, counter};
}

TEST(MapperReal, SevenScenesKitchenMapsFloorAndCounterOnce) {
  FOOTHOLD_REAL_DATA_FILE(first, "sequences/7scenes_redkitchen/frame-000150.depth.png");
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  CloudReadOptions read;
  read.intrinsics = PinholeIntrinsics{585.0, 585.0, 320.0, 240.0};
  read.depth_units_per_meter = 1000.0;
  std::vector<PointCloud> clouds;
  std::vector<Pose> poses;
  for (int i = 150; i < 170; ++i) {
    const std::filesystem::path depth =
        first.parent_path() / ("frame-000" + std::to_string(i) + ".depth.png");
    clouds.push_back(ReadCloud(depth, read));
    poses.push_back(ReadPoseMatrix(PoseMatrixPathFor(depth)));
  }
  // Frame 163 holds 38 saturated pixels (65535): they are no points (65.5 m away otherwise).
  EXPECT_LT(ValidBounds(clouds[13]).max().z(), 5.0f);

  // Each frame analysed once (with the first frame's up); the map fuses them all, and each
  // frame alone is a map of its own.
  const UpEstimate world_up = MapperWorldUp(clouds[0], poses[0], MapperOptions{});
  std::vector<FrameAnalysis> analyses;
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    analyses.push_back(AnalyzeFrame(clouds[i], poses[i], *foot, MapperOptions{}, world_up.up_W));
  }
  Mapper mapper(*foot, MapperOptions{});
  mapper.set_up(world_up);
  std::size_t suspects = 0;
  for (const FrameAnalysis& a : analyses) suspects += mapper.Fuse(a).pose_suspect;
  const PatchMap& map = mapper.map();
  const Eigen::Vector3d up = mapper.up().up_W;
  // SOURCES.md: the floor's up normal (0.039, -0.883, -0.467) in the world, offset 1.597 m.
  EXPECT_GT(up.dot(Eigen::Vector3d(0.039, -0.883, -0.467).normalized()), std::cos(0.05));
  const double floor_m = -1.597 / Eigen::Vector3d(0.039, -0.883, -0.467).norm();
  const auto [floor, counter] = Levels(map, up, floor_m);
  std::size_t best_floor = 0, best_counter = 0;
  for (const FrameAnalysis& a : analyses) {
    Mapper single(*foot, MapperOptions{});
    single.Fuse(a);
    const auto [f, c] = Levels(single.map(), up, floor_m);
    best_floor = std::max(best_floor, f.stable);
    best_counter = std::max(best_counter, c.stable);
  }
  std::cout << "kitchen: " << map.patches().size() << " footholds; floor " << floor.footholds
            << " (" << floor.stable << " stable, heights " << floor.lo_m << " .. " << floor.hi_m
            << "), counter " << counter.footholds << " (" << counter.stable << " stable, "
            << counter.lo_m << " .. " << counter.hi_m << "); best single frame: floor "
            << best_floor << ", counter " << best_counter << " stable; pose warnings " << suspects
            << "\n";
  // Once each: one layer (the heights of each level within 4 cm) and no foothold repeated.
  EXPECT_LT(floor.hi_m - floor.lo_m, 0.04);
  EXPECT_LT(counter.hi_m - counter.lo_m, 0.04);
  EXPECT_EQ(test::DuplicatePairs(map, 0.5 * map.cell_size_m()), 0u);
  // Better covered than by any one frame.
  EXPECT_GT(floor.stable, best_floor);
  EXPECT_GE(counter.stable, best_counter);
  EXPECT_GE(counter.stable, 1u);
  EXPECT_EQ(suspects, 0u);
}

}  // namespace
}  // namespace foothold
