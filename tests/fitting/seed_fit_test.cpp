// FitAtSeeds and FitWholeCloud: the same fit as FitPatch on the neighborhood gathered by hand,
// in seed order, and clean failures.
#include "foothold/fitting/seed_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"

namespace foothold {
namespace {

PointCloud SceneCloud() {
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(160, 120);
  return SimulateScan(DefaultTerrain(), camera, 7).cloud;
}

// The points of N(c, r) by brute force over the cloud, in index order.
std::vector<Eigen::Vector3d> BruteNeighborhood(const PointCloud& cloud, const Eigen::Vector3d& c,
                                               double r) {
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Vector3f& p : cloud.points) {
    if (!IsValidPoint(p)) continue;
    const Eigen::Vector3d q = p.cast<double>();
    const Eigen::Vector3d d = q - c;
    if (d.x() * d.x() + d.y() * d.y() + d.z() * d.z() <= r * r) out.push_back(q);
  }
  return out;
}

// `count` valid cloud points picked at random (m).
std::vector<Eigen::Vector3d> RandomValidPoints(const PointCloud& cloud, std::size_t count,
                                               std::uint64_t seed) {
  std::vector<Eigen::Vector3d> out;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, cloud.size() - 1);
  while (out.size() < count) {
    const Eigen::Vector3f& p = cloud.points[pick(rng)];
    if (IsValidPoint(p)) out.push_back(p.cast<double>());
  }
  return out;
}

// The fit options FitAtSeed gives FitPatch at a seed: the coverage test knows the ball.
FitOptions AtSeed(const FitOptions& fit, const Eigen::Vector3d& seed_W, double radius_m) {
  FitOptions at = fit;
  at.coverage.ball_center_W = seed_W;
  at.coverage.ball_radius_m = radius_m;
  return at;
}

// Equal, or both NaN (a test not reached).
bool Same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

TEST(FitAtSeeds, EachSeedIsFitPatchOnItsNeighborhood) {
  const PointCloud cloud = SceneCloud();
  const NeighborhoodIndex index(cloud);
  SeedFitOptions options;
  options.fit.viewpoint_W = cloud.sensor_origin;
  std::vector<Eigen::Vector3d> seeds_W = RandomValidPoints(cloud, 25, 3);
  seeds_W.push_back({100.0, 100.0, 100.0});  // far from every point: an empty neighborhood
  const std::vector<SeedFit> fits = FitAtSeeds(cloud, index, seeds_W, options);
  ASSERT_EQ(fits.size(), seeds_W.size());
  int accepted = 0;
  for (std::size_t s = 0; s < seeds_W.size(); ++s) {
    const std::vector<Eigen::Vector3d> points =
        BruteNeighborhood(cloud, seeds_W[s], options.radius_m);
    const PatchFit expected = FitPatch(points, AtSeed(options.fit, seeds_W[s], options.radius_m));
    EXPECT_TRUE(Same(fits[s].fit.coverage, expected.coverage)) << s;
    EXPECT_EQ(fits[s].seed_W, seeds_W[s]);
    EXPECT_EQ(fits[s].num_points, points.size());
    EXPECT_EQ(fits[s].fit.rejection, expected.rejection) << s;
    EXPECT_EQ(fits[s].fit.patch.has_value(), expected.patch.has_value());
    if (expected.patch.has_value() && fits[s].fit.patch.has_value()) {
      EXPECT_EQ(fits[s].fit.patch->k(), expected.patch->k());
      EXPECT_EQ(fits[s].fit.patch->pose().t(), expected.patch->pose().t());
    }
    accepted += fits[s].fit.accepted() ? 1 : 0;
  }
  EXPECT_EQ(fits.back().num_points, 0u);
  EXPECT_EQ(fits.back().fit.rejection, PatchRejection::kTooFewPoints);
  // Most of the scene is fittable terrain at this radius.
  EXPECT_GE(accepted, 15);
}

// neighborhood_max_points with each sample: FitPatch on the points the sample names (by hand
// for kIndexOrder, RadiusSample's for kImageLattice), and on a k-d tree both samples the same.
TEST(FitAtSeeds, EachNeighborhoodSampleIsFitPatchOnItsPoints) {
  const PointCloud cloud = SceneCloud();
  const NeighborhoodIndex window(cloud);
  const NeighborhoodIndex tree(cloud, NeighborhoodSearch::kKdTree);
  ASSERT_EQ(window.method(), NeighborhoodSearch::kImageWindow);
  const std::vector<Eigen::Vector3d> seeds_W = RandomValidPoints(cloud, 20, 5);
  SeedFitOptions options;
  options.fit.viewpoint_W = cloud.sensor_origin;
  options.neighborhood_max_points = 24;
  for (const NeighborhoodIndex* index : {&window, &tree}) {
    std::vector<std::vector<SeedFit>> by_sample;
    for (const NeighborhoodSample sample :
         {NeighborhoodSample::kIndexOrder, NeighborhoodSample::kImageLattice}) {
      SCOPED_TRACE(std::string(ToString(sample)) + (index == &tree ? " k-d tree" : " window"));
      options.neighborhood_sample = sample;
      by_sample.push_back(FitAtSeeds(cloud, *index, seeds_W, options));
      for (std::size_t s = 0; s < seeds_W.size(); ++s) {
        std::vector<Eigen::Vector3d> points;
        std::size_t n = 0;
        if (sample == NeighborhoodSample::kImageLattice) {
          std::vector<std::size_t> indices;
          n = index->RadiusSample(seeds_W[s], options.radius_m, 24, &indices);
          for (const std::size_t i : indices) points.push_back(cloud.points[i].cast<double>());
        } else {
          const std::vector<Eigen::Vector3d> all =
              BruteNeighborhood(cloud, seeds_W[s], options.radius_m);
          n = all.size();
          const std::size_t m = std::min<std::size_t>(n, 24);
          for (std::size_t i = 0; i < m; ++i) points.push_back(all[i * n / m]);
        }
        ASSERT_LE(points.size(), 24u);
        const PatchFit expected =
            FitPatch(points, AtSeed(options.fit, seeds_W[s], options.radius_m));
        const SeedFit& fit = by_sample.back()[s];
        EXPECT_TRUE(Same(fit.fit.coverage, expected.coverage)) << s;
        EXPECT_EQ(fit.num_points, n) << s;
        EXPECT_EQ(fit.fit.rejection, expected.rejection) << s;
        ASSERT_EQ(fit.fit.patch.has_value(), expected.patch.has_value()) << s;
        if (expected.patch.has_value()) {
          EXPECT_EQ(fit.fit.patch->k(), expected.patch->k()) << s;
          EXPECT_EQ(fit.fit.patch->pose().t(), expected.patch->pose().t()) << s;
        }
      }
    }
    if (index == &tree) {
      for (std::size_t s = 0; s < seeds_W.size(); ++s) {
        EXPECT_EQ(by_sample[0][s].num_points, by_sample[1][s].num_points);
        EXPECT_TRUE(Same(by_sample[0][s].fit.coverage, by_sample[1][s].fit.coverage)) << s;
        EXPECT_TRUE(Same(by_sample[0][s].fit.rms_distance_m, by_sample[1][s].fit.rms_distance_m))
            << s;
        EXPECT_EQ(by_sample[0][s].fit.rejection, by_sample[1][s].fit.rejection) << s;
      }
    }
  }
}

TEST(FitAtSeeds, NoSeedsNoFits) {
  const PointCloud cloud = SceneCloud();
  const NeighborhoodIndex index(cloud);
  EXPECT_TRUE(FitAtSeeds(cloud, index, {}, SeedFitOptions{}).empty());
}

TEST(FitAtSeeds, BadOptionsAndSeedsThrowNamingTheField) {
  const PointCloud cloud = SceneCloud();
  const NeighborhoodIndex index(cloud);
  const std::vector<Eigen::Vector3d> seeds_W = {cloud.sensor_origin};
  const auto message = [&](const SeedFitOptions& options,
                           const std::vector<Eigen::Vector3d>& seeds) -> std::string {
    try {
      FitAtSeeds(cloud, index, seeds, options);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no throw";
  };
  for (const double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    SeedFitOptions options;
    options.radius_m = bad;
    EXPECT_NE(message(options, seeds_W).find("radius_m"), std::string::npos);
  }
  SeedFitOptions threads;
  threads.threads = -1;
  EXPECT_NE(message(threads, seeds_W).find("threads = -1"), std::string::npos);
  SeedFitOptions fit;
  fit.fit.min_coverage = 2.0;
  EXPECT_NE(message(fit, seeds_W).find("min_coverage"), std::string::npos);
  EXPECT_NE(message({}, {{0.0, std::nan(""), 0.0}}).find("seeds_W[0]"), std::string::npos);

  PointCloud other = cloud;
  other.points.resize(10);
  other.width = 10;
  other.height = 1;
  try {
    FitAtSeeds(other, index, seeds_W, SeedFitOptions{});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("index.cloud_size"), std::string::npos) << e.what();
  }
}

TEST(FitWholeCloud, APlaneCloudGivesOnePlanePatchAtItsCentroid) {
  PointCloud cloud;
  double sx = 0.0, sy = 0.0;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) {
      const float x = 0.005f * static_cast<float>(i), y = 0.005f * static_cast<float>(j);
      cloud.points.emplace_back(x, y, 0.5f);
      sx += x;
      sy += y;
    }
  }
  cloud.points.emplace_back(std::nanf(""), 0.0f, 0.0f);  // invalid: ignored
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  FitOptions options;
  options.viewpoint_W = {0.1, 0.1, 2.0};
  const SeedFit fit = FitWholeCloud(cloud, options);
  EXPECT_EQ(fit.num_points, 1600u);
  EXPECT_NEAR(fit.seed_W.x(), sx / 1600, 1e-6);
  EXPECT_NEAR(fit.seed_W.y(), sy / 1600, 1e-6);
  EXPECT_NEAR(fit.seed_W.z(), 0.5, 1e-6);
  ASSERT_TRUE(fit.fit.accepted()) << fit.fit.message;
  EXPECT_EQ(fit.fit.patch->surface(), SurfaceType::kPlane);
  EXPECT_LT(fit.fit.rms_distance_m, 1e-6);
}

TEST(FitWholeCloud, AnEmptyCloudIsAStatusNotAnError) {
  const SeedFit fit = FitWholeCloud(PointCloud{}, FitOptions{});
  EXPECT_EQ(fit.num_points, 0u);
  EXPECT_EQ(fit.seed_W, Eigen::Vector3d::Zero());
  EXPECT_EQ(fit.fit.rejection, PatchRejection::kTooFewPoints);
  EXPECT_FALSE(fit.fit.patch.has_value());
  FitOptions bad;
  bad.max_residual_m = 0.0;
  EXPECT_THROW(FitWholeCloud(PointCloud{}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
