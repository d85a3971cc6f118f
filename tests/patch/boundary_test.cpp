#include "foothold/patch/boundary.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace foothold {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// ---- Brute-force references, built from the definitions, not from the class. ----

// The polygon's vertices from Eq. 3 (rectangle) or the quad definition (Sec. II).
std::vector<Eigen::Vector2d> ReferenceVertices(BoundaryType type, const std::vector<double>& d) {
  if (type == BoundaryType::kRectangle) {
    const Eigen::Vector2d v1(d[0], d[1]);
    const Eigen::Vector2d v2(-d[0], d[1]);
    return {v1, v2, -v1, -v2};
  }
  const double g = d[4];
  const double phi[4] = {g, M_PI - g, M_PI + g, -g};
  std::vector<Eigen::Vector2d> v;
  for (int i = 0; i < 4; ++i)
    v.push_back(d[i] * Eigen::Vector2d(std::cos(phi[i]), std::sin(phi[i])));
  return v;
}

// Point-in-triangle by barycentric signs (the polygon is a fan of 4 triangles about the origin).
bool InTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c) {
  const double s1 = Cross(b - a, p - a);
  const double s2 = Cross(c - b, p - b);
  const double s3 = Cross(a - c, p - c);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

bool ReferenceContains(BoundaryType type, const std::vector<double>& d, const Eigen::Vector2d& u) {
  switch (type) {
    case BoundaryType::kCircle:
      return u.norm() <= d[0];
    case BoundaryType::kEllipse: {
      // Sum of the distances to the foci <= the major axis.
      const double a = std::max(d[0], d[1]);
      const double b = std::min(d[0], d[1]);
      const double c = std::sqrt(a * a - b * b);
      const Eigen::Vector2d f = d[0] >= d[1] ? Eigen::Vector2d(c, 0) : Eigen::Vector2d(0, c);
      return (u - f).norm() + (u + f).norm() <= 2.0 * a;
    }
    case BoundaryType::kRectangle:
    case BoundaryType::kQuad: {
      const std::vector<Eigen::Vector2d> v = ReferenceVertices(type, d);
      const Eigen::Vector2d o = Eigen::Vector2d::Zero();
      for (int i = 0; i < 4; ++i) {
        if (InTriangle(u, o, v[i], v[(i + 1) % 4])) return true;
      }
      return false;
    }
  }
  return false;
}

// The largest signed distance from u to the polygon's edge lines (outward normal n = (e_y, -e_x)).
double ReferenceEdgeDistance(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& u) {
  double worst = -kInf;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d e = v[(i + 1) % 4] - v[i];
    const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
    worst = std::max(worst, n.dot(u - v[i]));
  }
  return worst;
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double s = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * e)).norm();
}

// Dense points on the boundary curve, computed from the definition.
std::vector<Eigen::Vector2d> DensePerimeter(BoundaryType type, const std::vector<double>& d,
                                            int n) {
  std::vector<Eigen::Vector2d> out;
  if (type == BoundaryType::kCircle || type == BoundaryType::kEllipse) {
    const double dy = type == BoundaryType::kCircle ? d[0] : d[1];
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * M_PI * i / n;
      out.emplace_back(d[0] * std::cos(a), dy * std::sin(a));
    }
    return out;
  }
  const std::vector<Eigen::Vector2d> v = ReferenceVertices(type, d);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < n / 4; ++j) out.push_back(v[i] + (v[(i + 1) % 4] - v[i]) * (4.0 * j / n));
  }
  return out;
}

struct Case {
  BoundaryType type;
  std::vector<double> d;
};

// Random boundaries of every type, sizes from 1 cm to 2 m, quads with all gammas.
std::vector<Case> RandomCases(std::mt19937_64& rng, int per_type) {
  std::uniform_real_distribution<double> log_size(std::log(0.01), std::log(2.0));
  std::uniform_real_distribution<double> gamma(0.02, M_PI / 2 - 0.02);
  auto size = [&] { return std::exp(log_size(rng)); };
  std::vector<Case> cases;
  for (int i = 0; i < per_type; ++i) {
    cases.push_back({BoundaryType::kCircle, {size()}});
    cases.push_back({BoundaryType::kEllipse, {size(), size()}});
    cases.push_back({BoundaryType::kRectangle, {size(), size()}});
    cases.push_back({BoundaryType::kQuad, {size(), size(), size(), size(), gamma(rng)}});
  }
  // Fixed corner cases: equal radii, very elongated shapes, gamma near its limits.
  cases.push_back({BoundaryType::kEllipse, {0.3, 0.3}});
  cases.push_back({BoundaryType::kEllipse, {1.0, 0.01}});
  cases.push_back({BoundaryType::kRectangle, {0.01, 1.0}});
  cases.push_back({BoundaryType::kQuad, {0.1, 0.1, 0.1, 0.1, M_PI / 4}});
  cases.push_back({BoundaryType::kQuad, {1.0, 0.01, 1.0, 0.01, 1e-3}});
  cases.push_back({BoundaryType::kQuad, {0.2, 0.5, 0.05, 0.3, M_PI / 2 - 1e-3}});
  return cases;
}

Boundary Make(const Case& c) { return Boundary::FromParameters(c.type, c.d); }

std::string Describe(const Case& c) {
  std::string s(ToString(c.type));
  for (double x : c.d) s += " " + std::to_string(x);
  return s;
}

double Scale(const Case& c) {
  return *std::max_element(
      c.d.begin(),
      c.d.begin() + (c.type == BoundaryType::kQuad ? 4 : static_cast<long>(c.d.size())));
}

// ---- Tests ----

TEST(Boundary, NamedConstructorsMatchFromParameters) {
  const double c[] = {0.4};
  const double e[] = {0.4, 0.2};
  const double q[] = {0.1, 0.2, 0.3, 0.4, 0.5};
  EXPECT_EQ(Boundary::Circle(0.4), Boundary::FromParameters(BoundaryType::kCircle, c));
  EXPECT_EQ(Boundary::Ellipse(0.4, 0.2), Boundary::FromParameters(BoundaryType::kEllipse, e));
  EXPECT_EQ(Boundary::Rectangle(0.4, 0.2), Boundary::FromParameters(BoundaryType::kRectangle, e));
  EXPECT_EQ(Boundary::Quad(0.1, 0.2, 0.3, 0.4, 0.5),
            Boundary::FromParameters(BoundaryType::kQuad, q));
  EXPECT_NE(Boundary::Ellipse(0.4, 0.2), Boundary::Rectangle(0.4, 0.2));
  const Boundary b = Boundary::Quad(0.1, 0.2, 0.3, 0.4, 0.5);
  ASSERT_EQ(b.parameters().size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(b.parameters()[i], q[i]);
  EXPECT_EQ(b.type(), BoundaryType::kQuad);
}

TEST(Boundary, TypeNamesRoundTrip) {
  for (BoundaryType t : {BoundaryType::kCircle, BoundaryType::kEllipse, BoundaryType::kRectangle,
                         BoundaryType::kQuad}) {
    EXPECT_EQ(BoundaryTypeFromString(ToString(t)), t);
  }
  EXPECT_EQ(ToString(BoundaryType::kQuad), "quad");
  try {
    BoundaryTypeFromString("square", "patches[2].boundary");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("patches[2].boundary"), std::string::npos) << m;
    EXPECT_NE(m.find("\"square\""), std::string::npos) << m;
    EXPECT_NE(m.find("circle, ellipse, rectangle, quad"), std::string::npos) << m;
  }
}

TEST(Boundary, ContainsMatchesBruteForceGeometry) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.3, 1.3);
  int inside = 0;
  int total = 0;
  for (const Case& c : RandomCases(rng, 60)) {
    const Boundary b = Make(c);
    const auto [lo, hi] = b.BoundingBox();
    const Eigen::Vector2d mid = 0.5 * (lo + hi);
    const Eigen::Vector2d half = 0.5 * (hi - lo);
    for (int i = 0; i < 400; ++i) {
      const Eigen::Vector2d u = mid + Eigen::Vector2d(unit(rng) * half.x(), unit(rng) * half.y());
      const double f = b.Implicit(u);
      // Skip points within rounding of the boundary, where either answer is right.
      if (std::abs(f) < 1e-12) continue;
      const bool ref = ReferenceContains(c.type, c.d, u);
      ASSERT_EQ(b.Contains(u), ref) << Describe(c) << " u " << u.transpose() << " f " << f;
      ASSERT_EQ(f <= 0.0, ref);
      inside += ref;
      ++total;
    }
  }
  // Both sides are exercised.
  EXPECT_GT(inside, total / 5);
  EXPECT_LT(inside, 4 * total / 5);
}

TEST(Boundary, ContainsHonoursTheTolerance) {
  const Boundary rect = Boundary::Rectangle(0.2, 0.1);
  EXPECT_FALSE(rect.Contains({0.205, 0.0}));
  EXPECT_TRUE(rect.Contains({0.205, 0.0}, 0.01));
  EXPECT_TRUE(rect.Contains({0.2, 0.1}));  // a vertex is inside (Implicit = 0)
  const Boundary circle = Boundary::Circle(1.0);
  EXPECT_FALSE(circle.Contains({1.1, 0.0}));
  EXPECT_TRUE(circle.Contains({1.1, 0.0}, 0.25));  // 1.21 - 1 <= 0.25
  EXPECT_FALSE(circle.Contains({0.0, 0.0}, -1.5));
}

TEST(Boundary, PolygonImplicitIsTheLargestEdgeLineDistance) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const Case& c : RandomCases(rng, 50)) {
    if (c.type == BoundaryType::kCircle || c.type == BoundaryType::kEllipse) continue;
    const Boundary b = Make(c);
    const std::vector<Eigen::Vector2d> v = ReferenceVertices(c.type, c.d);
    const double s = Scale(c);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector2d u = s * Eigen::Vector2d(n(rng), n(rng));
      EXPECT_NEAR(b.Implicit(u), ReferenceEdgeDistance(v, u), 32 * kEps * s) << Describe(c);
    }
    // At the origin it is minus the inscribed radius.
    EXPECT_NEAR(b.Implicit(Eigen::Vector2d::Zero()), -b.InscribedRadius(), 16 * kEps * s);
  }
}

TEST(Boundary, ConicImplicitScalesQuadratically) {
  // Eq. 2: for a boundary point p, Implicit(s p) = s^2 - 1.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> scale(0.0, 3.0);
  for (const Case& c : RandomCases(rng, 50)) {
    if (c.type != BoundaryType::kCircle && c.type != BoundaryType::kEllipse) continue;
    const Boundary b = Make(c);
    for (const Eigen::Vector2d& p : DensePerimeter(c.type, c.d, 64)) {
      const double s = scale(rng);
      EXPECT_NEAR(b.Implicit(s * p), s * s - 1.0, 32 * kEps * (1.0 + s * s)) << Describe(c);
    }
  }
}

TEST(Boundary, VerticesAreCounterClockwiseConvexAndOnTheBoundary) {
  std::mt19937_64 rng(14);
  for (const Case& c : RandomCases(rng, 100)) {
    const Boundary b = Make(c);
    const std::vector<Eigen::Vector2d> v = b.Vertices();
    if (!b.IsPolygon()) {
      EXPECT_TRUE(v.empty());
      continue;
    }
    ASSERT_EQ(v.size(), 4u);
    const std::vector<Eigen::Vector2d> ref = ReferenceVertices(c.type, c.d);
    const double s = Scale(c);
    for (int i = 0; i < 4; ++i) {
      EXPECT_LT((v[i] - ref[i]).norm(), 4 * kEps * s) << Describe(c);
      // Every turn is to the left: ccw and strictly convex.
      const Eigen::Vector2d e0 = v[(i + 1) % 4] - v[i];
      const Eigen::Vector2d e1 = v[(i + 2) % 4] - v[(i + 1) % 4];
      EXPECT_GT(Cross(e0, e1), 0.0) << Describe(c) << " vertex " << i;
      EXPECT_NEAR(b.Implicit(v[i]), 0.0, 16 * kEps * s);
    }
  }
}

TEST(Boundary, AreaMatchesShoelaceAndMonteCarlo) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Case& c : RandomCases(rng, 12)) {
    const Boundary b = Make(c);
    if (b.IsPolygon()) {
      const std::vector<Eigen::Vector2d> v = ReferenceVertices(c.type, c.d);
      double shoelace = 0.0;
      for (int i = 0; i < 4; ++i) shoelace += 0.5 * Cross(v[i], v[(i + 1) % 4]);
      // Rounding in the shoelace terms is about eps * (vertex coordinate)^2.
      EXPECT_NEAR(b.Area(), shoelace, 64 * kEps * Scale(c) * Scale(c)) << Describe(c);
    }
    // Monte Carlo over the bounding box with the brute-force containment.
    const auto [lo, hi] = b.BoundingBox();
    const double box = (hi - lo).prod();
    const int n = 40000;
    int hits = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d u = lo + Eigen::Vector2d(unit(rng), unit(rng)).cwiseProduct(hi - lo);
      hits += ReferenceContains(c.type, c.d, u);
    }
    const double p = static_cast<double>(hits) / n;
    const double sigma = box * std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(b.Area(), p * box, 5 * sigma + 1e-12) << Describe(c);
  }
}

TEST(Boundary, BoundingBoxIsTightAroundDensePerimeter) {
  std::mt19937_64 rng(16);
  for (const Case& c : RandomCases(rng, 40)) {
    const Boundary b = Make(c);
    const auto [lo, hi] = b.BoundingBox();
    Eigen::Vector2d plo = Eigen::Vector2d::Constant(kInf);
    Eigen::Vector2d phi = -plo;
    for (const Eigen::Vector2d& p : DensePerimeter(c.type, c.d, 4000)) {
      plo = plo.cwiseMin(p);
      phi = phi.cwiseMax(p);
    }
    const double s = Scale(c);
    // Conics: the samples include the axis points (n divisible by 4); polygons: the vertices.
    EXPECT_LT((plo - lo).norm(), 16 * kEps * s) << Describe(c);
    EXPECT_LT((phi - hi).norm(), 16 * kEps * s) << Describe(c);
  }
}

TEST(Boundary, InscribedRadiusIsTheOriginToBoundaryDistance) {
  std::mt19937_64 rng(17);
  for (const Case& c : RandomCases(rng, 40)) {
    const Boundary b = Make(c);
    const double s = Scale(c);
    double ref = kInf;
    if (b.IsPolygon()) {
      // Exact distance from the origin to each edge segment.
      const std::vector<Eigen::Vector2d> v = ReferenceVertices(c.type, c.d);
      for (int i = 0; i < 4; ++i) {
        ref = std::min(ref, SegmentDistance(Eigen::Vector2d::Zero(), v[i], v[(i + 1) % 4]));
      }
      EXPECT_NEAR(b.InscribedRadius(), ref, 64 * kEps * s) << Describe(c);
    } else {
      for (const Eigen::Vector2d& p : DensePerimeter(c.type, c.d, 4000))
        ref = std::min(ref, p.norm());
      EXPECT_NEAR(b.InscribedRadius(), ref, 16 * kEps * s) << Describe(c);
    }
    // The inscribed circle is inside: points just within it are contained.
    for (int i = 0; i < 64; ++i) {
      const double a = 2 * M_PI * i / 64;
      EXPECT_TRUE(
          b.Contains((1 - 1e-9) * b.InscribedRadius() * Eigen::Vector2d(std::cos(a), std::sin(a))));
    }
  }
}

TEST(Boundary, CircumscribedRadiusIsTheFarthestBoundaryPoint) {
  std::mt19937_64 rng(18);
  for (const Case& c : RandomCases(rng, 40)) {
    const Boundary b = Make(c);
    double ref = 0.0;
    for (const Eigen::Vector2d& p : DensePerimeter(c.type, c.d, 4000))
      ref = std::max(ref, p.norm());
    EXPECT_NEAR(b.CircumscribedRadius(), ref, 16 * kEps * Scale(c)) << Describe(c);
  }
}

TEST(Boundary, SamplePerimeterGivesOrderedPointsOnTheBoundary) {
  std::mt19937_64 rng(19);
  for (const Case& c : RandomCases(rng, 20)) {
    const Boundary b = Make(c);
    for (int n : {3, 4, 5, 17, 100}) {
      const std::vector<Eigen::Vector2d> p = b.SamplePerimeter(n);
      ASSERT_EQ(p.size(), static_cast<std::size_t>(b.IsPolygon() ? std::max(n, 4) : n));
      const double s = Scale(c);
      double swept = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector2d& a = p[i];
        const Eigen::Vector2d& next = p[(i + 1) % p.size()];
        // On the boundary: dimensionless for conics, meters for polygons.
        EXPECT_NEAR(b.Implicit(a), 0.0, b.IsPolygon() ? 16 * kEps * s : 16 * kEps) << Describe(c);
        // Counter-clockwise about the origin, each step less than a half turn.
        EXPECT_GT(Cross(a, next), 0.0) << Describe(c) << " n " << n << " i " << i;
        swept += std::atan2(Cross(a, next), a.dot(next));
      }
      EXPECT_NEAR(swept, 2 * M_PI, 1e-9);  // exactly one turn
      if (b.IsPolygon()) {
        for (const Eigen::Vector2d& v : b.Vertices()) {
          const bool found =
              std::any_of(p.begin(), p.end(), [&](const Eigen::Vector2d& q) { return q == v; });
          EXPECT_TRUE(found) << Describe(c) << " n " << n;
        }
      } else {
        EXPECT_EQ(p[0], Eigen::Vector2d(c.d[0], 0.0));
      }
    }
  }
  EXPECT_THROW(Boundary::Circle(1.0).SamplePerimeter(2), std::invalid_argument);
}

// ---- Invalid parameters ----

void ExpectInvalid(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no std::invalid_argument; expected a message with " << parts[0];
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    for (const std::string& part : parts) EXPECT_NE(m.find(part), std::string::npos) << m;
  }
}

TEST(Boundary, EveryNonPositiveOrNonFiniteLengthThrowsNamingTheIndex) {
  const Case valid[] = {{BoundaryType::kCircle, {0.3}},
                        {BoundaryType::kEllipse, {0.3, 0.2}},
                        {BoundaryType::kRectangle, {0.3, 0.2}},
                        {BoundaryType::kQuad, {0.1, 0.2, 0.3, 0.4, 0.6}}};
  for (const Case& c : valid) {
    EXPECT_NO_THROW(Make(c));
    const std::size_t lengths = c.type == BoundaryType::kQuad ? 4 : c.d.size();
    for (std::size_t i = 0; i < lengths; ++i) {
      for (double bad : {0.0, -0.0, -0.1, -kInf, kInf, kNaN}) {
        Case b = c;
        b.d[i] = bad;
        ExpectInvalid([&] { Make(b); },
                      {"d[" + std::to_string(i) + "]", "must be a finite length > 0"});
        ExpectInvalid([&] { Boundary::FromParameters(b.type, b.d, "patches[7].d"); },
                      {"patches[7].d[" + std::to_string(i) + "]"});
      }
    }
  }
  // The named constructors validate too.
  ExpectInvalid([] { Boundary::Circle(0.0); }, {"d[0]"});
  ExpectInvalid([] { Boundary::Ellipse(0.1, -1.0); }, {"d[1]"});
  ExpectInvalid([] { Boundary::Rectangle(kNaN, 0.1); }, {"d[0]"});
  ExpectInvalid([] { Boundary::Quad(0.1, 0.1, 0.1, kInf, 0.5); }, {"d[3]"});
}

TEST(Boundary, QuadGammaOutsideTheOpenIntervalThrows) {
  for (double g :
       {0.0, -0.0, -0.3, M_PI / 2, std::nextafter(M_PI / 2, 4.0), 2.0, kNaN, kInf, -kInf}) {
    ExpectInvalid([&] { Boundary::Quad(0.1, 0.1, 0.1, 0.1, g); }, {"d[4]", "0 < gamma < pi/2"});
  }
  EXPECT_NO_THROW(Boundary::Quad(0.1, 0.1, 0.1, 0.1, 1e-9));
  EXPECT_NO_THROW(Boundary::Quad(0.1, 0.1, 0.1, 0.1, std::nextafter(M_PI / 2, 0.0)));
}

TEST(Boundary, WrongParameterCountThrows) {
  const std::vector<double> values = {0.1, 0.1, 0.1, 0.1, 0.5, 0.1};
  const std::pair<BoundaryType, std::size_t> expected[] = {{BoundaryType::kCircle, 1},
                                                           {BoundaryType::kEllipse, 2},
                                                           {BoundaryType::kRectangle, 2},
                                                           {BoundaryType::kQuad, 5}};
  for (const auto& [type, count] : expected) {
    for (std::size_t n = 0; n <= values.size(); ++n) {
      const std::span<const double> d(values.data(), n);
      if (n == count) {
        EXPECT_NO_THROW(Boundary::FromParameters(type, d));
        continue;
      }
      ExpectInvalid([&] { Boundary::FromParameters(type, d, "x.d"); },
                    {"x.d.size = " + std::to_string(n),
                     "takes " + std::to_string(count) + " values", std::string(ToString(type))});
    }
  }
}

}  // namespace
}  // namespace foothold
