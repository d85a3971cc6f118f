// The image-window search against the k-d tree on real organized clouds (read with PCL until
// foothold's own PCD reader lands).
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "foothold/fitting/neighborhood.h"
#include "support/test_data.h"

namespace foothold {
namespace {

PointCloud LoadWithPcl(const std::filesystem::path& path) {
  pcl::PointCloud<pcl::PointXYZ> source;
  if (pcl::io::loadPCDFile(path.string(), source) != 0) {
    ADD_FAILURE() << "PCL cannot read " << path;
    return {};
  }
  PointCloud cloud;
  cloud.width = source.width;
  cloud.height = source.height;
  cloud.points.reserve(source.size());
  for (const pcl::PointXYZ& p : source.points) cloud.points.emplace_back(p.x, p.y, p.z);
  const Eigen::Vector4f& o = source.sensor_origin_;
  cloud.sensor_origin = Eigen::Vector3d(o.x(), o.y(), o.z());
  cloud.sensor_orientation = source.sensor_orientation_.cast<double>();
  cloud.has_viewpoint = true;
  return cloud;
}

void ExpectWindowEqualsTree(const PointCloud& cloud, std::uint64_t seed) {
  const NeighborhoodIndex window(cloud);
  ASSERT_EQ(window.method(), NeighborhoodSearch::kImageWindow);
  const NeighborhoodIndex tree(cloud, NeighborhoodSearch::kKdTree);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, cloud.points.size() - 1);
  std::uniform_real_distribution<double> radius(0.02, 0.25);
  std::vector<std::size_t> a;
  std::vector<std::size_t> b;
  int queries = 0;
  std::size_t total = 0;
  while (queries < 200) {
    const Eigen::Vector3f& p = cloud.points[pick(rng)];
    if (!std::isfinite(p.x()) || p.isZero()) continue;
    const double r = queries % 2 == 0 ? 0.11 : radius(rng);
    window.Radius(p.cast<double>(), r, &a);
    tree.Radius(p.cast<double>(), r, &b);
    ASSERT_EQ(a, b) << "query " << queries << " at " << p.transpose() << " r " << r;
    total += a.size();
    ++queries;
  }
  EXPECT_GT(total, 200u * 100u);
}

TEST(NeighborhoodIndexRealData, RegionGrowingTutorial) {
  FOOTHOLD_REAL_DATA_FILE(path, "region_growing_rgb_tutorial.pcd");
  ExpectWindowEqualsTree(LoadWithPcl(path), 1);
}

TEST(NeighborhoodIndexRealData, TableSceneMugStereo) {
  FOOTHOLD_REAL_DATA_FILE(path, "table_scene_mug_stereo_textured.pcd");
  ExpectWindowEqualsTree(LoadWithPcl(path), 2);
}

TEST(NeighborhoodIndexRealData, DistortedKinectV2ImageFallsBackToTheTree) {
  // The Kinect v2 cloud is organized but not a pinhole image (its pixel rows are not planes
  // through one centre: lens distortion), so kAuto must fall back to the k-d tree.
  FOOTHOLD_REAL_DATA_FILE(path, "0000_cloud.pcd");
  const PointCloud cloud = LoadWithPcl(path);
  ASSERT_TRUE(cloud.IsOrganized());
  const NeighborhoodIndex index(cloud);
  EXPECT_EQ(index.method(), NeighborhoodSearch::kKdTree);
  EXPECT_THROW(NeighborhoodIndex(cloud, NeighborhoodSearch::kImageWindow), std::invalid_argument);
  const Eigen::Vector3d c = cloud.points[212 * cloud.width + 100].cast<double>();
  std::vector<std::size_t> expected;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    const double dx = double(p.x()) - c.x();
    const double dy = double(p.y()) - c.y();
    const double dz = double(p.z()) - c.z();
    if (std::isfinite(p.x()) && dx * dx + dy * dy + dz * dz <= 0.11 * 0.11) expected.push_back(i);
  }
  EXPECT_GT(expected.size(), 1000u);
  EXPECT_EQ(index.Radius(c, 0.11), expected);
}

}  // namespace
}  // namespace foothold
