// FitPatch on a real lidar cloud: the floor of the DRC tilted-steps scene (z up, floor at
// z ~ -0.02 m; ../shared/data/real/SOURCES.md).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/fitting/neighborhood.h"
#include "foothold/fitting/patch_fit.h"
#include "foothold/io/cloud_io.h"
#include "support/test_data.h"

namespace foothold {
namespace {

// 200 random floor seeds whose 15 cm ball is flat (every point within 3 cm of the seed's
// height: away from the blocks), 10 cm neighborhoods, default options with the sensor origin
// as the viewpoint. Measured: 184 of 200 accepted (the rest fail coverage where the scan lines
// leave gaps), 160 of them planes (the others curved at noise level, mostly cylindric), the
// planes' normals at most 0.095 rad (mean 0.018) from +z, residuals at most 7.3 mm.
TEST(FitPatchRealData, FloorNeighborhoodsOfTiltedStepsArePlanes) {
  FOOTHOLD_REAL_DATA_FILE(path, "tilted-steps.pcd");
  const PointCloud cloud = ReadCloud(path);
  const NeighborhoodIndex index(cloud);
  FitOptions options;
  options.viewpoint_W = Eigen::Vector3d(0.248, 0.012, 1.806);  // SOURCES.md
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<std::size_t> pick(0, cloud.size() - 1);
  int tried = 0, accepted = 0, planes = 0;
  double worst_tilt = 0.0, sum_tilt = 0.0;
  std::vector<std::size_t> indices;
  while (tried < 200) {
    const Eigen::Vector3f seed = cloud.points[pick(rng)];
    if (!seed.allFinite() || std::abs(seed.z() + 0.02) > 0.02) continue;
    bool flat = true;
    index.Radius(seed.cast<double>(), 0.15, &indices);
    for (std::size_t i : indices) flat = flat && std::abs(cloud.points[i].z() - seed.z()) <= 0.03;
    if (!flat) continue;
    ++tried;
    std::vector<Eigen::Vector3d> points;
    index.Radius(seed.cast<double>(), 0.1, &indices);
    for (std::size_t i : indices) points.push_back(cloud.points[i].cast<double>());
    const PatchFit fit = FitPatch(points, options);
    ASSERT_TRUE(fit.surface.HasSurface()) << fit.message;
    if (!fit.accepted()) {
      EXPECT_EQ(fit.rejection, PatchRejection::kCoverage) << fit.message;
      continue;
    }
    ++accepted;
    EXPECT_LE(fit.rms_distance_m, options.max_residual_m);
    if (fit.patch->surface() != SurfaceType::kPlane) continue;
    ++planes;
    const double tilt = std::acos(std::min(1.0, fit.patch->apex_normal_W().z()));
    worst_tilt = std::max(worst_tilt, tilt);
    sum_tilt += tilt;
  }
  EXPECT_GE(accepted, 170);  // 85%
  EXPECT_GE(planes, 150);    // 75%
  EXPECT_LT(worst_tilt, 0.15);
  EXPECT_LT(sum_tilt / planes, 0.03);
  RecordProperty("accepted", accepted);
  RecordProperty("planes", planes);
  RecordProperty("worst_tilt", std::to_string(worst_tilt));
  RecordProperty("mean_tilt", std::to_string(sum_tilt / planes));
}

}  // namespace
}  // namespace foothold
