// include/foothold/pcl/point_cloud_pcl.h: PCL clouds to and from foothold clouds, fitting and the
// pipeline straight from a PCL cloud, on synthetic clouds and on the real clouds as
// pcl::io::loadPCDFile reads them (against foothold's own reader and the foothold cloud path).
#include "foothold/pcl/point_cloud_pcl.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/fitting/fit_json.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/io/pcd.h"
#include "foothold/pipeline/map_file.h"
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

// A level 0.8 x 0.6 m floor (z = 0, 1 cm grid) as an organized cloud with a hole of NaN points,
// seen from a viewpoint that float holds exactly.
PointCloud OrganizedFloor() {
  PointCloud cloud;
  cloud.width = 81;
  cloud.height = 61;
  for (std::uint32_t row = 0; row < cloud.height; ++row) {
    for (std::uint32_t col = 0; col < cloud.width; ++col) {
      const bool hole = row >= 20 && row < 26 && col >= 30 && col < 40;
      cloud.points.push_back(hole ? Eigen::Vector3f(kNaN, kNaN, kNaN)
                                  : Eigen::Vector3f(0.01f * static_cast<float>(col),
                                                    0.01f * static_cast<float>(row), 0.0f));
    }
  }
  cloud.sensor_origin = Eigen::Vector3d(0.5, 0.25, 2.0);
  cloud.has_viewpoint = true;
  cloud.fields = {{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}};
  return cloud;
}

TEST(PointCloudPcl, PipelineOnAPclCloudIsThePipelineOnItsCloud) {
  const PointCloud cloud = OrganizedFloor();
  const pcl::PointCloud<pcl::PointXYZ> cloud_pcl = ToPcl(cloud);
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineOptions options;
  options.seed_count = 40;
  options.threads = 2;
  const PipelineResult expected = RunPipeline(cloud, *foot, options);
  const PipelineResult actual = RunPipeline(cloud_pcl, *foot, options);
  EXPECT_EQ(MapFileToJson(actual, *foot), MapFileToJson(expected, *foot));
  // The viewpoint came from sensor_origin_; every foothold is on the floor.
  EXPECT_EQ(actual.viewpoint_W, Eigen::Vector3d(0.5, 0.25, 2.0));
  ASSERT_FALSE(actual.map.patches().empty());
  for (const MapPatch& patch : actual.map.patches()) EXPECT_NEAR(patch.p_W.z(), 0.0, 1e-6);
  // A sole over the floor's hole (x 0.30-0.39, y 0.20-0.25, no returns) by at least one
  // footprint cell (PipelineOptions::footprint_cell_m, 2.5 cm: the unseen rule's resolution) is
  // over unseen ground, so not stable; a sole clear of the hole is a stable full-sole contact
  // with a top score. A sliver under one cell (a sole's corner) is within the rule's resolution:
  // counted, not judged. Seeds at the hole's rim put soles over it.
  const auto share_over_hole = [](const Contact& contact) {
    int in = 0, all = 0;
    for (double u = -0.0975; u < 0.1; u += 0.005) {
      for (double v = -0.0475; v < 0.05; v += 0.005) {
        const Eigen::Vector3d q = contact.X_WS.ToWorld(Eigen::Vector3d(u, v, 0.0));
        in += q.x() > 0.30 && q.x() < 0.39 && q.y() > 0.20 && q.y() < 0.25;
        ++all;
      }
    }
    return static_cast<double>(in) / all;
  };
  const double cell_share = 0.025 * 0.025 / (0.20 * 0.10);
  PipelineOptions rim = options;
  rim.seed_points_W = {Eigen::Vector3d(0.35, 0.19, 0.0), Eigen::Vector3d(0.29, 0.22, 0.0),
                       Eigen::Vector3d(0.40, 0.23, 0.0), Eigen::Vector3d(0.34, 0.26, 0.0)};
  const PipelineResult at_rim = RunPipeline(cloud_pcl, *foot, rim);
  int over_hole = 0, on_floor = 0, slivers = 0;
  for (const PipelineResult* r : {&actual, &at_rim}) {
    for (const SeedResult& seed : r->seeds) {
      if (!seed.map_index.has_value()) continue;
      const Contact& contact = *seed.contact->contact;
      const double share = share_over_hole(contact);
      const double score = r->map.patches()[*seed.map_index].score;
      if (share >= cell_share) {
        ++over_hole;
        EXPECT_GT(seed.footprint.unseen, 0u);
        EXPECT_FALSE(contact.stable);
      } else if (share > 0.0) {
        ++slivers;
      } else {
        ++on_floor;
        EXPECT_EQ(seed.footprint.unseen, 0u);
        EXPECT_TRUE(contact.stable);
        EXPECT_GT(score, 0.99);
      }
    }
  }
  EXPECT_GT(on_floor, 0);
  EXPECT_GT(over_hole, 0);
  std::cout << on_floor << " footholds on the floor, " << over_hole << " over the hole, " << slivers
            << " with a corner over it\n";
  // Seeds given as PCL indices.
  options.seed_points_W = GatherPoints(cloud_pcl, pcl::Indices{0, 2000, 4940});
  const PipelineResult seeded = RunPipeline(cloud_pcl, *foot, options);
  ASSERT_EQ(seeded.seeds.size(), 3u);
  EXPECT_EQ(seeded.seeds[1].fit.seed_W, cloud.points[2000].cast<double>());
  EXPECT_EQ(MapFileToJson(seeded, *foot), MapFileToJson(RunPipeline(cloud, *foot, options), *foot));
}

TEST(PointCloudPcl, FitAtSeedIndicesIsFitAtTheirPoints) {
  const PointCloud cloud = OrganizedFloor();
  const pcl::PointCloud<pcl::PointXYZ> cloud_pcl = ToPcl(cloud);
  SeedFitOptions options;
  options.radius_m = 0.1;
  options.fit.viewpoint_W = cloud.sensor_origin;
  const pcl::Indices seeds = {0, 1234, 2500, 4940};
  std::vector<Eigen::Vector3d> seeds_W;
  for (pcl::index_t i : seeds)
    seeds_W.push_back(cloud.points[static_cast<std::size_t>(i)].cast<double>());
  const std::vector<SeedFit> expected =
      FitAtSeeds(cloud, NeighborhoodIndex(cloud), seeds_W, options);
  const std::vector<SeedFit> actual = FitAtSeeds(cloud_pcl, seeds, options);
  ASSERT_EQ(actual.size(), seeds.size());
  int accepted = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    EXPECT_EQ(SeedFitToJson(actual[i]), SeedFitToJson(expected[i])) << "seed " << i;
    accepted += actual[i].fit.accepted() ? 1 : 0;
  }
  EXPECT_EQ(accepted, 4);  // the corners too: their boundary holds only the quarter disc
  try {
    FitAtSeeds(cloud_pcl, pcl::Indices{5000}, options);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "indices[0] = 5000: must be a point of the cloud, in [0, 4941)");
  }
  // Row 20, column 30: in the hole.
  EXPECT_THROW(FitAtSeeds(cloud_pcl, pcl::Indices{20 * 81 + 30}, options), std::invalid_argument);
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

// A pipeline run on a real cloud: the foot, which way is up, the sensor and the seeds, and the
// footholds in the map when this test was written.
struct PipelineCase {
  const char* file;
  const char* foot;
  Eigen::Vector3d up_W;
  std::optional<Eigen::Vector3d> viewpoint_W;
  std::size_t seed_count;
  std::size_t footholds;
};

// gtest names each case by its file (instead of the struct's bytes).
void PrintTo(const PipelineCase& c, std::ostream* out) { *out << c.file; }

class PointCloudPclPipeline : public ::testing::TestWithParam<PipelineCase> {};

// The pipeline on the cloud pcl::io::loadPCDFile reads gives foothold's own reader's map file.
TEST_P(PointCloudPclPipeline, SameMapAsOurReader) {
  const PipelineCase& c = GetParam();
  FOOTHOLD_REAL_DATA_FILE(path, c.file);
  const PointCloud ours = ReadPcd(path);
  pcl::PointCloud<pcl::PointXYZ> theirs;
  ASSERT_EQ(pcl::io::loadPCDFile(path.string(), theirs), 0);
  const std::unique_ptr<Foot> foot = ParseFoot(c.foot);
  PipelineOptions options;
  options.up_W = c.up_W;
  options.viewpoint_W = c.viewpoint_W;
  options.seed_count = c.seed_count;
  options.threads = 2;
  const PipelineResult expected = RunPipeline(ours, *foot, options);
  const PipelineResult actual = RunPipeline(theirs, *foot, options);
  EXPECT_EQ(MapFileToJson(actual, *foot), MapFileToJson(expected, *foot));
  EXPECT_EQ(actual.seeds.size(), c.seed_count);
  EXPECT_EQ(actual.map.patches().size(), c.footholds);
}

INSTANTIATE_TEST_SUITE_P(
    RealClouds, PointCloudPclPipeline,
    ::testing::Values(
        // A DRC staircase, z up, the lidar's position from SOURCES.md (the file has none).
        PipelineCase{"tilted-steps.pcd", "rect:0.20x0.10", Eigen::Vector3d::UnitZ(),
                     Eigen::Vector3d(0.248, 0.012, 1.806), 200, 149},
        // A Kinect v2 over a stair, organized, +x down along gravity.
        PipelineCase{"0000_cloud.pcd", "rect:0.20x0.10", -Eigen::Vector3d::UnitX(), std::nullopt,
                     100, 41},
        // PCL's table scene, organized with NaN returns, camera frame looking down at the table.
        PipelineCase{"table_scene_mug_stereo_textured.pcd", "rect:0.10x0.05",
                     Eigen::Vector3d(0.0, -1.0, -1.0), std::nullopt, 100, 35}));

}  // namespace
}  // namespace foothold
