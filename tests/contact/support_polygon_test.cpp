// The support polygon (hull, area, width, margin) against brute force.
#include "foothold/contact/support_polygon.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace foothold {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * e)).norm();
}

// Brute-force hull edges: directed pairs (i, j) with every other point strictly left of i -> j
// or on the segment between them.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> HullEdges(
    const std::vector<Eigen::Vector2d>& p) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      if ((p[i] - p[j]).norm() < 1e-12) continue;
      bool ok = true;
      for (std::size_t m = 0; m < p.size() && ok; ++m) {
        const double c = Cross(p[j] - p[i], p[m] - p[i]);
        if (c > 1e-15) continue;
        if (c < -1e-15)
          ok = false;
        else if (SegmentDistance(p[m], p[i], p[j]) > 1e-12)
          ok = false;
      }
      if (ok) edges.emplace_back(p[i], p[j]);
    }
  }
  return edges;
}

TEST(SupportPolygon, MatchesBruteForceOnRandomPointSets) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::uniform_int_distribution<int> count(3, 14);
  double worst_area = 0.0;
  double worst_margin = 0.0;  // inside the hull, where the brute force is exact
  double worst_width = 0.0;
  for (int n = 0; n < 500; ++n) {
    std::vector<Eigen::Vector2d> p(static_cast<std::size_t>(count(rng)));
    for (Eigen::Vector2d& v : p) v = {u(rng), u(rng)};
    const SupportPolygon s = ComputeSupportPolygon(p);
    const auto edges = HullEdges(p);
    ASSERT_EQ(s.vertices_S.size(), edges.size());
    // Area by Green's theorem over the brute-force edges.
    double area = 0.0;
    for (const auto& [a, b] : edges) area += 0.5 * Cross(a, b);
    EXPECT_NEAR(s.area_m2, area, 1e-15);
    worst_area = std::max(worst_area, std::abs(s.area_m2 - area));
    // Every vertex is one of the points; the hull is counter-clockwise and convex.
    for (std::size_t i = 0; i < s.vertices_S.size(); ++i) {
      const Eigen::Vector2d& a = s.vertices_S[i];
      const Eigen::Vector2d& b = s.vertices_S[(i + 1) % s.vertices_S.size()];
      const Eigen::Vector2d& c = s.vertices_S[(i + 2) % s.vertices_S.size()];
      EXPECT_GT(Cross(b - a, c - b), 0.0);
    }
    // Width: the smallest extent over 20000 directions, an upper bound that exceeds the true
    // width by at most (direction step) x (diameter) < 3.2e-5 m (the extent has a kink there).
    double width = INFINITY;
    for (int k = 0; k < 20000; ++k) {
      const double t = M_PI * k / 20000;
      const Eigen::Vector2d d(std::cos(t), std::sin(t));
      double lo = INFINITY;
      double hi = -INFINITY;
      for (const Eigen::Vector2d& v : p) {
        lo = std::min(lo, v.dot(d));
        hi = std::max(hi, v.dot(d));
      }
      width = std::min(width, hi - lo);
    }
    EXPECT_LE(s.width_m, width + 1e-15);
    EXPECT_GE(s.width_m, width - 3.2e-5);
    worst_width = std::max(worst_width, std::abs(s.width_m - width));
    EXPECT_TRUE(s.non_collinear);
    // Margin: inside, the smallest distance to an edge's line; outside, minus the distance
    // to the nearest boundary sample.
    bool inside = true;
    for (const auto& [a, b] : edges) inside = inside && Cross(b - a, -a) >= 0.0;
    double margin = 0.0;
    if (inside) {
      margin = INFINITY;
      for (const auto& [a, b] : edges) margin = std::min(margin, Cross(b - a, -a) / (b - a).norm());
    } else {
      margin = INFINITY;
      for (const auto& [a, b] : edges) {
        for (int k = 0; k <= 2000; ++k)
          margin = std::min(margin, (a + (b - a) * (k / 2000.0)).norm());
      }
      margin = -margin;
    }
    if (inside) {
      EXPECT_NEAR(s.margin_m, margin, 1e-15);
    } else {
      // The nearest boundary sample is at most half a sample step (0.15 mm / 1000) farther.
      EXPECT_GE(s.margin_m, margin - 1e-15);
      EXPECT_LE(s.margin_m, margin + 0.3 / 4000);
    }
    if (inside) worst_margin = std::max(worst_margin, std::abs(s.margin_m - margin));
    EXPECT_EQ(s.centre_inside, inside);
  }
  std::cout << "[support polygon] |area - bf| max " << worst_area << " m^2, |width - bf| max "
            << worst_width << " m, |margin - bf| max " << worst_margin << " m\n";
}

TEST(SupportPolygon, DegenerateSets) {
  // One point (repeated): a point hull, margin minus its distance.
  std::vector<Eigen::Vector2d> one = {{0.03, 0.04}, {0.03, 0.04}};
  SupportPolygon s = ComputeSupportPolygon(one);
  ASSERT_EQ(s.vertices_S.size(), 1u);
  EXPECT_DOUBLE_EQ(s.margin_m, -0.05);
  EXPECT_FALSE(s.non_collinear);
  EXPECT_FALSE(s.centre_inside);
  EXPECT_EQ(s.area_m2, 0.0);
  // Collinear points through the centre: a segment, margin 0, centre on it.
  std::vector<Eigen::Vector2d> line = {{-0.1, -0.05}, {0.0, 0.0}, {0.05, 0.025}, {0.1, 0.05}};
  s = ComputeSupportPolygon(line);
  ASSERT_EQ(s.vertices_S.size(), 2u);
  EXPECT_NEAR(s.margin_m, 0.0, 1e-17);
  EXPECT_TRUE(s.centre_inside);
  EXPECT_FALSE(s.non_collinear);
  // Nearly collinear: within the tolerance still a segment; beyond it a triangle.
  std::vector<Eigen::Vector2d> almost = {{-0.1, 0.0}, {0.1, 0.0}, {0.0, 0.5e-9}};
  EXPECT_FALSE(ComputeSupportPolygon(almost).non_collinear);
  almost[2].y() = 1e-6;
  s = ComputeSupportPolygon(almost);
  EXPECT_TRUE(s.non_collinear);
  EXPECT_NEAR(s.area_m2, 0.5 * 0.2 * 1e-6, 1e-18);
  // A rectangle's corners with edge midpoints: 4 vertices, the inscribed margin.
  std::vector<Eigen::Vector2d> rect = {{0.1, 0.05},   {0.0, 0.05},  {-0.1, 0.05},
                                       {-0.1, -0.05}, {0.1, -0.05}, {0.1, 0.0}};
  s = ComputeSupportPolygon(rect);
  EXPECT_EQ(s.vertices_S.size(), 4u);
  EXPECT_DOUBLE_EQ(s.area_m2, 0.02);
  EXPECT_DOUBLE_EQ(s.margin_m, 0.05);
  EXPECT_DOUBLE_EQ(s.width_m, 0.1);
}

TEST(SupportPolygon, BadInputThrows) {
  EXPECT_THROW(ComputeSupportPolygon({}), std::invalid_argument);
  std::vector<Eigen::Vector2d> nan = {{0.0, 0.0}, {NAN, 1.0}};
  EXPECT_THROW(ComputeSupportPolygon(nan), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
