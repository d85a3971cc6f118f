// The frame grid's neighbourhood visits against brute force over the same points.
#include "mapping/frame_grid.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <limits>

namespace foothold::internal {
namespace {

std::vector<Eigen::Vector3f> Sorted(std::vector<Eigen::Vector3f> v) {
  std::sort(v.begin(), v.end(), [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return v;
}

TEST(FrameGrid, VisitsExactlyThePointsWithinTheGroundRadius) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const double inf = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Vector3d up = Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 1.0).normalized();
    const GroundFrame ground(up);
    PointCloud cloud;
    for (int i = 0; i < 2000; ++i) {
      cloud.points.push_back(i % 9 == 0 ? Eigen::Vector3f::Constant(std::nanf(""))
                                        : Eigen::Vector3f(u(rng), u(rng), 0.3 * u(rng)));
    }
    cloud.width = static_cast<std::uint32_t>(cloud.points.size());
    // A clip box on some trials; a tiny max cell count would be kMaxCells, so the cell size is
    // varied instead.
    const bool clipped = trial % 3 == 0;
    const Eigen::Vector2d lo = clipped ? Eigen::Vector2d(-1.0, -0.5) : Eigen::Vector2d(-inf, -inf);
    const Eigen::Vector2d hi = clipped ? Eigen::Vector2d(1.5, 1.0) : Eigen::Vector2d(inf, inf);
    const double cell = 0.05 + 0.05 * (trial % 5);
    const std::vector<Eigen::Vector3f> taken = SampleGroundPoints(cloud, ground, lo, hi, 1000000);
    const FrameGrid grid(taken, ground, cell);
    for (int q = 0; q < 20; ++q) {
      const Eigen::Vector2d g(u(rng), u(rng));
      const double r = 0.02 + 0.3 * std::abs(u(rng));
      std::vector<Eigen::Vector3f> got;
      grid.ForEachNear(g, r, [&](const Eigen::Vector3f& p) { got.push_back(p); });
      std::vector<Eigen::Vector3f> expected;
      for (const Eigen::Vector3f& p : cloud.points) {
        if (!IsValidPoint(p)) continue;
        const Eigen::Vector2d gp = ground.Ground(p.cast<double>());
        if ((gp.array() < lo.array()).any() || (gp.array() > hi.array()).any()) continue;
        if ((gp.cast<float>().cast<double>() - g).squaredNorm() <= r * r) expected.push_back(p);
      }
      ASSERT_EQ(Sorted(got), Sorted(expected)) << "trial " << trial << " query " << q;
    }
  }
}

TEST(SampleGroundPoints, TakesEverySthPointAndHandlesEmptyClouds) {
  PointCloud cloud;
  for (int i = 0; i < 100; ++i) cloud.points.emplace_back(0.001f * i, 0.0f, 0.0f);
  cloud.width = 100;
  const GroundFrame ground(Eigen::Vector3d::UnitZ());
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector3f> sub =
      SampleGroundPoints(cloud, ground, Eigen::Vector2d(-inf, -inf), Eigen::Vector2d(inf, inf), 10);
  ASSERT_EQ(sub.size(), 10u);  // every 10th
  EXPECT_EQ(sub[1], cloud.points[10]);
  PointCloud empty;
  EXPECT_TRUE(
      SampleGroundPoints(empty, ground, Eigen::Vector2d(-inf, -inf), Eigen::Vector2d(inf, inf), 10)
          .empty());
  const FrameGrid none({}, ground, 0.1);
  EXPECT_EQ(none.size(), 0u);
  int visits = 0;
  none.ForEachNear(Eigen::Vector2d::Zero(), 1.0, [&](const Eigen::Vector3f&) { ++visits; });
  EXPECT_EQ(visits, 0);
}

}  // namespace
}  // namespace foothold::internal
