#include "fitting/cell_overlap.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "fitting/convex_hull.h"
#include "support/random_patch.h"

namespace foothold {
namespace {

using internal::CellOverlapArea;
using internal::ClipConvexPolygon;
using internal::DiskRectangleArea;
using internal::PolygonArea;

Boundary RandomBoundary(BoundaryType type, std::mt19937_64& rng) {
  return test::RandomBoundaryIn(type, {0.05, 0.4, 0.2, 1.35}, rng);
}

constexpr auto& kTypes = test::kAllBoundaryTypes;

TEST(DiskRectangleArea, ClosedFormCases) {
  EXPECT_NEAR(DiskRectangleArea(-2, 2, -2, 2), M_PI, 1e-15);
  EXPECT_NEAR(DiskRectangleArea(-1, 1, -1, 1), M_PI, 1e-15);
  EXPECT_NEAR(DiskRectangleArea(0, 5, -5, 5), M_PI / 2, 1e-15);
  EXPECT_NEAR(DiskRectangleArea(0, 1, 0, 1), M_PI / 4, 1e-15);
  EXPECT_NEAR(DiskRectangleArea(-0.5, 0.5, -0.5, 0.5), 1.0, 1e-15);  // inside the disk
  // Circular segment beyond x = h: acos(h) - h sqrt(1 - h^2).
  const double h = 0.3;
  EXPECT_NEAR(DiskRectangleArea(h, 3, -3, 3), std::acos(h) - h * std::sqrt(1 - h * h), 1e-15);
  EXPECT_EQ(DiskRectangleArea(1.0, 2.0, -1, 1), 0.0);
  EXPECT_EQ(DiskRectangleArea(0.8, 1.0, 0.8, 1.0), 0.0);  // the corner lies outside
  EXPECT_EQ(DiskRectangleArea(0.2, 0.2, -1, 1), 0.0);     // zero width
}

TEST(DiskRectangleArea, MatchesMonteCarlo) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    double x0 = u(rng), x1 = u(rng), y0 = u(rng), y1 = u(rng);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    const int n = 40000;
    int hits = 0;
    for (int s = 0; s < n; ++s) {
      const double x = x0 + (x1 - x0) * unit(rng);
      const double y = y0 + (y1 - y0) * unit(rng);
      hits += x * x + y * y <= 1.0;
    }
    const double box = (x1 - x0) * (y1 - y0);
    const double f = static_cast<double>(hits) / n;
    const double sigma = box * std::sqrt(std::max(f * (1 - f), 1.0 / n) / n);
    EXPECT_NEAR(DiskRectangleArea(x0, x1, y0, y1), f * box, 5 * sigma + 1e-12)
        << x0 << " " << x1 << " " << y0 << " " << y1;
  }
}

TEST(CellOverlapArea, MatchesMonteCarloForEveryBoundary) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (BoundaryType type : kTypes) {
    for (int trial = 0; trial < 30; ++trial) {
      const Boundary b = RandomBoundary(type, rng);
      const auto [lo_b, hi_b] = b.BoundingBox();
      const Eigen::Vector2d span = hi_b - lo_b;
      const double w = (0.1 + 0.5 * unit(rng)) * span.minCoeff();
      const Eigen::Vector2d lo =
          lo_b - 0.1 * span + Eigen::Vector2d(unit(rng), unit(rng)).cwiseProduct(1.2 * span);
      const Eigen::Vector2d hi = lo + Eigen::Vector2d(w, w);
      const int n = 30000;
      int hits = 0;
      for (int s = 0; s < n; ++s) {
        hits += b.Contains(lo + Eigen::Vector2d(unit(rng), unit(rng)) * w);
      }
      const double f = static_cast<double>(hits) / n;
      const double sigma = w * w * std::sqrt(std::max(f * (1 - f), 1.0 / n) / n);
      EXPECT_NEAR(CellOverlapArea(b, lo, hi), f * w * w, 5 * sigma + 1e-15)
          << ToString(type) << " trial " << trial;
    }
  }
}

TEST(CellOverlapArea, ATilingSumsToTheBoundaryAreaExactly) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (BoundaryType type : kTypes) {
    for (int trial = 0; trial < 20; ++trial) {
      const Boundary b = RandomBoundary(type, rng);
      const auto [lo_b, hi_b] = b.BoundingBox();
      const double w = (0.03 + 0.3 * unit(rng)) * (hi_b - lo_b).maxCoeff();
      double sum = 0.0;
      double full = 0.0;
      for (double x = std::floor(lo_b.x() / w) * w; x < hi_b.x(); x += w) {
        for (double y = std::floor(lo_b.y() / w) * w; y < hi_b.y(); y += w) {
          const double a = CellOverlapArea(b, Eigen::Vector2d(x, y), Eigen::Vector2d(x + w, y + w));
          EXPECT_GE(a, 0.0);
          EXPECT_LE(a, w * w * (1 + 1e-12));
          sum += a;
          full += a >= w * w * (1 - 1e-12);
        }
      }
      EXPECT_NEAR(sum, b.Area(), 1e-12 * b.Area()) << ToString(type);
    }
  }
}

TEST(CellOverlapArea, CellsInsideAndOutside) {
  const Boundary quad = Boundary::Quad(0.3, 0.2, 0.25, 0.35, 0.6);
  EXPECT_NEAR(CellOverlapArea(quad, Eigen::Vector2d(-0.01, -0.01), Eigen::Vector2d(0.01, 0.01)),
              4e-4, 1e-18);
  EXPECT_EQ(CellOverlapArea(quad, Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2)), 0.0);
  const Boundary ellipse = Boundary::Ellipse(0.3, 0.1);
  EXPECT_NEAR(CellOverlapArea(ellipse, Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)), M_PI * 0.03,
              1e-15);
  EXPECT_EQ(CellOverlapArea(ellipse, Eigen::Vector2d(0.29, 0.09), Eigen::Vector2d(0.4, 0.2)), 0.0);
}

TEST(CellOverlapArea, BadCellsThrow) {
  const Boundary c = Boundary::Circle(1.0);
  EXPECT_THROW(CellOverlapArea(c, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)),
               std::invalid_argument);
  EXPECT_THROW(CellOverlapArea(c, Eigen::Vector2d(NAN, 0), Eigen::Vector2d(0, 1)),
               std::invalid_argument);
}

TEST(ClipConvexPolygon, IntersectionOfTwoSquaresAndDisjoint) {
  const std::vector<Eigen::Vector2d> a = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const std::vector<Eigen::Vector2d> b = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  EXPECT_NEAR(PolygonArea(ClipConvexPolygon(a, b)), 1.0, 1e-15);
  const std::vector<Eigen::Vector2d> c = {{5, 5}, {6, 5}, {6, 6}};
  EXPECT_EQ(PolygonArea(ClipConvexPolygon(a, c)), 0.0);
}

}  // namespace
}  // namespace foothold
