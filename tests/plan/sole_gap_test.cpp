#include "plan/sole_gap.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "foothold/contact/foot_factory.h"

namespace foothold::internal {
namespace {

// A random convex polygon: a rotated, shifted rectangle or regular polygon.
std::vector<Eigen::Vector2d> RandomConvex(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 3 + static_cast<int>(u(rng) * 6);
  const double rx = 0.05 + 0.2 * u(rng), ry = 0.05 + 0.2 * u(rng);
  const double turn = 2 * M_PI * u(rng);
  const Eigen::Vector2d c(u(rng) - 0.5, u(rng) - 0.5);
  const Eigen::Rotation2Dd R(turn);
  std::vector<Eigen::Vector2d> poly;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    poly.push_back(c + R * Eigen::Vector2d(rx * std::cos(a), ry * std::sin(a)));
  }
  return poly;
}

// Brute force: the least distance between dense samples of the two boundaries, 0 when a sample of
// one lies inside the other.
double BruteGap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  const auto samples = [](const std::vector<Eigen::Vector2d>& p) {
    std::vector<Eigen::Vector2d> s;
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (int k = 0; k < 200; ++k) s.push_back(p[i] + (p[(i + 1) % p.size()] - p[i]) * k / 200.0);
    }
    return s;
  };
  const auto inside = [](const Eigen::Vector2d& q, const std::vector<Eigen::Vector2d>& p) {
    bool pos = false, neg = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d e = p[(i + 1) % p.size()] - p[i], d = q - p[i];
      const double c = e.x() * d.y() - e.y() * d.x();
      pos |= c > 0;
      neg |= c < 0;
    }
    return !(pos && neg);
  };
  const std::vector<Eigen::Vector2d> sa = samples(a), sb = samples(b);
  for (const auto& q : sa) {
    if (inside(q, b)) return 0.0;
  }
  for (const auto& q : sb) {
    if (inside(q, a)) return 0.0;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : sa) {
    for (const auto& q : sb) best = std::min(best, (p - q).norm());
  }
  return best;
}

TEST(SoleGap, MatchesBruteForceOnRandomConvexPolygons) {
  std::mt19937_64 rng(11);
  int apart = 0, overlapping = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const auto a = RandomConvex(rng), b = RandomConvex(rng);
    const double gap = ConvexPolygonGap(a, b);
    const double brute = BruteGap(a, b);
    // The boundary samples are 1/200 of an edge apart (at most ~2.5 mm).
    EXPECT_NEAR(gap, brute, 2.5e-3) << "trial " << trial;
    EXPECT_LE(gap, brute + 1e-12) << "trial " << trial;
    EXPECT_EQ(gap == 0.0, brute == 0.0) << "trial " << trial;
    (gap > 0.0 ? apart : overlapping)++;
    EXPECT_EQ(gap, ConvexPolygonGap(b, a));
  }
  EXPECT_GT(apart, 30);
  EXPECT_GT(overlapping, 30);
}

TEST(SoleGap, SolesSideBySide) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const GroundFrame G(Eigen::Vector3d::UnitZ());
  const auto left = GroundFootprint(*foot, Pose(Eigen::Vector3d::Zero(), {0, 0.1, 0}), G);
  const auto right = GroundFootprint(*foot, Pose(Eigen::Vector3d::Zero(), {0, -0.1, 0.05}), G);
  EXPECT_NEAR(ConvexPolygonGap(left, right), 0.1, 1e-12);  // 0.2 apart, 0.1 wide
  // A sole turned a quarter turn about its centre reaches 0.1 m to each side: at y = -0.15 it
  // ends 0.1 m short of the left sole (which starts at y = 0.05), at y = -0.05 it touches it.
  const Eigen::Vector3d quarter(0, 0, M_PI / 2);
  EXPECT_NEAR(ConvexPolygonGap(left, GroundFootprint(*foot, Pose(quarter, {0, -0.15, 0}), G)), 0.1,
              1e-12);
  EXPECT_NEAR(ConvexPolygonGap(left, GroundFootprint(*foot, Pose(quarter, {0, -0.05, 0}), G)), 0.0,
              1e-12);
}

}  // namespace
}  // namespace foothold::internal
