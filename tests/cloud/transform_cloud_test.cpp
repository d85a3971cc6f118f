// TransformCloud against the pose applied point by point: valid points moved, NaNs and the grid
// kept, the viewpoint composed.
#include "foothold/cloud/transform_cloud.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "foothold/geometry/so3.h"

namespace foothold {
namespace {

TEST(TransformCloud, MovesEveryValidPointAndTheViewpoint) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    PointCloud cloud;
    cloud.width = 7;
    cloud.height = 5;
    for (std::size_t i = 0; i < 35; ++i) {
      cloud.points.push_back(i % 6 == 0 ? Eigen::Vector3f::Constant(std::nanf(""))
                                        : Eigen::Vector3f(n(rng), n(rng), n(rng)));
    }
    cloud.rgba.assign(35, 0xff102030u);
    cloud.sensor_origin = Eigen::Vector3d(n(rng), n(rng), n(rng));
    cloud.sensor_orientation = Eigen::Quaterniond(Exp(Eigen::Vector3d(n(rng), n(rng), n(rng))));
    cloud.has_viewpoint = trial % 2 == 0;
    const Pose X_BA(Eigen::Vector3d(n(rng), n(rng), n(rng)), Eigen::Vector3d(n(rng), n(rng), 3));
    const PointCloud out = TransformCloud(cloud, X_BA);
    ASSERT_EQ(out.width, 7u);
    ASSERT_EQ(out.height, 5u);
    ASSERT_EQ(out.rgba, cloud.rgba);
    for (std::size_t i = 0; i < 35; ++i) {
      if (!IsValidPoint(cloud.points[i])) {
        ASSERT_FALSE(IsValidPoint(out.points[i]));
        continue;
      }
      const Eigen::Vector3f expected = X_BA.ToWorld(cloud.points[i].cast<double>()).cast<float>();
      ASSERT_EQ(out.points[i], expected) << i;
    }
    EXPECT_TRUE(out.has_viewpoint);
    EXPECT_TRUE(out.sensor_origin.isApprox(X_BA.ToWorld(cloud.sensor_origin), 1e-12));
    const Eigen::Matrix3d R_B = X_BA.R() * cloud.sensor_orientation.toRotationMatrix();
    EXPECT_TRUE(out.sensor_orientation.toRotationMatrix().isApprox(R_B, 1e-12));
    EXPECT_NEAR(out.sensor_orientation.norm(), 1.0, 1e-12);
    EXPECT_GE(out.sensor_orientation.w(), 0.0);
  }
}

TEST(TransformCloud, RejectsABrokenCloud) {
  PointCloud cloud;
  cloud.points.resize(3, Eigen::Vector3f::Zero());
  cloud.width = 2;
  EXPECT_THROW(TransformCloud(cloud, Pose()), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
