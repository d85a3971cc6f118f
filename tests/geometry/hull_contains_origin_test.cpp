// HullContainsOrigin against brute force: the origin in the polygon of ConvexHull's vertices.
#include "geometry/hull_contains_origin.h"

#include <random>

#include <gtest/gtest.h>

#include "fitting/convex_hull.h"

namespace foothold::internal {
namespace {

// The origin inside or on the counter-clockwise hull polygon (brute force over its edges).
bool InHull(const std::vector<Eigen::Vector2d>& points) {
  const std::vector<Eigen::Vector2d> hull = ConvexHull(points);
  if (hull.size() < 3) return false;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (Orientation(hull[i], hull[(i + 1) % hull.size()], Eigen::Vector2d::Zero()) < 0.0) {
      return false;
    }
  }
  return true;
}

TEST(HullContainsOrigin, MatchesTheHullPolygonOnRandomSets) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int n = 3 + trial % 12;
    const Eigen::Vector2d shift(0.5 * u(rng), 0.5 * u(rng));
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < n; ++i)
      points.emplace_back(0.5 * u(rng) + shift.x(), 0.5 * u(rng) + shift.y());
    const bool expected = InHull(points);
    EXPECT_EQ(HullContainsOrigin(points), expected) << trial;
    inside += expected;
  }
  EXPECT_GT(inside, 2000);  // both answers are exercised
  EXPECT_LT(inside, 18000);
}

TEST(HullContainsOrigin, EdgeCases) {
  EXPECT_FALSE(HullContainsOrigin({}));
  EXPECT_FALSE(HullContainsOrigin({{1.0, 0.0}}));
  EXPECT_TRUE(HullContainsOrigin({{0.0, 0.0}}));
  // On a segment through the origin: a gap of exactly pi on both sides.
  EXPECT_TRUE(HullContainsOrigin({{1.0, 0.0}, {-1.0, 0.0}}));
  EXPECT_FALSE(HullContainsOrigin({{1.0, 0.1}, {-1.0, 0.1}}));
  EXPECT_TRUE(HullContainsOrigin({{1.0, 1.0}, {-1.0, 1.0}, {0.0, -1.0}}));
  EXPECT_FALSE(HullContainsOrigin({{1.0, 1.0}, {2.0, 1.0}, {1.5, 3.0}}));
}

}  // namespace
}  // namespace foothold::internal
