// ComputeSurfaceCells against a brute-force binning and principal component analysis of the same
// points, and GroundSeeds / SalientCellSeeds on surfaces whose ground is known.
#include "foothold/fitting/surface_cells.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <tuple>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "foothold/fitting/seeds.h"

namespace foothold {
namespace {

PointCloud Cloud(const std::vector<Eigen::Vector3d>& points) {
  PointCloud cloud;
  for (const Eigen::Vector3d& p : points) cloud.points.push_back(p.cast<float>());
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  cloud.height = 1;
  return cloud;
}

TEST(SurfaceCells, MatchBruteForceBinningAndPca) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.002);
  // Points on a tilted plane through a 1 m box, plus NaNs that must be skipped.
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.1, 1.0).normalized();
  const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  for (int i = 0; i < 20000; ++i) {
    points.push_back(Eigen::Vector3d(5.0, -3.0, 1.0) + u(rng) * a + u(rng) * b + noise(rng) * n);
  }
  PointCloud cloud = Cloud(points);
  cloud.points.insert(cloud.points.begin() + 7, Eigen::Vector3f::Constant(NAN));
  SurfaceCellOptions options;
  options.cell_size_m = 0.25;
  options.viewpoint_W = Eigen::Vector3d(5.0, -3.0, 10.0);
  const SurfaceCells cells = ComputeSurfaceCells(cloud, options);
  EXPECT_EQ(cells.stride, 1u);
  // Brute force: bin by floor(p / size), in order of first appearance.
  std::map<std::tuple<long, long, long>, std::vector<Eigen::Vector3d>> bins;
  std::vector<std::tuple<long, long, long>> order;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3f f = p.cast<float>();
    const auto key = std::make_tuple(static_cast<long>(std::floor(f.x() / 0.25)),
                                     static_cast<long>(std::floor(f.y() / 0.25)),
                                     static_cast<long>(std::floor(f.z() / 0.25)));
    if (bins[key].empty()) order.push_back(key);
    bins[key].push_back(f.cast<double>());
  }
  std::size_t k = 0;
  for (const auto& key : order) {
    const std::vector<Eigen::Vector3d>& bin = bins[key];
    if (bin.size() < options.min_count) continue;
    ASSERT_LT(k, cells.cells.size());
    const SurfaceCell& c = cells.cells[k++];
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : bin) mean += p;
    mean /= static_cast<double>(bin.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : bin) cov += (p - mean) * (p - mean).transpose();
    cov /= static_cast<double>(bin.size());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
    EXPECT_EQ(c.count, bin.size());
    EXPECT_LT((c.centroid_W - mean).norm(), 1e-9);
    EXPECT_LT((c.spread_m - eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt()).norm(), 1e-7);
    Eigen::Vector3d normal = eigen.eigenvectors().col(0);
    if (normal.dot(options.viewpoint_W - mean) < 0.0) normal = -normal;
    EXPECT_GT(c.normal_W.dot(normal), 1.0 - 1e-6);
    // The plane's normal, toward the viewpoint above it.
    if (bin.size() > 100) {
      EXPECT_GT(c.normal_W.dot(n), 0.999);
    }
  }
  EXPECT_EQ(k, cells.cells.size());
  // A stride: at most about max_points points are used.
  options.max_points = 5000;
  const SurfaceCells strided = ComputeSurfaceCells(cloud, options);
  EXPECT_EQ(strided.stride, 5u);  // ceil(20001 points / 5000)
  std::size_t used = 0;
  for (const SurfaceCell& c : strided.cells) used += c.count;
  EXPECT_LE(used, 5000u);
}

TEST(SurfaceCells, APairIsTheCellsOfBothSizes) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 30000; ++i) {
    const double x = u(rng), y = u(rng);
    points.emplace_back(x + 3.0, y - 2.0, 0.3 * std::sin(2.0 * x) + 0.01 * u(rng));
  }
  const PointCloud cloud = Cloud(points);
  SurfaceCellOptions options;
  options.cell_size_m = 0.125;  // a power of 2: the two grids' corners coincide exactly
  options.viewpoint_W = Eigen::Vector3d(3.0, -2.0, 5.0);
  const SurfaceCellPair pair = ComputeSurfaceCellPair(cloud, options);
  const SurfaceCells fine = ComputeSurfaceCells(cloud, options);
  options.cell_size_m = 0.25;
  const SurfaceCells coarse = ComputeSurfaceCells(cloud, options);
  const auto same = [](const SurfaceCell& a, const SurfaceCell& b) {
    return a.count == b.count && (a.centroid_W - b.centroid_W).norm() < 1e-9 &&
           (a.spread_m - b.spread_m).norm() < 1e-7 && a.normal_W.dot(b.normal_W) > 1.0 - 1e-9;
  };
  ASSERT_EQ(pair.fine.cells.size(), fine.cells.size());
  for (std::size_t i = 0; i < fine.cells.size(); ++i) {
    EXPECT_TRUE(same(pair.fine.cells[i], fine.cells[i])) << i;
  }
  // The coarse cells are the direct ones, in the order of their first fine cube's first point:
  // compare them as sets (by centroid).
  ASSERT_EQ(pair.coarse.cells.size(), coarse.cells.size());
  for (const SurfaceCell& c : coarse.cells) {
    const auto match = std::find_if(pair.coarse.cells.begin(), pair.coarse.cells.end(),
                                    [&](const SurfaceCell& p) { return same(p, c); });
    EXPECT_NE(match, pair.coarse.cells.end());
  }
  // Each fine cell lies in its parent's cube.
  ASSERT_EQ(pair.parent.size(), pair.fine.cells.size());
  for (std::size_t i = 0; i < pair.parent.size(); ++i) {
    ASSERT_LT(pair.parent[i], pair.coarse.cells.size());
    const Eigen::Vector3d a = (pair.fine.cells[i].centroid_W / 0.25).array().floor();
    const Eigen::Vector3d b = (pair.coarse.cells[pair.parent[i]].centroid_W / 0.25).array().floor();
    EXPECT_EQ(a, b);
  }
}

TEST(SurfaceCells, BadOptionsFailCleanly) {
  SurfaceCellOptions options;
  options.cell_size_m = 0.0;
  EXPECT_THROW(ComputeSurfaceCells(PointCloud{}, options), std::invalid_argument);
  options = {};
  options.min_count = 2;
  EXPECT_THROW(ComputeSurfaceCells(PointCloud{}, options), std::invalid_argument);
  options = {};
  options.viewpoint_W.x() = NAN;
  EXPECT_THROW(ComputeSurfaceCells(PointCloud{}, options), std::invalid_argument);
  EXPECT_TRUE(ComputeSurfaceCells(PointCloud{}, {}).cells.empty());
  // Coordinates far beyond the grid (1e30 m) share its outermost cells: no overflow.
  std::vector<Eigen::Vector3d> far_points;
  for (int i = 0; i < 6; ++i) far_points.emplace_back(1e30, -1e30, 0.01 * i);
  const PointCloud far = Cloud(far_points);
  EXPECT_EQ(ComputeSurfaceCells(far, {}).cells.size(), 1u);
}

// A floor (z = 0, 2 x 2 m, dense near x = 0 and sparse far: a sensor's falloff), a wall (x = 1)
// and a 0.3 m high box top (0.4 x 0.4 m) on the floor.
PointCloud FloorWallBox() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 40000; ++i) {
    const double x = -1.0 + 2.0 * u(rng) * u(rng);  // density falling with x
    points.emplace_back(x, -1.0 + 2.0 * u(rng), 0.0);
  }
  for (int i = 0; i < 20000; ++i) points.emplace_back(1.0, -1.0 + 2.0 * u(rng), 1.5 * u(rng));
  for (int i = 0; i < 4000; ++i) {
    points.emplace_back(-0.6 + 0.4 * u(rng), 0.2 + 0.4 * u(rng), 0.3);
  }
  return Cloud(points);
}

TEST(GroundSeeds, OnUpFacingGroundEvenOverItsArea) {
  const PointCloud cloud = FloorWallBox();
  GroundSeedOptions options;
  options.cell_size_m = 0.125;
  options.viewpoint_W = Eigen::Vector3d(0.0, 0.0, 2.0);
  options.count = 60;
  const std::vector<Eigen::Vector3d> seeds = GroundSeeds(cloud, options);
  ASSERT_EQ(seeds.size(), 60u);
  int far = 0, on_box = 0;
  for (const Eigen::Vector3d& s : seeds) {
    EXPECT_TRUE(std::abs(s.z()) < 1e-6 || std::abs(s.z() - 0.3) < 1e-6) << s.transpose();
    EXPECT_LT(s.x(), 1.0 - 1e-3);  // never on the wall
    far += s.x() > 0.0;
    on_box += std::abs(s.z() - 0.3) < 1e-6;
  }
  // Even over the area, not the points: the far half of the floor holds a quarter of the floor's
  // points but about half its area (less the box), so about half the seeds.
  EXPECT_GE(far, 20);
  EXPECT_GE(on_box, 1);
  // Deterministic, and a different random seed moves them.
  EXPECT_EQ(GroundSeeds(cloud, options), seeds);
  options.random_seed = 9;
  EXPECT_NE(GroundSeeds(cloud, options), seeds);
  // Dense: about one seed per (0.9 x cell) of ground, ~ (4 - 0.16 + 0.16) m^2 / 0.0127 m^2.
  options.count = 0;
  options.dense_spacing_m = 0.9 * options.cell_size_m;
  const std::size_t dense = GroundSeeds(cloud, options).size();
  EXPECT_GT(dense, 150u);
  EXPECT_LT(dense, 400u);
  // Up along +x: only the wall is ground (seen from x < 1).
  options.count = 10;
  options.up_W = -Eigen::Vector3d::UnitX();
  options.viewpoint_W = Eigen::Vector3d(0.0, 0.0, 0.5);
  for (const Eigen::Vector3d& s : GroundSeeds(cloud, options)) EXPECT_NEAR(s.x(), 1.0, 1e-6);
  // More seeds than ground cells: the rest from cells of half the side.
  options.up_W = Eigen::Vector3d::UnitZ();
  options.viewpoint_W = Eigen::Vector3d(0.0, 0.0, 2.0);
  options.count = 2000;
  const std::vector<Eigen::Vector3d> many = GroundSeeds(cloud, options);
  EXPECT_GT(many.size(), dense);
  EXPECT_LE(many.size(), 2000u);
}

TEST(GroundSeeds, LinesOfPointsAreNotGround) {
  // Rings of a lidar on flat ground: points on circles 0.5 m apart, each a line in its cells.
  std::vector<Eigen::Vector3d> points;
  for (int ring = 1; ring <= 4; ++ring) {
    for (int i = 0; i < 2000; ++i) {
      const double a = 2.0 * M_PI * i / 2000.0;
      points.emplace_back(0.5 * ring * std::cos(a), 0.5 * ring * std::sin(a), -1.5);
    }
  }
  GroundSeedOptions options;
  options.cell_size_m = 0.125;
  options.count = 50;
  EXPECT_TRUE(GroundSeeds(Cloud(points), options).empty());
  options.min_width = 0.0;
  EXPECT_FALSE(GroundSeeds(Cloud(points), options).empty());
}

TEST(SalientCellSeeds, FlatUpFacingCellsOnly) {
  const PointCloud cloud = FloorWallBox();
  SalientSeedOptions options;
  options.max_seeds = 40;
  const std::vector<Eigen::Vector3d> seeds =
      SalientCellSeeds(cloud, options, Eigen::Vector3d(0.0, 0.0, 2.0));
  ASSERT_EQ(seeds.size(), 40u);
  for (const Eigen::Vector3d& s : seeds) {
    EXPECT_TRUE(std::abs(s.z()) < 1e-6 || std::abs(s.z() - 0.3) < 1e-6) << s.transpose();
  }
  options.min_separation_m = 0.5;
  EXPECT_LT(SalientCellSeeds(cloud, options, Eigen::Vector3d(0.0, 0.0, 2.0)).size(), 40u);
  options.normal_radius_m = -1.0;
  EXPECT_THROW(SalientCellSeeds(cloud, options, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(GroundSeeds, BadOptionsFailCleanly) {
  GroundSeedOptions options;
  options.max_slope_deg = 0.0;
  EXPECT_THROW(GroundSeeds(PointCloud{}, options), std::invalid_argument);
  options = {};
  options.min_width = 1.0;
  EXPECT_THROW(GroundSeeds(PointCloud{}, options), std::invalid_argument);
  options = {};
  options.up_W = Eigen::Vector3d::Zero();
  EXPECT_THROW(GroundSeeds(PointCloud{}, options), std::invalid_argument);
  options = {};
  options.dense_spacing_m = 0.0;
  EXPECT_THROW(GroundSeeds(PointCloud{}, options), std::invalid_argument);
  EXPECT_TRUE(GroundSeeds(PointCloud{}, {}).empty());
}

}  // namespace
}  // namespace foothold
