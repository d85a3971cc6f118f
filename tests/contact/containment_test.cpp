// RectangleContained and DiskContained against brute force.
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "contact/random_cases.h"
#include "foothold/contact/yaw_intervals.h"

namespace foothold {
namespace {

using testing::kAllBoundaryTypes;
using testing::RandomBoundary;
using testing::RandomPointInside;
using testing::RandomPointNear;
using testing::Uniform;

Eigen::Vector2d FootPoint(double hx, double hy, double yaw, const Eigen::Vector2d& o, double u,
                          double v) {
  return o + Eigen::Rotation2Dd(yaw).toRotationMatrix() * Eigen::Vector2d(u * hx, v * hy);
}

class RandomContainment : public ::testing::TestWithParam<BoundaryType> {};

TEST_P(RandomContainment, RectangleContainedIsTheCornerTest) {
  std::mt19937 rng(11 + static_cast<unsigned>(GetParam()));
  int inside = 0;
  for (int n = 0; n < 4000; ++n) {
    const Boundary b = RandomBoundary(rng, GetParam());
    const double r = b.CircumscribedRadius();
    const double hx = Uniform(rng, 0.01, 0.4) * r, hy = Uniform(rng, 0.01, 0.4) * r;
    const double yaw = Uniform(rng, -10.0, 10.0);
    const Eigen::Vector2d o = RandomPointNear(rng, b, 0.8);
    const double tol = n % 3 == 0 ? 0.0 : Uniform(rng, -0.05, 0.05) * (b.IsPolygon() ? r : 1.0);
    bool corners_in = true;
    for (const double u : {-1.0, 1.0}) {
      for (const double v : {-1.0, 1.0}) {
        corners_in = corners_in && b.Implicit(FootPoint(hx, hy, yaw, o, u, v)) <= tol;
      }
    }
    const bool got = RectangleContained(b, hx, hy, yaw, o, tol);
    EXPECT_EQ(got, corners_in) << n;
    inside += got;
    // Corners suffice (the boundary is convex): the whole footprint, edges and inside, is in.
    if (got) {
      for (int k = 0; k < 50; ++k) {
        const double u = Uniform(rng, -1.0, 1.0), v = k % 2 ? Uniform(rng, -1.0, 1.0) : 1.0;
        const Eigen::Vector2d p = FootPoint(hx, hy, yaw, o, k % 4 < 2 ? u : v, k % 4 < 2 ? v : u);
        EXPECT_LE(b.Implicit(p), tol + 1e-12) << n;
      }
    }
  }
  EXPECT_GT(inside, 200);
  EXPECT_LT(inside, 3800);
}

// Distance from an inside point to the boundary, by brute force: point-to-segment distances
// for polygons; for conics, the closest of 4000 perimeter samples refined by golden section on
// the parametric angle.
double BruteClearance(const Boundary& b, const Eigen::Vector2d& p) {
  if (b.IsPolygon()) {
    const std::vector<Eigen::Vector2d> v = b.Vertices();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Eigen::Vector2d a = v[i], e = v[(i + 1) % v.size()] - v[i];
      const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * e - p).norm());
    }
    return best;
  }
  const double ax = b.parameters()[0];
  const double ay = b.type() == BoundaryType::kCircle ? ax : b.parameters()[1];
  const auto dist = [&](double t) {
    return std::hypot(ax * std::cos(t) - p.x(), ay * std::sin(t) - p.y());
  };
  constexpr int kN = 4000;
  int best_k = 0;
  for (int k = 1; k < kN; ++k) {
    if (dist(2 * M_PI * k / kN) < dist(2 * M_PI * best_k / kN)) best_k = k;
  }
  double lo = 2 * M_PI * (best_k - 1) / kN, hi = 2 * M_PI * (best_k + 1) / kN;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    (dist(m1) < dist(m2) ? hi : lo) = dist(m1) < dist(m2) ? m2 : m1;
  }
  return dist(0.5 * (lo + hi));
}

TEST_P(RandomContainment, DiskContainedMatchesBruteForceClearance) {
  std::mt19937 rng(21 + static_cast<unsigned>(GetParam()));
  double worst = 0.0;  // Largest relative gap between the decision and the brute clearance.
  int inside = 0;
  for (int n = 0; n < 1000; ++n) {
    const Boundary b = RandomBoundary(rng, GetParam());
    const Eigen::Vector2d o = n % 10 == 0 ? Eigen::Vector2d::Zero() : RandomPointInside(rng, b);
    const double clearance = BruteClearance(b, o);
    ASSERT_GT(clearance, 0.0);
    // Just inside and just outside the exact clearance.
    EXPECT_TRUE(DiskContained(b, clearance * (1.0 - 1e-9), o)) << n << " " << clearance;
    EXPECT_FALSE(DiskContained(b, clearance * (1.0 + 1e-9), o)) << n << " " << clearance;
    // Bisect the decision's threshold and compare.
    double lo = 0.0, hi = 2.0 * b.CircumscribedRadius();
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (DiskContained(b, mid, o) ? lo : hi) = mid;
    }
    worst = std::max(worst, std::abs(lo - clearance) / clearance);
    // A random radius, checked against 8000 points of the disk's rim.
    const double radius = Uniform(rng, 0.2, 1.5) * clearance;
    bool rim_in = true;
    for (int k = 0; k < 8000 && rim_in; ++k) {
      const double t = 2 * M_PI * k / 8000;
      rim_in = b.Implicit(o + radius * Eigen::Vector2d(std::cos(t), std::sin(t))) <= 0.0;
    }
    if (std::abs(radius - clearance) > 1e-5 * clearance) {
      EXPECT_EQ(DiskContained(b, radius, o), rim_in) << n;
    }
    inside += rim_in;
  }
  std::cout << ToString(GetParam()) << ": largest relative error of the disk threshold " << worst
            << "\n";
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(inside, 200);
  EXPECT_LT(inside, 800);
}

TEST_P(RandomContainment, DiskContainedAboutTheOriginIsTheAppendixRule) {
  // Paper App. I: a round foot fits at the patch origin iff its radius <= the distance from
  // the origin to the nearest boundary point (circle r, ellipse and rectangle min(dx, dy), quad
  // the nearest edge line).
  std::mt19937 rng(31 + static_cast<unsigned>(GetParam()));
  for (int n = 0; n < 500; ++n) {
    const Boundary b = RandomBoundary(rng, GetParam());
    const double inscribed = BruteClearance(b, Eigen::Vector2d::Zero());
    if (GetParam() != BoundaryType::kQuad) {
      const auto d = b.parameters();
      EXPECT_NEAR(inscribed, *std::min_element(d.begin(), d.end()), 1e-12);
      EXPECT_TRUE(DiskContained(b, *std::min_element(d.begin(), d.end()), {0, 0}));
    }
    EXPECT_TRUE(DiskContained(b, inscribed * (1 - 1e-12), {0, 0}));
    EXPECT_FALSE(DiskContained(b, inscribed * (1 + 1e-12), {0, 0}));
  }
}

INSTANTIATE_TEST_SUITE_P(AllBoundaries, RandomContainment, ::testing::ValuesIn(kAllBoundaryTypes),
                         [](const auto& info) { return std::string(ToString(info.param)); });

TEST(DiskContained, OffsetsOutsideOrOnTheBoundary) {
  for (BoundaryType type : kAllBoundaryTypes) {
    std::mt19937 rng(4);
    const Boundary b = RandomBoundary(rng, type);
    const double r = b.CircumscribedRadius();
    EXPECT_FALSE(DiskContained(b, 1e-9, {2 * r, 0})) << ToString(type);
    EXPECT_FALSE(DiskContained(b, 1e-9, {0, -2 * r})) << ToString(type);
    EXPECT_FALSE(DiskContained(b, 3 * r, {0, 0})) << ToString(type);
    EXPECT_TRUE(DiskContained(b, 1e-300, {0, 0})) << ToString(type);
  }
  // On the major axis of an ellipse, both sides of the evolute's cusp (x = (a^2 - b^2) / a).
  const Boundary e = Boundary::Ellipse(1.0, 0.5);
  const double cusp = 0.75;
  for (double x : {0.0, 0.3, cusp - 1e-9, cusp, cusp + 1e-9, 0.9}) {
    const double want = BruteClearance(e, {x, 0});
    EXPECT_TRUE(DiskContained(e, want * (1 - 1e-12), {x, 0})) << x;
    EXPECT_FALSE(DiskContained(e, want * (1 + 1e-12), {x, 0})) << x;
    EXPECT_TRUE(DiskContained(e, want * (1 - 1e-12), {x, 1e-200})) << x;
    EXPECT_TRUE(DiskContained(e, want * (1 - 1e-9), {x, 1e-12})) << x;
  }
}

TEST(Containment, RejectsBadInput) {
  const Boundary b = Boundary::Rectangle(1.0, 0.5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {0.0, -1.0, nan, inf}) {
    EXPECT_THROW(RectangleContained(b, bad, 0.1, 0.0, {0, 0}), std::invalid_argument);
    EXPECT_THROW(RectangleContained(b, 0.1, bad, 0.0, {0, 0}), std::invalid_argument);
    EXPECT_THROW(DiskContained(b, bad, {0, 0}), std::invalid_argument);
  }
  for (double bad : {nan, inf, -inf}) {
    EXPECT_THROW(RectangleContained(b, 0.1, 0.1, bad, {0, 0}), std::invalid_argument);
    EXPECT_THROW(RectangleContained(b, 0.1, 0.1, 0.0, {bad, 0}), std::invalid_argument);
    EXPECT_THROW(RectangleContained(b, 0.1, 0.1, 0.0, {0, bad}), std::invalid_argument);
    EXPECT_THROW(RectangleContained(b, 0.1, 0.1, 0.0, {0, 0}, bad), std::invalid_argument);
    EXPECT_THROW(DiskContained(b, 0.1, {bad, 0}), std::invalid_argument);
    EXPECT_THROW(DiskContained(b, 0.1, {0, bad}), std::invalid_argument);
  }
  try {
    DiskContained(b, -0.5, {0, 0});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("radius = -0.5"), std::string::npos) << e.what();
  }
  try {
    RectangleContained(b, 0.1, 0.1, nan, {0, 0});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("yaw = nan"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace foothold
