#include "foothold/fitting/coverage.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "fitting/cell_overlap.h"
#include "support/random_patch.h"
#include "support/thrown_message.h"

namespace foothold {
namespace {

using internal::CellOverlapArea;

using test::RandomPoseInBox;

Boundary RandomBoundary(BoundaryType type, std::mt19937_64& rng) {
  return test::RandomBoundaryIn(type, {0.05, 0.3, 0.4, 1.2}, rng);
}

constexpr auto& kTypes = test::kAllBoundaryTypes;

// Uniform points over the boundary, kept only where `keep` holds; heights on the patch surface.
template <typename Keep>
std::vector<Eigen::Vector3d> UniformPoints(const Patch& patch, int n, std::mt19937_64& rng,
                                           Keep keep) {
  const auto [lo, hi] = patch.boundary().BoundingBox();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> p;
  while (static_cast<int>(p.size()) < n) {
    const Eigen::Vector2d v = lo + (hi - lo).cwiseProduct(Eigen::Vector2d(u(rng), u(rng)));
    if (patch.boundary().Contains(v) && keep(v)) p.push_back(patch.SurfacePointWorld(v));
  }
  return p;
}

// The area of the disc of radius r around b inside the cell [lo, hi], by the midpoint rule over
// x (independent of the closed form the coverage uses; 20000 strips, deterministic).
double DiscCellArea(const Eigen::Vector2d& b, double r, const Eigen::Vector2d& lo,
                    const Eigen::Vector2d& hi) {
  const int strips = 20000;
  const double h = (hi.x() - lo.x()) / strips;
  double area = 0.0;
  for (int k = 0; k < strips; ++k) {
    const double dx = lo.x() + (k + 0.5) * h - b.x();
    if (std::abs(dx) >= r) continue;
    const double s = std::sqrt(r * r - dx * dx);
    area += h * std::max(0.0, std::min(hi.y(), b.y() + s) - std::max(lo.y(), b.y() - s));
  }
  return area;
}

// The test written out literally: every cell of the box enlarged to hold all points.
// With a ball (its centre's local xy and radius), an empty bad cell wholly beyond its reach is
// left out (rule 7), and a cell the disc's edge crosses expects points over the smaller of its
// parts within the boundary and within the disc (rule 8).
std::pair<int, int> ReferenceCounts(const Patch& patch, const std::vector<Eigen::Vector3d>& p_W,
                                    double w, double t_in_factor, double t_out_factor,
                                    const Eigen::Vector2d& ball_L = Eigen::Vector2d::Zero(),
                                    double ball_r = std::numeric_limits<double>::infinity()) {
  auto [lo, hi] = patch.boundary().BoundingBox();
  std::vector<Eigen::Vector2d> u;
  for (const Eigen::Vector3d& p : p_W) {
    u.push_back(patch.pose().ToLocal(p).head<2>());
    lo = lo.cwiseMin(u.back());
    hi = hi.cwiseMax(u.back());
  }
  const double ne = p_W.size() * w * w / patch.boundary().Area();
  std::map<std::pair<long, long>, std::pair<int, int>> counts;  // cell -> (inside, outside)
  for (const Eigen::Vector2d& v : u) {
    auto& c = counts[{std::lround(std::floor(v.x() / w)), std::lround(std::floor(v.y() / w))}];
    (patch.boundary().Contains(v) ? c.first : c.second) += 1;
  }
  int usable = 0;  // n_c - e_o
  int good = 0;    // n_g - e_o
  for (long i = std::lround(std::floor(lo.x() / w)); i <= std::lround(std::floor(hi.x() / w));
       ++i) {
    for (long j = std::lround(std::floor(lo.y() / w)); j <= std::lround(std::floor(hi.y() / w));
         ++j) {
      const Eigen::Vector2d c0(i * w, j * w);
      const double overlap = CellOverlapArea(patch.boundary(), c0, c0 + Eigen::Vector2d(w, w));
      const auto it = counts.find({i, j});
      const int ic = it == counts.end() ? 0 : it->second.first;
      const int oc = it == counts.end() ? 0 : it->second.second;
      if (overlap <= 0.0 && ic == 0 && oc == 0) continue;  // e_o
      const double ai = std::min(overlap / (w * w), 1.0);
      const Eigen::Vector2d c1 = c0 + Eigen::Vector2d(w, w);
      // The nearest point of the cell to the centre, found by clamping, and the farthest corner.
      const Eigen::Vector2d nearest = ball_L.cwiseMax(c0).cwiseMin(c1);
      const bool beyond = std::isfinite(ball_r) && (nearest - ball_L).norm() > ball_r;
      double reach = ai;
      double farthest = 0.0;
      for (const double x : {c0.x(), c1.x()}) {
        for (const double y : {c0.y(), c1.y()}) {
          farthest = std::max(farthest, (Eigen::Vector2d(x, y) - ball_L).norm());
        }
      }
      if (std::isfinite(ball_r) && !beyond && farthest > ball_r && ball_r > 0.0) {
        const double disc = DiscCellArea(ball_L, ball_r, c0, c1);
        if (disc > 0.0) reach = std::min(std::min(overlap, disc) / (w * w), 1.0);
      }
      const bool is_good = ic >= std::lround(reach * t_in_factor * ne) &&
                           oc <= std::lround((1 - ai) * t_out_factor * ne);
      if (beyond && !is_good && ic == 0 && oc == 0) continue;  // u
      ++usable;
      good += is_good;
    }
  }
  return {good, usable};
}

TEST(Coverage, EvenlyCoveredBoundariesScoreNearOne) {
  std::mt19937_64 rng(1);
  for (BoundaryType type : kTypes) {
    double sum = 0.0, worst = 1.0;
    const int trials = 40;
    for (int trial = 0; trial < trials; ++trial) {
      const Patch patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), RandomBoundary(type, rng),
                        RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones()));
      const double c = Coverage(
          patch, UniformPoints(patch, 1000, rng, [](const Eigen::Vector2d&) { return true; }));
      sum += c;
      worst = std::min(worst, c);
      EXPECT_GE(c, 0.85) << ToString(type);
    }
    std::printf("[ coverage ] %-9s full: mean %.3f, min %.3f\n",
                std::string(ToString(type)).c_str(), sum / trials, worst);
  }
}

TEST(Coverage, HalfEmptyBoundariesScoreNearHalf) {
  std::mt19937_64 rng(2);
  for (BoundaryType type : kTypes) {
    double sum = 0.0;
    const int trials = 40;
    for (int trial = 0; trial < trials; ++trial) {
      const Patch patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), RandomBoundary(type, rng),
                        RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones()));
      // Points on the half x > x_half, x_half splitting the area in two (by bisection).
      const auto [lo, hi] = patch.boundary().BoundingBox();
      double a = lo.x(), b = hi.x();
      for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (a + b);
        const double right = CellOverlapArea(patch.boundary(), Eigen::Vector2d(m, lo.y()), hi);
        (right > 0.5 * patch.boundary().Area() ? a : b) = m;
      }
      const double x_half = 0.5 * (a + b);
      const double c =
          Coverage(patch, UniformPoints(patch, 1000, rng,
                                        [&](const Eigen::Vector2d& v) { return v.x() > x_half; }));
      sum += c;
      EXPECT_NEAR(c, 0.5, 0.2) << ToString(type);
    }
    std::printf("[ coverage ] %-9s half empty: mean %.3f\n", std::string(ToString(type)).c_str(),
                sum / trials);
    // Cells across the split pass when a quarter of them is covered, so a slight upward bias.
    EXPECT_NEAR(sum / trials, 0.5, 0.1);
  }
}

TEST(Coverage, MatchesTheLiteralGridOverTheEnlargedBox) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> far(-1.0, 1.0);
  for (BoundaryType type : kTypes) {
    for (int trial = 0; trial < 15; ++trial) {
      const Patch patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), RandomBoundary(type, rng),
                        RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones()));
      std::vector<Eigen::Vector3d> p =
          UniformPoints(patch, 150 + 50 * trial, rng,
                        [&](const Eigen::Vector2d& v) { return v.y() < 0.02 * trial; });
      // Points off the boundary: nearby and far, in clumps (so that some far cells are bad).
      for (int i = 0; i < trial * 3; ++i) {
        const Eigen::Vector3d off(far(rng), far(rng), 0.0);
        for (int j = 0; j < 1 + i % 6; ++j)
          p.push_back(patch.pose().ToWorld(off + Eigen::Vector3d(1e-3 * j, 0, 0)));
      }
      CoverageOptions options;
      options.target_cells = 20 + 10 * trial;
      const CoverageResult r = ComputeCoverage(patch, p, options);
      const auto [good, usable] = ReferenceCounts(patch, p, r.cell_size_m, 0.5, 0.5);
      EXPECT_EQ(r.good_cells - r.empty_outside_cells, good) << ToString(type) << " trial " << trial;
      EXPECT_EQ(r.cells - r.empty_outside_cells, usable) << ToString(type) << " trial " << trial;
      EXPECT_DOUBLE_EQ(r.coverage, static_cast<double>(good) / usable);
    }
  }
}

TEST(Coverage, CellSizeAndExpectedCount) {
  const Patch patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), Boundary::Rectangle(0.2, 0.1),
                    Pose());
  std::mt19937_64 rng(4);
  const std::vector<Eigen::Vector3d> p =
      UniformPoints(patch, 400, rng, [](const Eigen::Vector2d&) { return true; });
  const CoverageResult automatic = ComputeCoverage(patch, p);
  EXPECT_NEAR(automatic.cell_size_m, std::sqrt(0.4 * 0.2 / 50), 1e-15);
  EXPECT_NEAR(automatic.expected_per_cell, 400 * (0.08 / 50) / 0.08, 1e-12);
  CoverageOptions fixed;
  fixed.cell_size_m = 0.05;  // divides the rectangle exactly: 8 x 4 full cells
  const CoverageResult r = ComputeCoverage(patch, p, fixed);
  // The grid also holds the empty cells that start on the box's top and right edges.
  EXPECT_EQ(r.cells - r.empty_outside_cells, 32);
  EXPECT_DOUBLE_EQ(r.cell_size_m, 0.05);
}

TEST(Coverage, CurvedPatchesUseTheLocalXyPlane) {
  std::mt19937_64 rng(5);
  const Patch sphere(SurfaceType::kSphere, Eigen::Vector2d(4, 4), Boundary::Circle(0.2),
                     RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones()));
  const std::vector<Eigen::Vector3d> p =
      UniformPoints(sphere, 800, rng, [](const Eigen::Vector2d&) { return true; });
  EXPECT_GT(Coverage(sphere, p), 0.85);
}

// A rectangle that bounds a disc of points (a cylinder patch on a ball's points) has four empty
// corners beyond the ball and a ring of cells the ball's edge cuts: holes and thin cells to the
// original test, the neighborhood's shape with the ball.
TEST(Coverage, CellsBeyondTheBallAreNotHolesButHolesWithinItAre) {
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 20; ++trial) {
    const double r = 0.1 + 0.005 * trial;
    const Patch patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), Boundary::Rectangle(r, r),
                      RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones()));
    const auto in_disc = [&](const Eigen::Vector2d& v) { return v.norm() <= r; };
    // The ball's centre 1 cm above the patch plane at the disc's centre.
    CoverageOptions ball;
    ball.ball_center_W = patch.pose().ToWorld(Eigen::Vector3d(0, 0, 0.01));
    ball.ball_radius_m = r;
    const std::vector<Eigen::Vector3d> disc = UniformPoints(patch, 400, rng, in_disc);
    const CoverageResult plain = ComputeCoverage(patch, disc);
    const CoverageResult with_ball = ComputeCoverage(patch, disc, ball);
    // About pi / 4 of the cells hold points without the ball (0.69-0.80 with the grid's phase).
    EXPECT_LT(plain.coverage, 0.82) << trial;
    EXPECT_EQ(plain.unreachable_cells, 0);
    // Rules 7 and 8 (the corners left out, the ring of cells at the disc's edge asked only for
    // their part within it): 0.92-1.00 here (rule 7 alone met the bound of 0.84 this test held).
    EXPECT_GE(with_ball.coverage, 0.9) << trial;
    EXPECT_GE(with_ball.coverage - plain.coverage, 0.08) << trial;
    EXPECT_GT(with_ball.unreachable_cells, 0);
    // A hole inside the ball's reach (a third of the disc) still counts.
    const std::vector<Eigen::Vector3d> holed = UniformPoints(
        patch, 400, rng, [&](const Eigen::Vector2d& v) { return in_disc(v) && v.x() < 0.3 * r; });
    EXPECT_LT(ComputeCoverage(patch, holed, ball).coverage, 0.75) << trial;
  }
}

TEST(Coverage, TheBallMatchesTheLiteralRuleAndNeverLowersTheCoverage) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::uniform_real_distribution<double> radius(0.05, 0.8);
  int raised = 0;
  for (BoundaryType type : kTypes) {
    for (int trial = 0; trial < 20; ++trial) {
      const Patch patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), RandomBoundary(type, rng),
                        RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones()));
      // The ball's centre over a point of the boundary (so that its points exist).
      const Eigen::Vector2d centre_L =
          patch.pose()
              .ToLocal(UniformPoints(patch, 1, rng, [](const Eigen::Vector2d&) { return true; })[0])
              .head<2>();
      const double r = radius(rng);
      // Points within the ball's reach of the centre, over part of the boundary.
      const std::vector<Eigen::Vector3d> p =
          UniformPoints(patch, 100 + 20 * trial, rng, [&](const Eigen::Vector2d& v) {
            return (v - centre_L).norm() <= r || (trial % 3 == 0 && v.y() < 0.0);
          });
      CoverageOptions options;
      options.target_cells = 20 + 5 * trial;
      const CoverageResult plain = ComputeCoverage(patch, p, options);
      options.ball_center_W =
          patch.pose().ToWorld(Eigen::Vector3d(centre_L.x(), centre_L.y(), u(rng)));
      options.ball_radius_m = r;
      const CoverageResult with_ball = ComputeCoverage(patch, p, options);
      const auto [good, usable] =
          ReferenceCounts(patch, p, with_ball.cell_size_m, 0.5, 0.5, centre_L, r);
      EXPECT_EQ(with_ball.good_cells - with_ball.empty_outside_cells, good)
          << ToString(type) << " trial " << trial;
      EXPECT_EQ(with_ball.cells - with_ball.empty_outside_cells - with_ball.unreachable_cells,
                usable)
          << ToString(type) << " trial " << trial;
      EXPECT_DOUBLE_EQ(with_ball.coverage, static_cast<double>(good) / usable);
      EXPECT_GE(with_ball.coverage, plain.coverage) << ToString(type) << " trial " << trial;
      raised += with_ball.coverage > plain.coverage;
    }
  }
  EXPECT_GT(raised, 20);  // the rule is exercised, not vacuous
}

TEST(Coverage, BadInputsThrow) {
  const Patch patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), Boundary::Circle(0.1), Pose());
  const std::vector<Eigen::Vector3d> one = {Eigen::Vector3d::Zero()};
  EXPECT_THROW(Coverage(patch, {}), std::invalid_argument);
  const std::vector<Eigen::Vector3d> nan = {Eigen::Vector3d(std::nan(""), 0, 0)};
  EXPECT_THROW(Coverage(patch, nan), std::invalid_argument);
  CoverageOptions o;
  o.cell_size_m = -1;
  EXPECT_THROW(Coverage(patch, one, o), std::invalid_argument);
  o = {};
  o.cell_size_m = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Coverage(patch, one, o), std::invalid_argument);
  o = {};
  o.target_cells = 0;
  EXPECT_THROW(Coverage(patch, one, o), std::invalid_argument);
  o = {};
  o.inside_threshold = -0.1;
  EXPECT_THROW(Coverage(patch, one, o), std::invalid_argument);
  o = {};
  o.outside_threshold = std::nan("");
  EXPECT_THROW(Coverage(patch, one, o), std::invalid_argument);
  o = {};
  o.cell_size_m = 1e-6;  // 4e10 cells
  EXPECT_THROW(Coverage(patch, one, o), std::invalid_argument);
  o = {};
  o.ball_center_W = Eigen::Vector3d(0, std::nan(""), 0);
  EXPECT_NE(test::ThrownMessage<std::invalid_argument>([&] {
              Coverage(patch, one, o);
            }).find("ball_center_W"),
            std::string::npos);
  o.ball_center_W = Eigen::Vector3d::Zero();
  for (const double bad : {-0.1, std::nan("")}) {
    o.ball_radius_m = bad;
    EXPECT_NE(test::ThrownMessage<std::invalid_argument>([&] {
                Coverage(patch, one, o);
              }).find("ball_radius_m"),
              std::string::npos)
        << bad;
  }
  o.ball_radius_m = std::numeric_limits<double>::infinity();  // no ball
  EXPECT_NO_THROW(Coverage(patch, one, o));
}

}  // namespace
}  // namespace foothold
