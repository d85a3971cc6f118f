#include "fitting/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "fitting/inscribed_quad.h"

namespace foothold {
namespace {

using internal::ConvexHull;
using internal::MaxAreaInscribedQuad;
using internal::Orientation;
using internal::PolygonArea;

std::vector<Eigen::Vector2d> RandomPoints(int n, std::mt19937_64& rng, bool on_grid) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> g(-4, 4);
  std::vector<Eigen::Vector2d> p(static_cast<std::size_t>(n));
  for (Eigen::Vector2d& v : p)
    v = on_grid ? Eigen::Vector2d(g(rng), g(rng)) : Eigen::Vector2d(u(rng), u(rng));
  return p;
}

TEST(ConvexHull, ContainsEveryPointAndIsStrictlyConvex) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 500; ++trial) {
    const bool grid = trial % 2 == 0;  // grids: many collinear and repeated points
    const std::vector<Eigen::Vector2d> p = RandomPoints(3 + trial % 60, rng, grid);
    const std::vector<Eigen::Vector2d> h = ConvexHull(p);
    if (h.size() < 3) continue;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const Eigen::Vector2d& a = h[i];
      const Eigen::Vector2d& b = h[(i + 1) % h.size()];
      EXPECT_GT(Orientation(a, b, h[(i + 2) % h.size()]), 0.0);  // strictly convex, ccw
      for (const Eigen::Vector2d& q : p) EXPECT_GE(Orientation(a, b, q), -1e-12);
      EXPECT_NE(std::find(p.begin(), p.end(), a), p.end());  // vertices are input points
    }
    EXPECT_GT(PolygonArea(h), 0.0);
  }
}

TEST(ConvexHull, DegenerateInputs) {
  EXPECT_TRUE(ConvexHull({}).empty());
  const std::vector<Eigen::Vector2d> same = {{1, 2}, {1, 2}, {1, 2}};
  EXPECT_EQ(ConvexHull(same).size(), 1u);
  const std::vector<Eigen::Vector2d> line = {{0, 0}, {1, 1}, {2, 2}, {0.5, 0.5}};
  const std::vector<Eigen::Vector2d> ends = ConvexHull(line);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0], Eigen::Vector2d(0, 0));
  EXPECT_EQ(ends[1], Eigen::Vector2d(2, 2));
  const std::vector<Eigen::Vector2d> bad = {{0, 0}, {NAN, 1}, {2, 2}};
  EXPECT_THROW(ConvexHull(bad), std::invalid_argument);
}

TEST(PolygonArea, SignFollowsOrientation) {
  const std::vector<Eigen::Vector2d> ccw = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_DOUBLE_EQ(PolygonArea(ccw), 2.0);
  const std::vector<Eigen::Vector2d> cw(ccw.rbegin(), ccw.rend());
  EXPECT_DOUBLE_EQ(PolygonArea(cw), -2.0);
}

double BruteForceMaxQuad(const std::vector<Eigen::Vector2d>& h) {
  double best = 0.0;
  const std::size_t n = h.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c)
        for (std::size_t d = c + 1; d < n; ++d) {
          const std::vector<Eigen::Vector2d> q = {h[a], h[b], h[c], h[d]};
          best = std::max(best, PolygonArea(q));
        }
  return best;
}

TEST(MaxAreaInscribedQuad, MatchesBruteForceOnRandomConvexPolygons) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> angle(0.0, 2 * M_PI);
  std::uniform_real_distribution<double> u(0.2, 1.0);
  int tested = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<Eigen::Vector2d> p;
    const int n = 4 + trial % 14;
    if (trial % 3 == 0) {  // points on a stretched circle: all of them on the hull
      const double ax = u(rng), ay = u(rng);
      for (int i = 0; i < n; ++i) {
        const double t = angle(rng);
        p.emplace_back(ax * std::cos(t), ay * std::sin(t));
      }
    } else {
      p = RandomPoints(n + 10, rng, false);
    }
    const std::vector<Eigen::Vector2d> h = ConvexHull(p);
    if (h.size() < 4) continue;
    const std::array<Eigen::Vector2d, 4> q = MaxAreaInscribedQuad(h);
    const std::vector<Eigen::Vector2d> qv(q.begin(), q.end());
    const double area = PolygonArea(qv);
    EXPECT_NEAR(area, BruteForceMaxQuad(h), 1e-12) << "hull size " << h.size();
    for (int i = 0; i < 4; ++i) EXPECT_GT(Orientation(q[i], q[(i + 1) % 4], q[(i + 2) % 4]), 0.0);
    ++tested;
  }
  EXPECT_GT(tested, 300);
}

TEST(MaxAreaInscribedQuad, NeedsFourVertices) {
  const std::vector<Eigen::Vector2d> triangle = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_THROW(MaxAreaInscribedQuad(triangle), std::invalid_argument);
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::array<Eigen::Vector2d, 4> q = MaxAreaInscribedQuad(square);
  const std::vector<Eigen::Vector2d> qv(q.begin(), q.end());
  EXPECT_DOUBLE_EQ(PolygonArea(qv), 1.0);
}

}  // namespace
}  // namespace foothold
