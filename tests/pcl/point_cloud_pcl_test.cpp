// include/foothold/pcl/point_cloud_pcl.h: PCL clouds to and from foothold clouds, and fitting
// straight from a PCL cloud, on synthetic clouds and on the real clouds as pcl::io::loadPCDFile
// reads them (against foothold's own reader).
#include "foothold/pcl/point_cloud_pcl.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include "foothold/fitting/neighborhood.h"
#include "foothold/io/pcd.h"
#include "support/test_data.h"

namespace foothold {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The same grid and, point by point, the same bits.
::testing::AssertionResult SameBits(const PointCloud& a, const PointCloud& b) {
  if (a.width != b.width || a.height != b.height || a.size() != b.size()) {
    return ::testing::AssertionFailure()
           << "grid " << a.width << "x" << a.height << " vs " << b.width << "x" << b.height;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (std::bit_cast<std::uint32_t>(a.points[i](c)) !=
          std::bit_cast<std::uint32_t>(b.points[i](c))) {
        return ::testing::AssertionFailure() << "point " << i << " coordinate " << c << ": "
                                             << a.points[i](c) << " vs " << b.points[i](c);
      }
    }
  }
  return ::testing::AssertionSuccess();
}

PointCloud OrganizedCloud() {
  PointCloud cloud;
  cloud.width = 4;
  cloud.height = 3;
  for (int i = 0; i < 12; ++i) {
    cloud.points.emplace_back(0.1f * i, -0.05f * i, 1.0f + 0.01f * i);
  }
  cloud.points[5] = Eigen::Vector3f(kNaN, kNaN, kNaN);
  cloud.sensor_origin = Eigen::Vector3d(0.5, -1.0, 2.0);
  cloud.sensor_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()));
  cloud.has_viewpoint = true;
  cloud.fields = {{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}};
  return cloud;
}

TEST(PointCloudPcl, RoundTripKeepsGridNanAndViewpoint) {
  const PointCloud cloud = OrganizedCloud();
  const pcl::PointCloud<pcl::PointXYZ> pcl_cloud = ToPcl(cloud);
  EXPECT_EQ(pcl_cloud.width, 4u);
  EXPECT_EQ(pcl_cloud.height, 3u);
  EXPECT_TRUE(pcl_cloud.isOrganized());
  EXPECT_FALSE(pcl_cloud.is_dense);
  EXPECT_TRUE(std::isnan(pcl_cloud.at(1, 1).x));  // column 1, row 1 = index 5
  EXPECT_EQ(pcl_cloud.at(2, 1).x, cloud.points[6].x());
  EXPECT_EQ(pcl_cloud.sensor_origin_, Eigen::Vector4f(0.5f, -1.0f, 2.0f, 0.0f));

  const PointCloud back = FromPcl(pcl_cloud);
  EXPECT_TRUE(SameBits(back, cloud));
  EXPECT_TRUE(back.has_viewpoint);
  EXPECT_EQ(back.sensor_origin, cloud.sensor_origin);
  EXPECT_NEAR(back.sensor_orientation.angularDistance(cloud.sensor_orientation), 0.0, 1e-7);
  EXPECT_EQ(back.fields.size(), 3u);
  EXPECT_NO_THROW(ValidatePointCloud(back));
}

TEST(PointCloudPcl, DefaultPclViewpointIsNoViewpoint) {
  pcl::PointCloud<pcl::PointXYZ> pcl_cloud;
  pcl_cloud.push_back(pcl::PointXYZ(1.0f, 2.0f, 3.0f));
  const PointCloud cloud = FromPcl(pcl_cloud);
  EXPECT_FALSE(cloud.has_viewpoint);
  EXPECT_FALSE(cloud.IsOrganized());
  EXPECT_EQ(cloud.width, 1u);
  EXPECT_TRUE(ToPcl(cloud).is_dense);
}

TEST(PointCloudPcl, BadCloudsFailCleanly) {
  pcl::PointCloud<pcl::PointXYZ> pcl_cloud;
  pcl_cloud.push_back(pcl::PointXYZ(1.0f, 2.0f, 3.0f));
  pcl_cloud.width = 2;  // the grid no longer matches the points
  EXPECT_THROW(FromPcl(pcl_cloud), std::invalid_argument);
  PointCloud cloud = OrganizedCloud();
  cloud.width = 5;
  EXPECT_THROW(ToPcl(cloud), std::invalid_argument);
  const pcl::PointCloud<pcl::PointXYZ> good = ToPcl(OrganizedCloud());
  try {
    GatherPoints(good, pcl::Indices{0, 12});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "indices[1] = 12: must be a point of the cloud, in [0, 12)");
  }
  EXPECT_THROW(FitPatch(good, pcl::Indices{-1}), std::invalid_argument);
}

class PointCloudPclReal : public ::testing::TestWithParam<const char*> {};

// PCL's reader and FromPcl give foothold's reader's points, grid and viewpoint; fitting from the
// PCL cloud and indices gives the fit on foothold's cloud bit for bit.
TEST_P(PointCloudPclReal, SameAsOurReaderAndSameFits) {
  FOOTHOLD_REAL_DATA_FILE(path, GetParam());
  const PointCloud ours = ReadPcd(path);
  pcl::PointCloud<pcl::PointXYZ> theirs;
  ASSERT_EQ(pcl::io::loadPCDFile(path.string(), theirs), 0);
  const PointCloud converted = FromPcl(theirs);
  EXPECT_TRUE(SameBits(converted, ours));
  EXPECT_EQ(converted.IsOrganized(), ours.IsOrganized());
  EXPECT_EQ(converted.sensor_origin, ours.sensor_origin.cast<float>().cast<double>());
  EXPECT_TRUE(SameBits(FromPcl(ToPcl(ours)), ours));

  // Neighborhoods of 20 valid points spread over the cloud.
  const NeighborhoodIndex index(ours, NeighborhoodSearch::kKdTree);
  int fitted = 0;
  for (std::size_t i = 0; i < ours.size() && fitted < 20; i += ours.size() / 37 + 1) {
    if (!IsValidPoint(ours.points[i])) continue;
    const std::vector<std::size_t> neighbors = index.Radius(ours.points[i].cast<double>(), 0.1);
    std::vector<Eigen::Vector3d> points_W;
    pcl::Indices indices;
    for (std::size_t n : neighbors) {
      points_W.push_back(ours.points[n].cast<double>());
      indices.push_back(static_cast<pcl::index_t>(n));
    }
    const PatchFit expected = FitPatch(points_W);
    const PatchFit actual = FitPatch(theirs, indices);
    ASSERT_EQ(actual.rejection, expected.rejection) << "seed " << i;
    EXPECT_EQ(actual.surface.k, expected.surface.k) << "seed " << i;
    EXPECT_EQ(actual.surface.X_WL.t(), expected.surface.X_WL.t()) << "seed " << i;
    EXPECT_EQ(actual.message, expected.message);
    ++fitted;
  }
  EXPECT_EQ(fitted, 20);
}

INSTANTIATE_TEST_SUITE_P(RealClouds, PointCloudPclReal,
                         ::testing::Values("tilted-steps.pcd", "0000_cloud.pcd",
                                           "table_scene_mug_stereo_textured.pcd"));

}  // namespace
}  // namespace foothold
