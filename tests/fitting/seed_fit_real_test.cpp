// FitAtSeeds on every real cloud of ../shared/data/real (SOURCES.md): 100 seeds spread over the
// cloud, the default options and the 0.123 m radius of a 0.20 x 0.10 m sole. Every seed gives a
// fit or a clean status (never an exception, a numerical failure or a non-finite patch), and
// each cloud yields accepted patches with residuals under the 1 cm threshold.
//
// Measured (accepted of 100; the failures are too_few_points at isolated returns, which
// farthest-point seeding picks early, and one coincident_points at 0000_cloud's (0, 0, 0)
// invalid returns; most rejections are coverage at the cloud's edges and on rectangles, whose
// corners a disk-shaped neighborhood cannot fill (coverage 0.70-0.74 on floors):
//   tilted-steps 57, terrain_med 39, 0000_cloud 27, region_growing 21, table_scene 21, TUM 25.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/fitting/seed_fit.h"
#include "foothold/fitting/seeds.h"
#include "foothold/io/cloud_io.h"
#include "support/test_data.h"

namespace foothold {
namespace {

struct RealCloud {
  const char* file;
  Eigen::Vector3d viewpoint_W;  ///< SOURCES.md's sensor origin, or the camera at the origin
  int min_accepted;             ///< of 100 seeds, about 3/4 of the measured count
};

class SeedFitReal : public ::testing::TestWithParam<RealCloud> {};

TEST_P(SeedFitReal, EverySeedGivesAFitOrACleanStatus) {
  const RealCloud& c = GetParam();
  FOOTHOLD_REAL_DATA_FILE(path, c.file);
  CloudReadOptions read;
  if (path.extension() == ".png") {
    read.depth_units_per_meter = 5000;
    read.intrinsics = PinholeIntrinsics{525.0, 525.0, 319.5, 239.5};
  }
  const PointCloud cloud = ReadCloud(path, read);
  const NeighborhoodIndex index(cloud);
  std::vector<Eigen::Vector3d> seeds_W;
  for (const std::size_t i : SpreadSeeds(cloud, 100, 0)) {
    seeds_W.push_back(cloud.points[i].cast<double>());
  }
  ASSERT_EQ(seeds_W.size(), 100u);
  SeedFitOptions options;
  options.radius_m = NeighborhoodRadiusForFoot(0.20, 0.10);
  options.fit.viewpoint_W = c.viewpoint_W;
  options.threads = 0;
  const std::vector<SeedFit> fits = FitAtSeeds(cloud, index, seeds_W, options);
  int accepted = 0;
  for (const SeedFit& f : fits) {
    const SurfaceFit& s = f.fit.surface;
    EXPECT_NE(s.status, FitStatus::kNumericalFailure) << f.fit.message;
    EXPECT_NE(s.status, FitStatus::kNonFinitePoints);
    if (!s.HasSurface()) {
      EXPECT_TRUE(s.status == FitStatus::kTooFewPoints ||
                  s.status == FitStatus::kCoincidentPoints ||
                  s.status == FitStatus::kCollinearPoints)
          << ToString(s.status);
      continue;
    }
    EXPECT_TRUE(s.k.allFinite() && s.X_WL.t().allFinite() && s.covariance.allFinite());
    if (!f.fit.accepted()) {
      EXPECT_FALSE(f.fit.message.empty());
      continue;
    }
    ++accepted;
    ASSERT_TRUE(f.fit.patch.has_value());
    EXPECT_LE(f.fit.rms_distance_m, options.fit.max_residual_m);
    EXPECT_GE(f.fit.coverage, options.fit.min_coverage);
    // The normal points to the sensor's side.
    const Patch& p = *f.fit.patch;
    EXPECT_GT(p.apex_normal_W().dot(c.viewpoint_W - p.pose().t()), 0.0);
  }
  EXPECT_GE(accepted, c.min_accepted) << c.file;
  RecordProperty("accepted", accepted);
}

INSTANTIATE_TEST_SUITE_P(
    AllRealClouds, SeedFitReal,
    ::testing::Values(RealCloud{"tilted-steps.pcd", {0.248, 0.012, 1.806}, 45},
                      RealCloud{"terrain_med.pcd", {-0.029, -0.007, 0.088}, 30},
                      RealCloud{"0000_cloud.pcd", {0.0, 0.0, 0.0}, 20},
                      RealCloud{"region_growing_rgb_tutorial.pcd", {0.0, 0.0, 0.0}, 15},
                      RealCloud{"table_scene_mug_stereo_textured.pcd", {0.0, 0.0, 0.0}, 15},
                      RealCloud{"TUM_depth.png", {0.0, 0.0, 0.0}, 18}),
    [](const ::testing::TestParamInfo<RealCloud>& info) {
      std::string name = info.param.file;
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

}  // namespace
}  // namespace foothold
