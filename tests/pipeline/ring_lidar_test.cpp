// The pipeline on a simulated ring lidar (a 128-beam, 1024-column scanner like an Ouster OS1-128:
// 45 degrees of vertical field, organized by beam and azimuth, 1 cm of range noise) 0.8 m above
// the built-in terrain. Its rings spread apart with range, so most of the far ground holds one
// ring per neighborhood: the ground seeds must go where a patch can be fitted (cells whose points
// spread both ways), and the organized cloud, which is not a pinhole image, is searched with the
// k-d tree.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/scene/terrain.h"

namespace foothold {
namespace {

PointCloud RingLidarScan(const Eigen::Vector3d& sensor_W) {
  const Terrain terrain = DefaultTerrain();
  PointCloud cloud;
  cloud.width = 1024;
  cloud.height = 128;
  cloud.sensor_origin = sensor_W;
  cloud.has_viewpoint = true;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (std::uint32_t beam = 0; beam < cloud.height; ++beam) {
    const double elevation = (-22.5 + 45.0 * beam / (cloud.height - 1)) * M_PI / 180.0;
    for (std::uint32_t column = 0; column < cloud.width; ++column) {
      const double azimuth = 2.0 * M_PI * column / cloud.width;
      Ray ray;
      ray.origin_W = sensor_W;
      ray.direction_W =
          Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                          std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
      const std::optional<TerrainHit> hit = terrain.Intersect(ray, 0.0, 20.0);
      const double range = hit.has_value() ? hit->hit.t + noise(rng) : NAN;
      cloud.points.push_back((sensor_W + range * ray.direction_W).cast<float>());
    }
  }
  return cloud;
}

TEST(RingLidar, SeedsGoWherePatchesFitAndFootholdsAreLevel) {
  const PointCloud cloud = RingLidarScan(Eigen::Vector3d(0.0, 0.0, 0.8));
  EXPECT_EQ(NeighborhoodIndex(cloud).method(), NeighborhoodSearch::kKdTree);
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineOptions options;
  options.threads = 0;
  const PipelineResult result = RunPipeline(cloud, *foot, options);
  EXPECT_EQ(result.up.source, UpSource::kSurfaces);
  // Measured 2.6 degrees (the bound for the shared clouds is 10).
  EXPECT_GT(result.up.up_W.z(), std::cos(5.0 * M_PI / 180.0));
  std::size_t no_patch = 0, stable = 0;
  for (const SeedResult& s : result.seeds) {
    const PatchRejection r = s.fit.fit.rejection;
    no_patch += r == PatchRejection::kSurfaceFit || r == PatchRejection::kBoundaryFit ||
                r == PatchRejection::kTooFewPoints;
    if (!s.map_index.has_value() || !s.contact->contact->stable) continue;
    ++stable;
    EXPECT_LT(s.slope_rad, 20.0 * M_PI / 180.0);
  }
  std::cout << result.seeds.size() << " seeds, " << no_patch << " without a patch, " << stable
            << " stable footholds in the map; " << 1e3 * result.timings.total_s << " ms\n";
  EXPECT_GT(result.seeds.size(), 100u);
  EXPECT_LT(no_patch, result.seeds.size() / 10);
  EXPECT_GE(stable, 40u);
}

}  // namespace
}  // namespace foothold
