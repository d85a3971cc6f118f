#include "foothold/contact/yaw_intervals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "contact/random_cases.h"

namespace foothold {
namespace {

using testing::kAllBoundaryTypes;
using testing::RandomBoundary;
using testing::RandomPointInside;
using testing::RandomPointNear;
using testing::Uniform;

constexpr double kTwoPi = 2.0 * M_PI;
// Samples closer than this (rad) to a reported endpoint are not compared with brute force.
constexpr double kEndSlack = 1e-9;

std::string Describe(const Boundary& b, double hx, double hy, const Eigen::Vector2d& o) {
  std::ostringstream s;
  s.precision(17);
  s << ToString(b.type()) << " d=[";
  for (double d : b.parameters()) s << d << ",";
  s << "] hx=" << hx << " hy=" << hy << " offset=(" << o.x() << "," << o.y() << ")";
  return s.str();
}

std::string Describe(const std::vector<YawInterval>& v) {
  std::ostringstream s;
  s.precision(17);
  for (const YawInterval& i : v) s << "[" << i.lo << ", " << i.hi << "] ";
  return s.str();
}

// The footprint's corners, computed independently of the library.
std::array<Eigen::Vector2d, 4> TestCorners(double hx, double hy, double yaw,
                                           const Eigen::Vector2d& o) {
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  return {o + R * Eigen::Vector2d(hx, hy), o + R * Eigen::Vector2d(-hx, hy),
          o + R * Eigen::Vector2d(-hx, -hy), o + R * Eigen::Vector2d(hx, -hy)};
}

// Boundary::Implicit is dimensionless for conics and in m for polygons.
double ImplicitScale(const Boundary& b) { return b.IsPolygon() ? b.CircumscribedRadius() : 1.0; }

void ExpectWellFormed(const std::vector<YawInterval>& v, const std::string& label) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_LE(0.0, v[i].lo) << label;
    EXPECT_LE(v[i].lo, v[i].hi) << label;
    EXPECT_LE(v[i].hi, kTwoPi) << label;
    if (i > 0) {
      EXPECT_LT(v[i - 1].hi, v[i].lo) << label << " not disjoint and sorted";
    }
  }
  if (!v.empty()) {
    EXPECT_EQ(v.front().lo == 0.0, v.back().hi == kTwoPi) << label << " 0 and 2 pi disagree";
  }
}

struct Tally {
  double max_endpoint_error = 0.0;
  int endpoints = 0;
  int full = 0;
  int empty = 0;
  int partial = 0;
  int degenerate = 0;
};

// Compares RectangleYawIntervals with brute force: `samples` yaws checked with
// RectangleContained, every endpoint located independently by bisection on RectangleContained,
// and at every endpoint (but 0 and 2 pi) some corner on the boundary.
void CheckAgainstBruteForce(const Boundary& b, double hx, double hy, const Eigen::Vector2d& o,
                            int samples, Tally& tally) {
  const std::string label = Describe(b, hx, hy, o);
  const std::vector<YawInterval> v = RectangleYawIntervals(b, hx, hy, o);
  ExpectWellFormed(v, label + " -> " + Describe(v));
  const auto fits = [&](double yaw) { return RectangleContained(b, hx, hy, yaw, o); };
  const double scale = ImplicitScale(b);

  if (v.empty()) {
    ++tally.empty;
  } else if (v.size() == 1 && v[0].lo == 0.0 && v[0].hi == kTwoPi) {
    ++tally.full;
  } else {
    ++tally.partial;
  }

  // Dense sampling.
  int mismatches = 0;
  std::string first;
  std::size_t next = 0;  // First interval whose hi is >= the sample.
  for (int k = 0; k <= samples; ++k) {
    const double yaw = kTwoPi * k / samples;
    while (next < v.size() && v[next].hi < yaw) ++next;
    const double to_prev = next > 0 ? yaw - v[next - 1].hi : 1.0;
    const double to_next =
        next < v.size() ? std::min(std::abs(yaw - v[next].lo), std::abs(v[next].hi - yaw)) : 1.0;
    if (std::min(to_prev, to_next) < kEndSlack) continue;
    const bool reported = next < v.size() && v[next].lo <= yaw;
    // Touches are resolved within a relative 16 epsilons (see the header): compare with a
    // margin of 1e-12 either way.
    if (reported ? !RectangleContained(b, hx, hy, yaw, o, 1e-12 * scale)
                 : RectangleContained(b, hx, hy, yaw, o, -1e-12 * scale)) {
      if (mismatches++ == 0) first = std::to_string(yaw);
    }
  }
  EXPECT_EQ(mismatches, 0) << label << " -> " << Describe(v) << " first at yaw " << first;

  // Endpoints.
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double prev_hi = i > 0 ? v[i - 1].hi : v.back().hi - kTwoPi;
    const double next_lo = i + 1 < v.size() ? v[i + 1].lo : v.front().lo + kTwoPi;
    for (const bool is_lo : {true, false}) {
      const double e = is_lo ? v[i].lo : v[i].hi;
      if (e == 0.0 || e == kTwoPi) continue;
      double on_boundary = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& c : TestCorners(hx, hy, e, o)) {
        on_boundary = std::min(on_boundary, std::abs(b.Implicit(c)));
      }
      EXPECT_LT(on_boundary, 1e-9 * scale) << label << " endpoint " << e << " of " << Describe(v);
      if (v[i].lo == v[i].hi) {  // A single yaw: it must fit, up to rounding.
        ++tally.degenerate;
        EXPECT_TRUE(RectangleContained(b, hx, hy, e, o, 1e-9 * scale)) << label;
        continue;
      }
      // Bisection for where fits() flips, within w of the endpoint.
      const double gap = is_lo ? e - prev_hi : next_lo - e;
      const double w = std::min({1e-6, 0.5 * (v[i].hi - v[i].lo), 0.5 * gap});
      double in = is_lo ? e + w : e - w;
      double out = is_lo ? e - w : e + w;
      double error = w;
      if (fits(in) && !fits(out)) {
        for (int it = 0; it < 80 && std::abs(in - out) > 1e-16; ++it) {
          const double mid = 0.5 * (in + out);
          (fits(mid) ? in : out) = mid;
        }
        error = std::abs(0.5 * (in + out) - e);
      } else {
        ADD_FAILURE() << label << " endpoint " << e << " does not separate fit from no fit; "
                      << Describe(v);
      }
      EXPECT_LT(error, 1e-9) << label << " endpoint " << e;
      tally.max_endpoint_error = std::max(tally.max_endpoint_error, error);
      ++tally.endpoints;
    }
  }
}

class RandomYawIntervals : public ::testing::TestWithParam<BoundaryType> {};

TEST_P(RandomYawIntervals, MatchBruteForce) {
  const BoundaryType type = GetParam();
  std::mt19937 rng(1234 + static_cast<unsigned>(type));
  Tally tally;
  constexpr int kCases = 1000;
  for (int n = 0; n < kCases; ++n) {
    const Boundary b = RandomBoundary(rng, type);
    const double reach = b.CircumscribedRadius();
    const int kind = n % 10;
    Eigen::Vector2d o = Eigen::Vector2d::Zero();
    double rho = 0.0;
    if (kind < 2) {  // About the origin.
      rho = Uniform(rng, 0.05, 1.0) * reach;
    } else if (kind < 8) {  // Off the origin, inside, with corners about as far as the boundary.
      o = RandomPointInside(rng, b);
      double lo = 0.0, hi = 2.0 * reach;  // The clearance of o, for sizing only.
      for (int i = 0; i < 60; ++i)
        (DiskContained(b, 0.5 * (lo + hi), o) ? lo : hi) = 0.5 * (lo + hi);
      rho = std::min(reach, Uniform(rng, 0.9, 2.5) * lo);
    } else {  // Anywhere near the boundary, also outside.
      o = RandomPointNear(rng, b, 1.2);
      rho = Uniform(rng, 0.02, 0.5) * reach;
    }
    const double aspect = Uniform(rng, 0.02, M_PI / 2 - 0.02);
    const int samples = n < 25 ? 200000 : 20000;
    CheckAgainstBruteForce(b, rho * std::cos(aspect), rho * std::sin(aspect), o, samples, tally);
    if (HasFailure()) break;
  }
  std::cout << ToString(type) << ": " << kCases << " cases, " << tally.partial << " partial, "
            << tally.full << " full, " << tally.empty << " empty; " << tally.endpoints
            << " endpoints, max endpoint error " << tally.max_endpoint_error << " rad\n";
  // The generator must exercise the interesting case.
  EXPECT_GT(tally.partial, kCases / 4);
  EXPECT_LT(tally.max_endpoint_error, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(AllBoundaries, RandomYawIntervals, ::testing::ValuesIn(kAllBoundaryTypes),
                         [](const auto& info) { return std::string(ToString(info.param)); });

// ---------------------------------------------------------------------------------------------
// Near tangency the crossing angle is ill-conditioned (it moves like the square root of a
// change in the gap), so a double-precision brute force cannot judge it: compare with 80-bit
// arithmetic instead.

// Boundary::Implicit in long double, for the boundary as the library holds it (a quad by its
// double vertices).
long double ImplicitLong(const Boundary& b, long double x, long double y) {
  const auto d = b.parameters();
  switch (b.type()) {
    case BoundaryType::kCircle:
      return (x * x + y * y) / (static_cast<long double>(d[0]) * d[0]) - 1;
    case BoundaryType::kEllipse:
      return x * x / (static_cast<long double>(d[0]) * d[0]) +
             y * y / (static_cast<long double>(d[1]) * d[1]) - 1;
    case BoundaryType::kRectangle:
      return std::max(std::abs(x) - d[0], std::abs(y) - d[1]);
    case BoundaryType::kQuad: {
      const std::vector<Eigen::Vector2d> v = b.Vertices();
      long double worst = -1e30L;
      for (std::size_t i = 0; i < 4; ++i) {
        const Eigen::Vector2d& p = v[i];
        const Eigen::Vector2d& q = v[(i + 1) % 4];
        const long double ex = static_cast<long double>(q.x()) - p.x();
        const long double ey = static_cast<long double>(q.y()) - p.y();
        worst =
            std::max(worst, (ex * (p.y() - y) - ey * (p.x() - x)) / std::sqrt(ex * ex + ey * ey));
      }
      return worst;
    }
  }
  return 0;
}

TEST_P(RandomYawIntervals, NearTangentEndpointsMatchExtendedPrecision) {
  if (std::numeric_limits<long double>::digits < 64) GTEST_SKIP() << "no extended precision";
  const BoundaryType type = GetParam();
  std::mt19937 rng(555 + static_cast<unsigned>(type));
  double worst = 0.0;
  int endpoints = 0;
  for (int n = 0; n < 400; ++n) {
    const Boundary b = RandomBoundary(rng, type);
    const double reach = b.CircumscribedRadius();
    const Eigen::Vector2d o = n % 7 == 0 ? Eigen::Vector2d::Zero() : RandomPointInside(rng, b);
    double lo = 0.0, hi = 2.0 * reach;  // The clearance of o.
    for (int i = 0; i < 80; ++i) (DiskContained(b, 0.5 * (lo + hi), o) ? lo : hi) = 0.5 * (lo + hi);
    // Corners reach past the boundary by a relative 1e-3 ... 1e-15.
    const double rho =
        std::min(reach, lo * (1 + std::pow(10.0, -3 - n % 13) * Uniform(rng, 1, 10)));
    const double aspect = Uniform(rng, 0.001, M_PI / 2 - 0.001);
    const double hx = rho * std::cos(aspect), hy = rho * std::sin(aspect);
    const std::vector<YawInterval> v = RectangleYawIntervals(b, hx, hy, o);
    const std::string label = Describe(b, hx, hy, o) + " -> " + Describe(v);
    ExpectWellFormed(v, label);
    // Largest Implicit over the corners at a yaw.
    const auto worst_corner = [&](long double yaw) {
      const long double c = std::cos(yaw), s = std::sin(yaw);
      long double w = -1e30L;
      for (const double sx : {1.0, -1.0}) {
        for (const double sy : {1.0, -1.0}) {
          w = std::max(w, ImplicitLong(b, o.x() + c * sx * hx - s * sy * hy,
                                       o.y() + s * sx * hx + c * sy * hy));
        }
      }
      return w;
    };
    // Sampled structure, with a margin of a relative 1e-13 at the boundary.
    const double scale = ImplicitScale(b);
    int mismatches = 0;
    for (int k = 0; k <= 2000; ++k) {
      const double yaw = kTwoPi * k / 2000;
      bool reported = false;
      double to_end = 1.0;
      for (const YawInterval& i : v) {
        reported = reported || (i.lo <= yaw && yaw <= i.hi);
        to_end = std::min({to_end, std::abs(yaw - i.lo), std::abs(yaw - i.hi)});
      }
      if (to_end < 1e-8) continue;
      const long double w = worst_corner(yaw);
      mismatches += reported ? w > 1e-13L * scale : w < -1e-13L * scale;
    }
    EXPECT_EQ(mismatches, 0) << label;
    // Endpoints, by bisection on the 80-bit test.
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double prev_hi = i > 0 ? v[i - 1].hi : v.back().hi - kTwoPi;
      const double next_lo = i + 1 < v.size() ? v[i + 1].lo : v.front().lo + kTwoPi;
      for (const bool is_lo : {true, false}) {
        const double e = is_lo ? v[i].lo : v[i].hi;
        if (e == 0.0 || e == kTwoPi || v[i].lo == v[i].hi) continue;
        const double w =
            std::min({1e-6, 0.5 * (v[i].hi - v[i].lo), 0.5 * (is_lo ? e - prev_hi : next_lo - e)});
        long double in = is_lo ? e + w : e - w;
        long double out = is_lo ? e - w : e + w;
        if (!(worst_corner(in) <= 0 && worst_corner(out) > 0)) {
          ADD_FAILURE() << label << " endpoint " << e << " does not separate fit from no fit";
          continue;
        }
        for (int it = 0; it < 100; ++it) {
          const long double mid = 0.5L * (in + out);
          (worst_corner(mid) <= 0 ? in : out) = mid;
        }
        worst = std::max(worst, static_cast<double>(std::abs(0.5L * (in + out) - e)));
        ++endpoints;
      }
    }
    if (HasFailure()) break;
  }
  std::cout << ToString(type) << ": " << endpoints
            << " near-tangent endpoints, max error against 80-bit " << worst << " rad\n";
  EXPECT_GT(endpoints, 1000);
  EXPECT_LT(worst, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Named cases.

void ExpectIntervalsNear(const std::vector<YawInterval>& got, const std::vector<YawInterval>& want,
                         double tol) {
  ASSERT_EQ(got.size(), want.size()) << Describe(got) << " vs " << Describe(want);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].lo, want[i].lo, tol) << Describe(got);
    EXPECT_NEAR(got[i].hi, want[i].hi, tol) << Describe(got);
  }
}

const std::vector<YawInterval> kFullTurn = {{0.0, kTwoPi}};

TEST(RectangleYawIntervals, CircleBoundaryAboutTheOriginIsFullTurnOrEmpty) {
  const Boundary circle = Boundary::Circle(0.5);
  EXPECT_EQ(RectangleYawIntervals(circle, 0.3, 0.2, {0, 0}), kFullTurn);
  EXPECT_EQ(RectangleYawIntervals(circle, 0.4, 0.3, {0, 0}), kFullTurn);  // Corners on the circle.
  EXPECT_TRUE(RectangleYawIntervals(circle, 0.4, 0.31, {0, 0}).empty());
}

TEST(RectangleYawIntervals, CircleBoundaryWithOffsetMatchesClosedForm) {
  // A square foot (corners at 45 deg + k 90 deg) shifted by m along x in a circle of radius R:
  // its corner circle is outside for |psi| < h, cos h = (R^2 - m^2 - rho^2) / (2 m rho), so the
  // valid yaws are (yaw + pi/4) mod pi/2 in [h, pi/2 - h].
  const double R = 1.0, m = 0.3, s = 0.52, rho = s * std::sqrt(2.0);
  const double h = std::acos((R * R - m * m - rho * rho) / (2 * m * rho));
  ASSERT_GT(m + rho, R);
  ASSERT_LT(h, M_PI / 4);
  std::vector<YawInterval> want = {{0.0, M_PI / 4 - h}};
  for (int k = 1; k < 4; ++k) {
    want.push_back({h - M_PI / 4 + k * M_PI / 2, M_PI / 4 - h + k * M_PI / 2});
  }
  want.push_back({kTwoPi + h - M_PI / 4, kTwoPi});
  ExpectIntervalsNear(RectangleYawIntervals(Boundary::Circle(R), s, s, {m, 0}), want, 1e-12);
}

TEST(RectangleYawIntervals, FootTheSizeOfARectangleBoundaryFitsOnlyAtZeroAndPi) {
  const std::vector<YawInterval> got =
      RectangleYawIntervals(Boundary::Rectangle(0.3, 0.1), 0.3, 0.1, {0, 0});
  ExpectIntervalsNear(got, {{0, 0}, {M_PI, M_PI}, {kTwoPi, kTwoPi}}, 1e-9);
  for (const YawInterval& i : got) EXPECT_EQ(i.lo, i.hi);
}

TEST(RectangleYawIntervals, SquareFootInASquare) {
  const double d = 0.4;
  const Boundary square = Boundary::Rectangle(d, d);
  // As large as the square: only the four axis-aligned yaws.
  const std::vector<YawInterval> same = RectangleYawIntervals(square, d, d, {0, 0});
  ExpectIntervalsNear(
      same,
      {{0, 0}, {M_PI / 2, M_PI / 2}, {M_PI, M_PI}, {1.5 * M_PI, 1.5 * M_PI}, {kTwoPi, kTwoPi}},
      1e-9);
  for (const YawInterval& i : same) EXPECT_EQ(i.lo, i.hi);
  // Corners on the inscribed circle: every yaw fits, touching the edges at 45 deg.
  EXPECT_EQ(RectangleYawIntervals(square, d / std::sqrt(2.0), d / std::sqrt(2.0), {0, 0}),
            kFullTurn);
  // In between: the corner circle crosses each edge at +-h, cos h = d / rho.
  const double s = 0.9 * d;
  const double h = std::acos(d / (s * std::sqrt(2.0)));
  const double w = M_PI / 4 - h;
  ExpectIntervalsNear(RectangleYawIntervals(square, s, s, {0, 0}),
                      {{0, w},
                       {M_PI / 2 - w, M_PI / 2 + w},
                       {M_PI - w, M_PI + w},
                       {1.5 * M_PI - w, 1.5 * M_PI + w},
                       {kTwoPi - w, kTwoPi}},
                      1e-12);
}

TEST(RectangleYawIntervals, EllipseWithTheEnclosingCircleInsideIsAFullTurn) {
  const Boundary ellipse = Boundary::Ellipse(0.5, 0.3);
  EXPECT_EQ(RectangleYawIntervals(ellipse, 0.2, 0.1, {0, 0}), kFullTurn);
  EXPECT_EQ(RectangleYawIntervals(ellipse, 0.24, 0.18, {0, 0}), kFullTurn);  // rho = 0.3
  EXPECT_EQ(RectangleYawIntervals(Boundary::Ellipse(0.3, 0.5), 0.24, 0.18, {0, 0}), kFullTurn);
}

TEST(RectangleYawIntervals, RectangleInscribedInAnEllipseFitsOnlyAtZeroAndPi) {
  for (const auto& [a, b] : {std::pair{0.5, 0.3}, std::pair{0.3, 0.5}}) {
    const double t = 0.6;
    const std::vector<YawInterval> got =
        RectangleYawIntervals(Boundary::Ellipse(a, b), a * std::cos(t), b * std::sin(t), {0, 0});
    ExpectIntervalsNear(got, {{0, 0}, {M_PI, M_PI}, {kTwoPi, kTwoPi}}, 1e-9);
  }
}

TEST(RectangleYawIntervals, CenteredEllipseMatchesTheIntersectionPoints) {
  // Paper Sec. IV-B: the corner circle meets the ellipse at x* = a sqrt((r^2 - b^2)/(a^2 - b^2)).
  const double a = 0.5, b = 0.3, hx = 0.3, hy = 0.2;
  const double r = std::hypot(hx, hy);
  const double x = a * std::sqrt((r * r - b * b) / (a * a - b * b));
  const double psi = std::acos(x / r);      // Inside for |psi| <= psi (mod pi).
  const double alpha = std::atan2(hy, hx);  // Corner 1; corner 4 is at -alpha.
  const double w = psi - alpha;             // Valid: |yaw| <= w (mod pi).
  ASSERT_GT(w, 0.0);
  ExpectIntervalsNear(RectangleYawIntervals(Boundary::Ellipse(a, b), hx, hy, {0, 0}),
                      {{0, w}, {M_PI - w, M_PI + w}, {kTwoPi - w, kTwoPi}}, 1e-12);
}

TEST(RectangleYawIntervals, EllipseOffCentreTouchedFromInsideIsAFullTurn) {
  // The corner circle about (0.25, 0) of radius 0.25 touches x^2/0.25 + y^2/0.16 = 1 at the
  // vertex (0.5, 0) from inside (its curvature 4 exceeds the ellipse's a / b^2 = 3.125) and is
  // inside elsewhere: every yaw fits, touching there.
  const Boundary ellipse = Boundary::Ellipse(0.5, 0.4);
  for (double t : {0.1, 0.5, M_PI / 4, 1.2}) {
    EXPECT_EQ(RectangleYawIntervals(ellipse, 0.25 * std::cos(t), 0.25 * std::sin(t), {0.25, 0}),
              kFullTurn)
        << t;
    EXPECT_EQ(RectangleYawIntervals(ellipse, 0.25 * std::sin(t), 0.25 * std::cos(t), {0.25, 0}),
              kFullTurn)
        << t;
  }
  // A little larger, it pokes out around the vertex.
  Tally tally;
  CheckAgainstBruteForce(ellipse, 0.2, 0.16, {0.25, 0}, 200000, tally);
  EXPECT_EQ(tally.partial, 1);
}

TEST(RectangleYawIntervals, EllipseWithOffsetsOnItsAxes) {
  // Offsets on an axis make the crossing polynomial symmetric (C1 or S1 = 0): roots come in
  // mirror pairs, and tangencies at the axis are common.
  std::mt19937 rng(77);
  Tally tally;
  for (int n = 0; n < 400; ++n) {
    const Boundary b = RandomBoundary(rng, BoundaryType::kEllipse);
    const double a = b.parameters()[0], c = b.parameters()[1];
    const Eigen::Vector2d o = n % 2 ? Eigen::Vector2d(Uniform(rng, -a, a), 0.0)
                                    : Eigen::Vector2d(0.0, Uniform(rng, -c, c));
    double lo = 0.0, hi = 2.0 * std::max(a, c);  // The clearance of o, for sizing only.
    for (int i = 0; i < 60; ++i) (DiskContained(b, 0.5 * (lo + hi), o) ? lo : hi) = 0.5 * (lo + hi);
    const double rho = std::min(std::max(a, c), Uniform(rng, 0.9, 2.5) * lo);
    const double aspect = Uniform(rng, 0.02, M_PI / 2 - 0.02);
    CheckAgainstBruteForce(b, rho * std::cos(aspect), rho * std::sin(aspect), o, 20000, tally);
    if (HasFailure()) break;
  }
  EXPECT_GT(tally.partial, 150);
}

TEST(RectangleYawIntervals, OffsetsNearTheEdge) {
  // 1e-9 m of room to the right edge: only yaws within about 2e-8 rad of 0 and of pi (the
  // footprint is centrally symmetric) fit.
  const Boundary rect = Boundary::Rectangle(0.5, 0.3);
  const Eigen::Vector2d o(0.4 - 1e-9, 0.0);
  const std::vector<YawInterval> got = RectangleYawIntervals(rect, 0.1, 0.05, o);
  // Corner (hx, hy) at yaw -t reaches x = 0.4 - 1e-9 + hx cos t + hy sin t = 0.5.
  const auto reach = [&](double t) { return o.x() + 0.1 * std::cos(t) + 0.05 * std::sin(t) - 0.5; };
  double lo = 0.0, hi = 1e-6;
  for (int i = 0; i < 100; ++i) (reach(0.5 * (lo + hi)) <= 0 ? lo : hi) = 0.5 * (lo + hi);
  ASSERT_GT(lo, 1e-8);
  ASSERT_LT(lo, 3e-8);
  // Turned sideways it fits again once the x extent hx |cos t| + hy |sin t| = rho cos(t - alpha)
  // is back to 0.5 - o.x.
  const double rho = std::hypot(0.1, 0.05);
  const double side = std::atan2(0.05, 0.1) + std::acos((0.5 - o.x()) / rho);
  ExpectIntervalsNear(got,
                      {{0.0, lo},
                       {side, M_PI - side},
                       {M_PI - lo, M_PI + lo},
                       {M_PI + side, kTwoPi - side},
                       {kTwoPi - lo, kTwoPi}},
                      1e-14);
  Tally tally;
  CheckAgainstBruteForce(rect, 0.1, 0.05, o, 20000, tally);
  // Offsets on and past the edge.
  EXPECT_TRUE(RectangleYawIntervals(rect, 0.1, 0.05, {0.46, 0.0}).empty());
  // At 0.45 the foot fits only turned by pi/2, where its half-width 0.05 just reaches the edge.
  ExpectIntervalsNear(RectangleYawIntervals(rect, 0.1, 0.05, {0.45, 0.0}),
                      {{M_PI / 2, M_PI / 2}, {1.5 * M_PI, 1.5 * M_PI}}, 1e-9);
  EXPECT_TRUE(RectangleYawIntervals(rect, 0.1, 0.05, {0.5, 0.0}).empty());
  EXPECT_TRUE(RectangleYawIntervals(rect, 0.1, 0.05, {2.0, 1.0}).empty());
  for (BoundaryType type : kAllBoundaryTypes) {
    std::mt19937 rng(99);
    const Boundary b = RandomBoundary(rng, type);
    // Just inside the boundary on each axis, a tiny foot.
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2d dir(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4));
      double lo = 0.0, hi = 2.0 * b.CircumscribedRadius();
      for (int i = 0; i < 100; ++i)
        (b.Implicit(0.5 * (lo + hi) * dir) <= 0 ? lo : hi) = 0.5 * (lo + hi);
      CheckAgainstBruteForce(b, 1e-3, 5e-4, (lo - 8e-4) * dir, 20000, tally);
    }
  }
}

TEST(RectangleYawIntervals, QuadWhereYawZeroDoesNotFitButOthersDo) {
  // A thin rhombus along 45 deg: the foot fits along its long diagonal only.
  const Boundary quad = Boundary::Quad(1.0, 0.2, 1.0, 0.2, M_PI / 4);
  ASSERT_FALSE(RectangleContained(quad, 0.4, 0.05, 0.0, {0, 0}));
  const std::vector<YawInterval> got = RectangleYawIntervals(quad, 0.4, 0.05, {0, 0});
  ASSERT_EQ(got.size(), 2u) << Describe(got);
  EXPECT_TRUE(YawInIntervals(got, M_PI / 4));
  EXPECT_TRUE(YawInIntervals(got, M_PI / 4 + M_PI));
  EXPECT_FALSE(YawInIntervals(got, 0.0));
  Tally tally;
  CheckAgainstBruteForce(quad, 0.4, 0.05, {0, 0}, 200000, tally);
  // And off centre along the diagonal.
  CheckAgainstBruteForce(quad, 0.3, 0.03, Eigen::Vector2d(0.3, 0.3), 200000, tally);
  EXPECT_EQ(tally.partial, 2);
}

TEST(RectangleYawIntervals, TinyHugeAndTooBigFeet) {
  for (BoundaryType type : kAllBoundaryTypes) {
    std::mt19937 rng(5);
    const Boundary b = RandomBoundary(rng, type);
    EXPECT_EQ(RectangleYawIntervals(b, 1e-9, 3e-10, {0, 0}), kFullTurn) << ToString(type);
    EXPECT_EQ(RectangleYawIntervals(b, 1e-300, 1e-300, {1e-4, 1e-4}), kFullTurn);
    EXPECT_TRUE(RectangleYawIntervals(b, 1e3, 2e3, {0, 0}).empty());
    EXPECT_TRUE(RectangleYawIntervals(b, 1e300, 1e300, {1e300, -1e300}).empty());
    const double r = b.CircumscribedRadius();
    EXPECT_TRUE(RectangleYawIntervals(b, 1.01 * r, 0.01 * r, {0, 0}).empty());
  }
}

TEST(RectangleYawIntervals, ScaleInvariant) {
  std::mt19937 rng(3);
  for (BoundaryType type : kAllBoundaryTypes) {
    for (int n = 0; n < 50; ++n) {
      const Boundary b = RandomBoundary(rng, type);
      const Eigen::Vector2d o = RandomPointInside(rng, b);
      const double hx = Uniform(rng, 0.05, 0.5) * b.CircumscribedRadius();
      const double hy = Uniform(rng, 0.05, 0.5) * b.CircumscribedRadius();
      const std::vector<YawInterval> base = RectangleYawIntervals(b, hx, hy, o);
      for (double s : {1e-4, 1e4}) {
        std::vector<double> d(b.parameters().begin(), b.parameters().end());
        for (std::size_t i = 0; i < (type == BoundaryType::kQuad ? 4u : d.size()); ++i) d[i] *= s;
        const Boundary scaled = Boundary::FromParameters(type, d);
        ExpectIntervalsNear(RectangleYawIntervals(scaled, s * hx, s * hy, s * o), base, 1e-12);
      }
    }
  }
}

TEST(RectangleYawIntervals, CentrallySymmetricAboutTheOrigin) {
  // With offset 0 the footprint at yaw + pi is the same set: the result repeats every pi.
  std::mt19937 rng(8);
  for (BoundaryType type : kAllBoundaryTypes) {
    for (int n = 0; n < 100; ++n) {
      const Boundary b = RandomBoundary(rng, type);
      const double r = b.CircumscribedRadius();
      const double hx = Uniform(rng, 0.1, 0.9) * r, hy = Uniform(rng, 0.05, 0.5) * r;
      const std::vector<YawInterval> v = RectangleYawIntervals(b, hx, hy, {0, 0});
      for (int k = 0; k < 200; ++k) {
        const double yaw = Uniform(rng, 0.0, M_PI);
        EXPECT_EQ(YawInIntervals(v, yaw, 1e-9), YawInIntervals(v, yaw + M_PI, 1e-9));
      }
    }
  }
}

// Found by fuzz/contact_fuzzer.cpp: ellipses so thin that the crossing function's coefficients
// overflow (far outside the documented 1e-150 .. 1e150 m) made the cell subdivision run for
// ever (no cell settled with NaN bounds). They now return: no yaw fits.
TEST(RectangleYawIntervals, EllipsesBeyondTheDoubleRangeReturn) {
  EXPECT_TRUE(RectangleYawIntervals(Boundary::Ellipse(0.1, 8.3138050001096866e-275), 1e-9, 1e-9,
                                    {1e-9, 1e-9})
                  .empty());
  EXPECT_TRUE(RectangleYawIntervals(Boundary::Ellipse(3853, 2.2250738585072014e-308),
                                    2.2250738585072014e-308, 2.2250738585072014e-308,
                                    {2.2250738585072014e-308, 2.2250738585072014e-308})
                  .empty());
  // Outside the documented range the answer is not guaranteed, but it comes back well formed.
  for (const YawInterval& i :
       RectangleYawIntervals(Boundary::Ellipse(5.6e-241, 4.9e-324), 1e-300, 1e-300, {0, 0})) {
    EXPECT_TRUE(0 <= i.lo && i.lo <= i.hi && i.hi <= 2 * M_PI);
  }
}

// Found by fuzz/contact_fuzzer.cpp: an edge longer than about 1e154 m overflowed its squared
// length and was skipped, so a foot 627 km beyond the 0.26 m wide side of a 3e195 m rectangle
// fitted at every yaw (and its contact then threw). Arcs are now computed at the scale of the
// boundary and of the foot, so a boundary of any size gives the yaws of the same shape at 1 m.
TEST(RectangleYawIntervals, BoundariesBeyondTheDoubleRangeGiveTheYawsOfTheirShape) {
  EXPECT_TRUE(RectangleYawIntervals(Boundary::Rectangle(1.4917570145498251e195, 0.25708), 5e-10,
                                    5e-10, {1e-9, 627300})
                  .empty());
  const double hx = 0.3;
  const double hy = 0.2;
  struct Case {
    std::vector<double> d;  // a boundary of about 1 m
    BoundaryType type;
    Eigen::Vector2d offset;  // where the foot fits at some yaws only
  };
  const Case cases[] = {
      {{1.0, 0.5}, BoundaryType::kRectangle, {0.6, 0.3}},
      {{1.0, 0.9, 1.1, 0.8, 0.6}, BoundaryType::kQuad, {0.1, 0.25}},
      {{1.0}, BoundaryType::kCircle, {0.6, 0.4}},
      {{1.0, 0.5}, BoundaryType::kEllipse, {0.5, 0.1}},
  };
  for (const Case& c : cases) {
    const std::vector<YawInterval> unit =
        RectangleYawIntervals(Boundary::FromParameters(c.type, c.d), hx, hy, c.offset);
    ASSERT_FALSE(unit.empty()) << ToString(c.type);
    ASSERT_NE(unit.front().hi - unit.front().lo, kTwoPi) << ToString(c.type);
    for (const int k : {-600, 600, 1020}) {
      const double s = std::ldexp(1.0, k);
      std::vector<double> d = c.d;
      for (std::size_t i = 0; i < d.size(); ++i) {
        if (c.type != BoundaryType::kQuad || i < 4) d[i] *= s;
      }
      const Boundary b = Boundary::FromParameters(c.type, d);
      const std::vector<YawInterval> scaled =
          RectangleYawIntervals(b, hx * s, hy * s, c.offset * s);
      SCOPED_TRACE(Describe(b, hx * s, hy * s, c.offset * s));
      ASSERT_EQ(scaled.size(), unit.size()) << Describe(scaled);
      for (std::size_t i = 0; i < unit.size(); ++i) {
        EXPECT_NEAR(scaled[i].lo, unit[i].lo, 1e-12);
        EXPECT_NEAR(scaled[i].hi, unit[i].hi, 1e-12);
      }
    }
  }
}

// Found by fuzz/contact_fuzzer.cpp: a foot of the smallest double's size on an edge line of a
// rectangle near the largest double. Scaling the lengths down to keep the edge finite took the
// foot to 0, on the line, and the next scaling negated ilogb(0) = INT_MIN (undefined behaviour,
// caught by the sanitizer build). The documented range is far from here, so only a well-formed
// answer is asked for.
TEST(RectangleYawIntervals, FootScaledToAPointOnAnEdgeLineIsWellFormed) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const Boundary b = Boundary::Rectangle(0x1.fffffffffffffp+1021, 1.0);
  for (const Eigen::Vector2d& offset : {Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.0, -1.0)}) {
    for (const YawInterval& i : RectangleYawIntervals(b, tiny, tiny, offset)) {
      EXPECT_TRUE(0 <= i.lo && i.lo <= i.hi && i.hi <= 2 * M_PI);
    }
  }
}

TEST(RectangleYawIntervals, RejectsBadInput) {
  const Boundary b = Boundary::Circle(1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {0.0, -1.0, nan, inf}) {
    EXPECT_THROW(RectangleYawIntervals(b, bad, 0.1, {0, 0}), std::invalid_argument);
    EXPECT_THROW(RectangleYawIntervals(b, 0.1, bad, {0, 0}), std::invalid_argument);
  }
  for (double bad : {nan, inf, -inf}) {
    EXPECT_THROW(RectangleYawIntervals(b, 0.1, 0.1, {bad, 0}), std::invalid_argument);
    EXPECT_THROW(RectangleYawIntervals(b, 0.1, 0.1, {0, bad}), std::invalid_argument);
  }
  try {
    RectangleYawIntervals(b, -2.0, 0.1, {0, 0});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hx = -2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("> 0"), std::string::npos) << e.what();
  }
  try {
    RectangleYawIntervals(b, 0.1, 0.1, {0, nan});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("offset.y = nan"), std::string::npos) << e.what();
  }
}

TEST(YawInIntervals, WrapsAndHonoursTolerance) {
  const std::vector<YawInterval> v = {{0.0, 0.5}, {2.0, 2.0}, {6.0, kTwoPi}};
  EXPECT_TRUE(YawInIntervals(v, 0.25));
  EXPECT_TRUE(YawInIntervals(v, 0.25 + 3 * kTwoPi));
  EXPECT_TRUE(YawInIntervals(v, -0.1));  // = 2 pi - 0.1 > 6
  EXPECT_TRUE(YawInIntervals(v, 2.0));
  EXPECT_FALSE(YawInIntervals(v, 2.0 + 1e-6));
  EXPECT_TRUE(YawInIntervals(v, 2.0 + 1e-6, 1e-5));
  EXPECT_FALSE(YawInIntervals(v, 1.0));
  EXPECT_TRUE(YawInIntervals(std::vector<YawInterval>{{1.0, 1.5}}, kTwoPi + 1.0 - 1e-12, 1e-9));
  EXPECT_TRUE(YawInIntervals(std::vector<YawInterval>{{0.1, 0.2}}, -1e-12 + 0.1 - kTwoPi, 1e-9));
  EXPECT_FALSE(YawInIntervals({}, 0.0));
  EXPECT_THROW(YawInIntervals(v, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(YawInIntervals(v, 0.0, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
