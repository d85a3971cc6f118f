#include "plan/height_grid.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace foothold::internal {
namespace {

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

TEST(HeightGrid, MatchesBruteForceOnRandomPoints) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  // A tilted up, so ground coordinates and heights are not the world's.
  const GroundFrame G(Eigen::Vector3d(0.2, -0.3, 1.0));
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 3000; ++i) points.emplace_back(u(rng), u(rng), 0.3f * u(rng));
  points.emplace_back(std::nanf(""), 0.0f, 0.0f);  // skipped
  const HeightGrid grid(G, points, 0.03);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector2d g(u(rng), u(rng));
    const double radius = 0.02 + 0.1 * std::abs(u(rng));
    const double lo = 0.2 * u(rng), hi = lo + 0.2 * std::abs(u(rng));
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const Eigen::Vector3d p = points[i].cast<double>();
      const double h = static_cast<float>(G.Height(p));
      if ((G.Ground(p).cast<float>().cast<double>() - g).norm() > radius || h < lo || h > hi) {
        continue;
      }
      if (!best || h > static_cast<float>(G.Height(points[*best].cast<double>()))) best = i;
    }
    const std::optional<std::size_t> got = grid.HighestIn(g, radius, lo, hi);
    ASSERT_EQ(got.has_value(), best.has_value()) << "query " << q;
    if (got) {
      EXPECT_FLOAT_EQ(static_cast<float>(G.Height(points[*got].cast<double>())),
                      static_cast<float>(G.Height(points[*best].cast<double>())));
    }
    const Eigen::Vector2d b(u(rng), u(rng));
    const double half = 0.05 * std::abs(u(rng)) + 0.01;
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const Eigen::Vector3d p = points[i].cast<double>();
      if (SegmentDistance(G.Ground(p).cast<float>().cast<double>(), g, b) <= half) {
        top = std::max(top, static_cast<double>(static_cast<float>(G.Height(p))));
      }
    }
    EXPECT_EQ(grid.MaxAlong(g, b, half), top) << "query " << q;
  }
}

TEST(HeightGrid, RejectsABadCell) {
  const GroundFrame G(Eigen::Vector3d::UnitZ());
  EXPECT_THROW(HeightGrid(G, {}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace foothold::internal
