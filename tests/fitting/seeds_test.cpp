#include "foothold/fitting/seeds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "foothold/fitting/normals.h"
#include "support/depth_camera_sim.h"

namespace foothold {
namespace {

PointCloud RandomCloud(std::size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PointCloud cloud;
  cloud.width = static_cast<std::uint32_t>(n);
  for (std::size_t i = 0; i < n; ++i) {
    cloud.points.emplace_back(float(u(rng)), float(u(rng)), float(0.2 * u(rng)));
    if (i % 10 == 3) cloud.points.back().x() = std::numeric_limits<float>::quiet_NaN();
  }
  return cloud;
}

double MinDistance(const PointCloud& cloud, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3f& q : cloud.points) {
    if (q.allFinite()) best = std::min(best, (q.cast<double>() - p).norm());
  }
  return best;
}

TEST(NeighborhoodRadiusForFootprint, TenPercentOverTheFootprintRadius) {
  EXPECT_EQ(NeighborhoodRadiusForFootprint(0.05), 1.1 * 0.05);
  EXPECT_EQ(NeighborhoodRadiusForFoot(0.3, 0.4), NeighborhoodRadiusForFootprint(0.25));
  for (const double bad : {0.0, -0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(NeighborhoodRadiusForFootprint(bad), std::invalid_argument);
  }
}

TEST(NeighborhoodRadiusForFoot, TenPercentOverTheHalfDiagonal) {
  EXPECT_NEAR(NeighborhoodRadiusForFoot(0.20, 0.10), 0.55 * std::sqrt(0.05), 1e-15);
  EXPECT_NEAR(NeighborhoodRadiusForFoot(0.20, 0.10), 0.123, 1e-3);
  EXPECT_NEAR(NeighborhoodRadiusForFoot(0.20, 1e-9), 0.11, 1e-9);  // the paper's 22 cm patch
  // The sole fits in the radius's disk at every yaw, with 10% to spare.
  for (int i = 0; i < 360; ++i) {
    const double yaw = M_PI * i / 180.0;
    const Eigen::Vector2d corner(0.1 * std::cos(yaw) - 0.05 * std::sin(yaw),
                                 0.1 * std::sin(yaw) + 0.05 * std::cos(yaw));
    EXPECT_LE(1.1 * corner.norm(), NeighborhoodRadiusForFoot(0.2, 0.1) + 1e-15);
  }
  for (double bad : {0.0, -0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(NeighborhoodRadiusForFoot(bad, 0.1), std::invalid_argument);
    EXPECT_THROW(NeighborhoodRadiusForFoot(0.2, bad), std::invalid_argument);
  }
}

TEST(SnapToCloud, FindsANearestValidPoint) {
  std::mt19937_64 rng(1);
  const PointCloud cloud = RandomCloud(2000, rng);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<Eigen::Vector3d> user;
  for (int i = 0; i < 200; ++i) user.emplace_back(u(rng), u(rng), u(rng));
  const std::vector<SnappedPoint> snapped = SnapToCloud(cloud, user);
  ASSERT_EQ(snapped.size(), user.size());
  for (std::size_t i = 0; i < user.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[snapped[i].index];
    ASSERT_TRUE(p.allFinite());
    EXPECT_NEAR((p.cast<double>() - user[i]).norm(), snapped[i].distance_m, 1e-12);
    EXPECT_NEAR(snapped[i].distance_m, MinDistance(cloud, user[i]), 1e-12);
  }
}

TEST(SnappedSeedPoints, AreTheCloudPointsSnappedTo) {
  std::mt19937_64 rng(3);
  const PointCloud cloud = RandomCloud(500, rng);
  const std::vector<Eigen::Vector3d> user = {{0.1, -0.2, 0.3}, {1.0, 1.0, -1.0}};
  const std::vector<SnappedPoint> snapped = SnapToCloud(cloud, user);
  const std::vector<Eigen::Vector3d> seeds_W = SnappedSeedPoints(cloud, user);
  ASSERT_EQ(seeds_W.size(), user.size());
  for (std::size_t i = 0; i < user.size(); ++i) {
    EXPECT_EQ(seeds_W[i], cloud.points[snapped[i].index].cast<double>());
  }
  const std::vector<std::size_t> indices = {4, 0, 4};  // valid points (every 10th from 3 is NaN)
  const std::vector<Eigen::Vector3d> points_W = SeedPoints(cloud, indices);
  ASSERT_EQ(points_W.size(), 3u);
  EXPECT_EQ(points_W[0], cloud.points[4].cast<double>());
  EXPECT_EQ(points_W[1], cloud.points[0].cast<double>());
  const std::vector<std::size_t> beyond = {cloud.points.size()};
  EXPECT_THROW(SeedPoints(cloud, beyond), std::invalid_argument);
}

TEST(SnapToCloud, BadInputs) {
  std::mt19937_64 rng(2);
  const PointCloud cloud = RandomCloud(100, rng);
  EXPECT_TRUE(SnapToCloud(cloud, {}).empty());
  EXPECT_TRUE(SnapToCloud(PointCloud{}, {}).empty());
  const std::vector<Eigen::Vector3d> nan = {Eigen::Vector3d(0, std::nan(""), 0)};
  EXPECT_THROW(SnapToCloud(cloud, nan), std::invalid_argument);
  PointCloud invalid;
  invalid.points.assign(10, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  const std::vector<Eigen::Vector3d> one = {Eigen::Vector3d::Zero()};
  EXPECT_THROW(SnapToCloud(invalid, one), std::invalid_argument);
}

TEST(SpreadSeeds, IsFarthestPointSampling) {
  std::mt19937_64 rng(3);
  const PointCloud cloud = RandomCloud(800, rng);
  const std::vector<std::size_t> seeds = SpreadSeeds(cloud, 25, 7);
  ASSERT_EQ(seeds.size(), 25u);
  EXPECT_EQ(seeds, SpreadSeeds(cloud, 25, 7));  // deterministic
  EXPECT_NE(seeds[0], SpreadSeeds(cloud, 25, 8)[0]);
  EXPECT_EQ(std::set<std::size_t>(seeds.begin(), seeds.end()).size(), seeds.size());
  double last = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < seeds.size(); ++k) {
    // Brute force: the farthest valid point from seeds[0..k-1].
    double farthest = -1.0;
    for (const Eigen::Vector3f& p : cloud.points) {
      if (!p.allFinite()) continue;
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < k; ++j)
        d = std::min(d, (p - cloud.points[seeds[j]]).cast<double>().norm());
      farthest = std::max(farthest, d);
    }
    double chosen = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < k; ++j) {
      chosen =
          std::min(chosen, (cloud.points[seeds[k]] - cloud.points[seeds[j]]).cast<double>().norm());
    }
    EXPECT_NEAR(chosen, farthest, 1e-6);
    EXPECT_LE(chosen, last + 1e-6);  // the selection distances never grow
    last = chosen;
  }
}

TEST(SpreadSeeds, FewDistinctPointsAndEmptyClouds) {
  PointCloud cloud;
  for (int i = 0; i < 30; ++i) cloud.points.emplace_back(float(i % 3), 0.0f, 0.0f);
  cloud.points.emplace_back(Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  EXPECT_EQ(SpreadSeeds(cloud, 10, 0).size(), 3u);
  EXPECT_EQ(SpreadSeeds(cloud, 2, 0).size(), 2u);
  EXPECT_TRUE(SpreadSeeds(cloud, 0, 0).empty());
  EXPECT_TRUE(SpreadSeeds(PointCloud{}, 5, 0).empty());
}

TEST(EstimateNormal, PlaneAndLine) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, 1.0).normalized();
  const Eigen::Vector3d e1 = n.unitOrthogonal();
  const Eigen::Vector3d e2 = n.cross(e1);
  PointCloud cloud;
  std::vector<std::size_t> all;
  for (int i = 0; i < 300; ++i) {
    cloud.points.push_back((Eigen::Vector3d(1, 2, 3) + u(rng) * e1 + u(rng) * e2).cast<float>());
    all.push_back(cloud.points.size() - 1);
  }
  const NormalEstimate up = EstimateNormal(cloud, all, Eigen::Vector3d(1, 2, 3) + 5 * n);
  EXPECT_GT(up.normal.dot(n), 1 - 1e-6);
  EXPECT_LT(up.surface_variation, 1e-9);
  EXPECT_TRUE(up.well_defined);
  const NormalEstimate down = EstimateNormal(cloud, all, Eigen::Vector3d(1, 2, 3) - 5 * n);
  EXPECT_LT(down.normal.dot(n), -1 + 1e-6);
  PointCloud line;
  for (int i = 0; i < 10; ++i) line.points.emplace_back(float(i), float(2 * i), 0.0f);
  const std::vector<std::size_t> idx = {0, 1, 2, 3, 4};
  EXPECT_FALSE(EstimateNormal(line, idx, Eigen::Vector3d::Zero()).well_defined);
  const std::vector<std::size_t> two = {0, 1};
  EXPECT_THROW(EstimateNormal(line, two, Eigen::Vector3d::Zero()), std::invalid_argument);
  const std::vector<std::size_t> out = {0, 1, 99};
  EXPECT_THROW(EstimateNormal(line, out, Eigen::Vector3d::Zero()), std::invalid_argument);
  line.points[2].z() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(EstimateNormal(line, idx, Eigen::Vector3d::Zero()), std::invalid_argument);
}

class SaliencyOnSimulatedScene : public ::testing::Test {
 protected:
  void SetUp() override {
    cloud_ = test::RenderDepth(test::SimCamera{}, test::DefaultScene(), 0.02, 0.0, 1);
    index_ = std::make_unique<NeighborhoodIndex>(cloud_);
    up_ = test::DefaultScene().planes[0].n;  // world up in the optical frame
    options_.gravity = -9.81 * up_;
  }
  std::size_t PixelOf(int col, int row) const { return static_cast<std::size_t>(row) * 640 + col; }

  PointCloud cloud_;
  std::unique_ptr<NeighborhoodIndex> index_;
  Eigen::Vector3d up_;
  SalientSeedOptions options_;
};

TEST_F(SaliencyOnSimulatedScene, FloorIsSalientWallAndCreaseAreNot) {
  // A floor pixel, a wall pixel, and a floor pixel 0.06 m from the wall: there the half-radius
  // neighborhood (0.055 m) sees only the floor but the full one (0.11 m) the wall too.
  const test::SimPlane wall_plane = test::DefaultScene().planes[1];
  std::size_t floor = 0, wall = 0, crease = 0;
  double best_crease = 1e9;
  for (int row = 0; row < 480; ++row) {
    const Eigen::Vector3f& p = cloud_.points[PixelOf(40, row)];
    if (!p.allFinite()) continue;
    const double h = up_.dot(p.cast<double>()) + 0.8;  // height above the floor
    const double to_wall = std::abs(wall_plane.n.dot(p.cast<double>()) - wall_plane.offset);
    if (std::abs(h) < 1e-6 && floor == 0 && row > 400) floor = PixelOf(40, row);
    if (h > 0.15 && wall == 0) wall = PixelOf(40, row);
    if (std::abs(h) < 1e-6 && std::abs(to_wall - 0.06) < best_crease) {
      best_crease = std::abs(to_wall - 0.06);
      crease = PixelOf(40, row);
    }
  }
  ASSERT_LT(best_crease, 0.01);
  ASSERT_NE(floor, 0u);
  ASSERT_NE(wall, 0u);
  const Saliency f = EvaluateSaliency(cloud_, *index_, floor, options_);
  EXPECT_TRUE(f.salient);
  EXPECT_GT(f.normal.dot(up_), 0.999);
  EXPECT_GT(f.normal_agreement, 0.999);
  const Saliency w = EvaluateSaliency(cloud_, *index_, wall, options_);
  EXPECT_FALSE(w.salient);
  EXPECT_LT(w.gravity_alignment, 0.2);
  const Saliency c = EvaluateSaliency(cloud_, *index_, crease, options_);
  EXPECT_FALSE(c.salient);
  EXPECT_LT(c.normal_agreement, 0.9645);  // the difference of normals flags the crease
}

TEST_F(SaliencyOnSimulatedScene, SalientSeedsPassBothTestsAndAreDeterministic) {
  options_.max_seeds = 40;
  options_.min_separation_m = 0.1;
  const std::vector<std::size_t> seeds = SalientSeeds(cloud_, *index_, options_);
  EXPECT_EQ(seeds.size(), 40u);
  EXPECT_EQ(seeds, SalientSeeds(cloud_, *index_, options_));
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const Saliency s = EvaluateSaliency(cloud_, *index_, seeds[i], options_);
    EXPECT_TRUE(s.salient);
    EXPECT_GE(s.gravity_alignment, options_.min_gravity_alignment);
    EXPECT_GE(s.normal_agreement, options_.min_normal_agreement);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((cloud_.points[seeds[i]] - cloud_.points[seeds[j]]).norm(), 0.1 - 1e-6);
    }
  }
  options_.max_candidates = 5;
  EXPECT_LE(SalientSeeds(cloud_, *index_, options_).size(), 5u);
}

TEST_F(SaliencyOnSimulatedScene, BadOptionsAndIndicesThrow) {
  const auto bad = [&](auto mutate) {
    SalientSeedOptions o = options_;
    mutate(o);
    EXPECT_THROW(SalientSeeds(cloud_, *index_, o), std::invalid_argument);
  };
  bad([](SalientSeedOptions& o) { o.normal_radius_m = 0; });
  bad([](SalientSeedOptions& o) { o.normal_radius_m = std::nan(""); });
  bad([](SalientSeedOptions& o) { o.gravity = Eigen::Vector3d::Zero(); });
  bad([](SalientSeedOptions& o) { o.min_neighbors = 2; });
  bad([](SalientSeedOptions& o) { o.min_normal_agreement = std::nan(""); });
  bad([](SalientSeedOptions& o) { o.min_separation_m = -1; });
  EXPECT_THROW(EvaluateSaliency(cloud_, *index_, cloud_.points.size(), options_),
               std::invalid_argument);
  std::size_t invalid = 0;
  while (cloud_.points[invalid].allFinite()) ++invalid;
  EXPECT_THROW(EvaluateSaliency(cloud_, *index_, invalid, options_), std::invalid_argument);
  const PointCloud other =
      test::RenderDepth(test::SimCamera{32, 24, 25, 25, 15.5, 11.5}, test::DefaultScene(), 0, 0, 1);
  EXPECT_THROW(SalientSeeds(other, *index_, options_), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
