#include "plan/height_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/thrown_message.h"

namespace foothold::internal {
namespace {

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Random points in [-1, 1]^2 (x 0.3 in z), and with `far` also a second cluster 5 km away, so
// that the grid's bounding box is too large for its dense table and it keys cells by hash.
std::vector<Eigen::Vector3f> RandomPoints(bool far, std::mt19937_64* rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 3000; ++i) points.emplace_back(u(*rng), u(*rng), 0.3f * u(*rng));
  if (far) {
    for (int i = 0; i < 300; ++i) points.emplace_back(5000 + u(*rng), u(*rng), 0.3f * u(*rng));
  }
  points.emplace_back(std::nanf(""), 0.0f, 0.0f);  // skipped
  return points;
}

class HeightGridLayouts : public ::testing::TestWithParam<bool> {};

TEST_P(HeightGridLayouts, MatchesBruteForceOnRandomPoints) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  // A tilted up, so ground coordinates and heights are not the world's.
  const GroundFrame G(Eigen::Vector3d(0.2, -0.3, 1.0));
  const std::vector<Eigen::Vector3f> points = RandomPoints(GetParam(), &rng);
  const HeightGrid grid(G, points, 0.03);
  // The entries' ground points and heights, as the grid keeps them (float).
  const auto ground = [&](std::size_t i) {
    return G.Ground(points[i].cast<double>()).cast<float>().cast<double>().eval();
  };
  const auto height = [&](std::size_t i) {
    return static_cast<double>(static_cast<float>(G.Height(points[i].cast<double>())));
  };
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector2d g(u(rng), u(rng));
    const double radius = 0.02 + 0.1 * std::abs(u(rng));
    const double lo = 0.2 * u(rng), hi = lo + 0.2 * std::abs(u(rng));
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const double h = height(i);
      if ((ground(i) - g).norm() > radius || h < lo || h > hi) continue;
      if (!best || h > height(*best)) best = i;
    }
    const std::optional<std::size_t> got = grid.HighestIn(g, radius, lo, hi);
    ASSERT_EQ(got.has_value(), best.has_value()) << "query " << q;
    if (got) {
      EXPECT_EQ(height(*got), height(*best));
    }
    // The nearest in the window (ties: the lower index).
    std::optional<std::size_t> nearest;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const double h = height(i);
      const double d2 = (ground(i) - g).squaredNorm();
      if (d2 > radius * radius || h < lo || h > hi) continue;
      if (!nearest || d2 < (ground(*nearest) - g).squaredNorm()) nearest = i;
    }
    EXPECT_EQ(grid.NearestIn(g, radius, lo, hi), nearest) << "query " << q;
    const Eigen::Vector2d b(u(rng), u(rng));
    const double half = 0.05 * std::abs(u(rng)) + 0.01;
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      if (SegmentDistance(ground(i), g, b) <= half) top = std::max(top, height(i));
    }
    EXPECT_EQ(grid.MaxAlong(g, b, half), top) << "query " << q;
    // Each cell's highest point within the radius: the cells of the entries' ground points.
    std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> tops;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      if ((ground(i) - g).norm() > radius) continue;
      const auto cell = std::make_pair(static_cast<std::int64_t>(std::floor(ground(i).x() / 0.03)),
                                       static_cast<std::int64_t>(std::floor(ground(i).y() / 0.03)));
      const auto it = tops.find(cell);
      if (it == tops.end() || height(i) > height(it->second)) tops[cell] = i;
    }
    std::vector<std::array<double, 3>> want, seen;
    for (const auto& [cell, i] : tops) want.push_back({ground(i).x(), ground(i).y(), height(i)});
    grid.ForEachCellTop(g, radius, [&](const Eigen::Vector2d& p, double h) {
      seen.push_back({p.x(), p.y(), h});
    });
    std::sort(want.begin(), want.end());
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(seen, want) << "query " << q;
  }
  // The far cluster is found too.
  if (GetParam()) {
    const Eigen::Vector3d p(5000, 0, 0);
    EXPECT_TRUE(grid.HighestIn(G.Ground(p), 0.5, G.Height(p) - 1.0, G.Height(p) + 1.0));
  }
}

INSTANTIATE_TEST_SUITE_P(DenseAndHashed, HeightGridLayouts, ::testing::Bool());

TEST(HeightGrid, AnEmptyCloudHoldsNothing) {
  const GroundFrame G(Eigen::Vector3d::UnitZ());
  const std::vector<Eigen::Vector3f> none{Eigen::Vector3f(std::nanf(""), 0.0f, 0.0f)};
  const HeightGrid grid(G, none, 0.02);
  EXPECT_FALSE(grid.HighestIn({0, 0}, 1.0, -1.0, 1.0).has_value());
  EXPECT_FALSE(grid.NearestIn({0, 0}, 1.0, -1.0, 1.0).has_value());
  EXPECT_EQ(grid.MaxAlong({0, 0}, {1, 1}, 0.1), -std::numeric_limits<double>::infinity());
  int visits = 0;
  grid.ForEachCellTop({0, 0}, 1.0, [&](const Eigen::Vector2d&, double) { ++visits; });
  EXPECT_EQ(visits, 0);
}

TEST(HeightGrid, FindsPointsBeyondTheCellIndexClamp) {
  // At 1 cm cells, 3e7 m is beyond the +-2e9 cell indices: such points share the clamped edge
  // cell, far from its nominal centre, and the corridor search must still see them.
  const GroundFrame G(Eigen::Vector3d::UnitZ());
  const std::vector<Eigen::Vector3f> points{Eigen::Vector3f(3e7f, 0.0f, 1.0f),
                                            Eigen::Vector3f(0.0f, 0.0f, 0.5f)};
  const HeightGrid grid(G, points, 0.01);
  const Eigen::Vector2d far = G.Ground(points[0].cast<double>());
  EXPECT_EQ(grid.MaxAlong(far - Eigen::Vector2d(1, 0), far + Eigen::Vector2d(1, 0), 0.1), 1.0);
  EXPECT_EQ(grid.HighestIn(far, 0.5, -10.0, 10.0), std::optional<std::size_t>(0));
  EXPECT_EQ(grid.MaxAlong({-1, 0}, {1, 0}, 0.1), 0.5);
}

TEST(HeightGrid, RejectsBadArgumentsNamingThem) {
  const GroundFrame G(Eigen::Vector3d::UnitZ());
  EXPECT_THROW(HeightGrid(G, {}, 0.0), std::invalid_argument);
  const std::vector<Eigen::Vector3f> points{Eigen::Vector3f(0.0f, 0.0f, 0.0f)};
  const HeightGrid grid(G, points, 0.02);
  const auto message = [](const std::function<void()>& call) {
    return test::ThrownMessage<std::invalid_argument>(call);
  };
  EXPECT_NE(message([&] {
              grid.MaxAlong({0, 0}, {1, 0}, -0.1);
            }).find("half_width_m"),
            std::string::npos);
  EXPECT_NE(message([&] {
              grid.HighestIn({0, 0}, -1.0, 0.0, 1.0);
            }).find("radius_m"),
            std::string::npos);
  EXPECT_NE(message([&] {
              grid.HighestIn({0, 0}, 0.1, std::nan(""), 1.0);
            }).find("height window"),
            std::string::npos);
  EXPECT_NE(message([&] {
              grid.NearestIn({0, 0}, std::nan(""), 0.0, 1.0);
            }).find("radius_m"),
            std::string::npos);
  EXPECT_NE(message([&] {
              grid.NearestIn({0, 0}, 0.1, 0.0, std::nan(""));
            }).find("height window"),
            std::string::npos);
}

}  // namespace
}  // namespace foothold::internal
