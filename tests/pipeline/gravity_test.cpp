// EstimateUp (gravity.h) on every shared real cloud without a given up, against the true ups
// written down in pipeline_real_test.cpp (how each is known is said there): tilted-steps.pcd is
// z up (SOURCES.md); terrain_med.pcd's ground patches have the mean normal (-0.174, 0.012,
// 0.985); 0000_cloud.pcd is levelled with +x down; region_growing_rgb_tutorial.pcd's floor normal
// is (0.066, -0.844, -0.532) and table_scene_mug_stereo_textured.pcd's table top normal
// (0.013, -0.836, -0.549) (both camera frames, measured with the pipeline at --max-slope 90).
// TUM_depth.png (a Kinect looking down at an office floor): its floor normal is
// (0.006, -0.882, -0.471), the mean sole normal of the 44 plane footholds of `foothold run
// TUM_depth.png --intrinsics 525,525,319.5,239.5 --depth-scale 5000 --up 0,-1,0 --max-slope 90`
// (all within 10 degrees of one another). And the rules themselves on clouds
// whose up is known by construction.
#include "foothold/pipeline/gravity.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "foothold/io/cloud_io.h"
#include "pipeline/scene_cloud.h"
#include "support/test_data.h"

namespace foothold {
namespace {

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

void ExpectUp(const PointCloud& cloud, const Eigen::Vector3d& viewpoint_W,
              const Eigen::Vector3d& truth, UpSource source) {
  const UpEstimate up = EstimateUp(cloud, viewpoint_W);
  std::cout << up.explanation << "\n";
  EXPECT_LT(AngleDeg(up.up_W, truth), 10.0) << up.explanation;
  EXPECT_EQ(up.source, source);
  EXPECT_NEAR(up.up_W.norm(), 1.0, 1e-12);
  EXPECT_NE(up.explanation.find("up ("), std::string::npos);
}

TEST(EstimateUp, SharedRealCloudsWithinTenDegrees) {
  const struct {
    const char* file;
    Eigen::Vector3d viewpoint_W;
    Eigen::Vector3d up_W;
  } cases[] = {
      {"tilted-steps.pcd", {0.248, 0.012, 1.806}, {0.0, 0.0, 1.0}},
      {"terrain_med.pcd", {-0.029, -0.007, 0.088}, {-0.174, 0.012, 0.985}},
      {"0000_cloud.pcd", {0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}},
      {"region_growing_rgb_tutorial.pcd", {0.0, 0.0, 0.0}, {0.066, -0.844, -0.532}},
      {"table_scene_mug_stereo_textured.pcd", {0.0, 0.0, 0.0}, {0.013, -0.836, -0.549}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    FOOTHOLD_REAL_DATA_FILE(path, c.file);
    ExpectUp(ReadCloud(path), c.viewpoint_W, c.up_W, UpSource::kSurfaces);
  }
  FOOTHOLD_REAL_DATA_FILE(tum, "TUM_depth.png");
  CloudReadOptions read;
  read.depth_units_per_meter = 5000.0;
  read.intrinsics = PinholeIntrinsics{525.0, 525.0, 319.5, 239.5};
  ExpectUp(ReadCloud(tum, read), Eigen::Vector3d::Zero(), Eigen::Vector3d(0.006, -0.882, -0.471),
           UpSource::kSurfaces);
}

TEST(EstimateUp, ARegisteredCloudIsZUp) {
  // The scene's cloud is in its world frame, its VIEWPOINT the camera's pose: rule 1.
  const PointCloud& cloud = test::SceneScan(160, 120).cloud;
  ExpectUp(cloud, cloud.sensor_origin, Eigen::Vector3d::UnitZ(), UpSource::kViewpoint);
  // The same points without the orientation: the ground, found from the surfaces.
  PointCloud bare = cloud;
  bare.sensor_orientation = Eigen::Quaterniond::Identity();
  ExpectUp(bare, cloud.sensor_origin, Eigen::Vector3d::UnitZ(), UpSource::kSurfaces);
  // PCL's legacy camera-frame mark (a half turn about x) is not a registration.
  bare.sensor_orientation = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  EXPECT_EQ(EstimateUp(bare, cloud.sensor_origin).source, UpSource::kSurfaces);
}

TEST(EstimateUp, NothingFlatFallsBackToZ) {
  PointCloud empty;
  const UpEstimate up = EstimateUp(empty, Eigen::Vector3d::Zero());
  EXPECT_EQ(up.source, UpSource::kDefault);
  EXPECT_EQ(up.up_W, Eigen::Vector3d::UnitZ());
}

TEST(EstimateUp, BadOptionsFailCleanly) {
  UpEstimateOptions options;
  options.cluster_angle_deg = 90.0;
  EXPECT_THROW(EstimateUp(PointCloud{}, Eigen::Vector3d::Zero(), options), std::invalid_argument);
  options = {};
  options.flatness = 0.0;
  EXPECT_THROW(EstimateUp(PointCloud{}, Eigen::Vector3d::Zero(), options), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
