#include "foothold/patch/ray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace foothold {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr auto& kAllTypes = kAllSurfaceTypes;

bool IsCap(SurfaceType s) { return s == SurfaceType::kSphere || s == SurfaceType::kCylinder; }
double CapK(const Patch& p) { return p.surface() == SurfaceType::kSphere ? p.k().x() : p.k().y(); }

// ---------------------------------------------------------------------------------------------
// Random patches.

double LogUniform(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> e(std::log10(lo), std::log10(hi));
  return std::pow(10.0, e(rng));
}

double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vector3d RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vector3d v;
  do {
    v = Vector3d(normal(rng), normal(rng), normal(rng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

Pose RandomPose(std::mt19937& rng) {
  return Pose(Uniform(rng, 0.0, M_PI) * RandomUnit(rng),
              Vector3d(Uniform(rng, -2, 2), Uniform(rng, -2, 2), Uniform(rng, -2, 2)));
}

// A random patch of type s: curvature magnitudes log-uniform over 0.01..100 1/m, both signs,
// boundary sizes from 0.1 to 2 length scales (1/|k|; the caps within their domain).
Patch RandomPatch(std::mt19937& rng, SurfaceType s) {
  const double sign = Uniform(rng, -1, 1) > 0 ? 1.0 : -1.0;
  auto m = [&] { return LogUniform(rng, 0.01, 100.0); };
  Vector2d k = Vector2d::Zero();
  switch (s) {
    case SurfaceType::kPlane:
      break;
    case SurfaceType::kEllipticParaboloid: {
      const double a = m();
      double b = m();
      while (b == a) b = m();
      k = sign * Vector2d(a, b);
      break;
    }
    case SurfaceType::kHyperbolicParaboloid:
      k = Vector2d(sign * m(), -sign * m());
      break;
    case SurfaceType::kCylindricParaboloid:
      k = Uniform(rng, -1, 1) > 0 ? Vector2d(sign * m(), 0.0) : Vector2d(0.0, sign * m());
      break;
    case SurfaceType::kCylinder:
      k = Vector2d(0.0, sign * m());
      break;
    default: {
      const double a = sign * m();
      k = Vector2d(a, a);
    }
  }
  const double kmax = k.cwiseAbs().maxCoeff();
  const double length = kmax > 0.0 ? 1.0 / kmax : Uniform(rng, 0.05, 2.0);
  auto size = [&](double hi) { return length * Uniform(rng, 0.1, hi); };
  Boundary boundary = Boundary::Circle(1.0);
  switch (s) {
    case SurfaceType::kPlane: {
      const int which = static_cast<int>(Uniform(rng, 0, 4));
      if (which == 0) boundary = Boundary::Circle(size(2));
      if (which == 1) boundary = Boundary::Ellipse(size(2), size(2));
      if (which == 2) boundary = Boundary::Rectangle(size(2), size(2));
      if (which >= 3) {
        boundary = Boundary::Quad(size(2), size(2), size(2), size(2), Uniform(rng, 0.1, 1.4));
      }
      break;
    }
    case SurfaceType::kEllipticParaboloid:
    case SurfaceType::kHyperbolicParaboloid:
      boundary = Boundary::Ellipse(size(2), size(2));
      break;
    case SurfaceType::kCylindricParaboloid:
      boundary = Boundary::Rectangle(size(2), size(2));
      break;
    case SurfaceType::kCylinder:
      boundary = Boundary::Rectangle(size(3), size(1));
      break;
    case SurfaceType::kCircularParaboloid:
      boundary = Boundary::Circle(size(2));
      break;
    case SurfaceType::kSphere:
      boundary = Boundary::Circle(size(1));
      break;
  }
  return Patch(s, k, boundary, RandomPose(rng));
}

// A point inside the boundary (rejection sampling in its bounding box).
Vector2d RandomInside(std::mt19937& rng, const Boundary& b) {
  const auto [lo, hi] = b.BoundingBox();
  Vector2d u;
  do {
    u = Vector2d(Uniform(rng, lo.x(), hi.x()), Uniform(rng, lo.y(), hi.y()));
  } while (!b.Contains(u));
  return u;
}

// ---------------------------------------------------------------------------------------------
// Reference: march along the ray in L, bisect every sign change of the surface's implicit
// function, and return the first root that is on the patch.

// Negative below the surface, positive above (paraboloids); for the caps the implicit form of
// the whole sphere or cylinder (the cap test follows).
double Implicit(const Patch& patch, const Vector3d& p) {
  const Vector2d& k = patch.k();
  switch (patch.surface()) {
    case SurfaceType::kSphere:
      return k.x() * p.squaredNorm() - 2.0 * p.z();
    case SurfaceType::kCylinder:
      return k.y() * (p.y() * p.y() + p.z() * p.z()) - 2.0 * p.z();
    default:
      return p.z() - 0.5 * (k.x() * p.x() * p.x() + k.y() * p.y() * p.y());
  }
}

bool OnPatch(const Patch& patch, const Vector3d& p) {
  if (!patch.boundary().Contains(p.head<2>())) return false;
  return !IsCap(patch.surface()) || CapK(patch) * p.z() <= 1.0;
}

// The patch lies in the ball of radius sqrt(Rc^2 + zmax^2) about the apex.
double BoundingRadius(const Patch& patch) {
  const double rc = patch.boundary().CircumscribedRadius();
  const double zmax = IsCap(patch.surface()) ? 1.0 / std::abs(CapK(patch))
                                             : 0.5 * patch.k().cwiseAbs().maxCoeff() * rc * rc;
  return 1.01 * std::hypot(rc, zmax) + 1e-9;
}

std::optional<double> MarchRay(const Patch& patch, const Vector3d& origin_W,
                               const Vector3d& direction_W, int steps = 20000) {
  const Vector3d o = patch.pose().ToLocal(origin_W);
  const Vector3d d = patch.pose().DirectionToLocal(direction_W.normalized());
  const double radius = BoundingRadius(patch);
  const double tc = -o.dot(d);
  const double miss2 = o.squaredNorm() - tc * tc;
  if (miss2 > radius * radius) return std::nullopt;
  const double w = std::sqrt(radius * radius - miss2);
  const double t0 = std::max(0.0, tc - w);
  const double t1 = tc + w;
  if (t1 < 0.0) return std::nullopt;
  auto f = [&](double t) { return Implicit(patch, o + t * d); };
  double ta = t0;
  double fa = f(ta);
  if (fa == 0.0 && OnPatch(patch, o + ta * d)) return ta;
  for (int i = 1; i <= steps; ++i) {
    const double tb = t0 + (t1 - t0) * i / steps;
    const double fb = f(tb);
    if ((fa < 0.0) != (fb < 0.0) || fb == 0.0) {
      double lo = ta;
      double hi = tb;
      const bool lo_negative = fa < 0.0;
      for (int j = 0; j < 200 && hi - lo > 0.0; ++j) {
        const double mid = 0.5 * (lo + hi);
        if (mid == lo || mid == hi) break;
        if ((f(mid) < 0.0) == lo_negative) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      const double root = 0.5 * (lo + hi);
      if (OnPatch(patch, o + root * d)) return root;
    }
    ta = tb;
    fa = fb;
  }
  return std::nullopt;
}

// The hit's own consistency: on the surface, inside the boundary, on the ray, unit normal.
void CheckHit(const Patch& patch, const Vector3d& origin_W, const Vector3d& direction_W,
              const RayHit& hit) {
  const Vector3d p_L = patch.pose().ToLocal(hit.p_W);
  const double scale = std::max(1.0, hit.range_m + origin_W.norm());
  EXPECT_GE(hit.range_m, 0.0);
  EXPECT_LE((origin_W + hit.range_m * direction_W.normalized() - hit.p_W).norm(), 1e-12 * scale);
  EXPECT_LE((p_L.head<2>() - hit.u_L).norm(), 1e-12 * scale);
  EXPECT_LE(std::abs(Implicit(patch, p_L)), 1e-11 * scale) << ToString(patch.surface());
  EXPECT_TRUE(patch.boundary().Contains(hit.u_L));
  EXPECT_NEAR(hit.n_W.norm(), 1.0, 1e-12);
  EXPECT_LE((hit.n_W - patch.NormalWorld(hit.u_L)).norm(), 1e-12);
}

TEST(IntersectRay, RaysAimedAtPatchPointsHitThemOrANearerPoint) {
  std::mt19937 rng(11);
  double max_gap = 0.0;
  double max_point = 0.0;
  int nearer = 0;
  int cases = 0;
  for (SurfaceType s : kAllTypes) {
    for (int i = 0; i < 300; ++i) {
      const Patch patch = RandomPatch(rng, s);
      const Vector2d u = RandomInside(rng, patch.boundary());
      const Vector3d target = patch.SurfacePointWorld(u);
      const Vector3d n = patch.NormalWorld(u);
      Vector3d d;
      do {
        d = RandomUnit(rng);
      } while (std::abs(d.dot(n)) < 0.1);  // not grazing (tested on its own)
      const double t0 = LogUniform(rng, 1e-3, 10.0);
      const Vector3d origin = target - t0 * d;
      const Vector3d direction = LogUniform(rng, 0.1, 10.0) * d;
      const std::optional<RayHit> hit = IntersectRay(patch, origin, direction);
      ++cases;
      ASSERT_TRUE(hit.has_value()) << ToString(s) << " t0 " << t0;
      CheckHit(patch, origin, direction, *hit);
      const double scale = std::max(1.0, t0);
      EXPECT_LE(hit->range_m, t0 + 1e-9 * scale);
      if (hit->range_m > t0 - 1e-9 * scale) {
        max_point = std::max(max_point, (hit->p_W - target).norm() / scale);
        EXPECT_LE((hit->p_W - target).norm(), 1e-9 * scale);
      } else {
        ++nearer;
      }
      const std::optional<double> march = MarchRay(patch, origin, direction);
      ASSERT_TRUE(march.has_value()) << ToString(s);
      EXPECT_NEAR(hit->range_m, *march, 1e-9 * scale) << ToString(s) << " t0 " << t0;
      max_gap = std::max(max_gap, std::abs(hit->range_m - *march) / scale);
    }
  }
  std::printf(
      "  %d rays (%d hit a nearer point first): max |t - t_march| = %.3g, max |p - target| "
      "= %.3g (over max(1 m, t))\n",
      cases, nearer, max_gap, max_point);
}

TEST(IntersectRay, RandomRaysAgreeWithMarching) {
  std::mt19937 rng(12);
  int hits = 0;
  int misses = 0;
  double max_gap = 0.0;
  for (SurfaceType s : kAllTypes) {
    for (int i = 0; i < 300; ++i) {
      const Patch patch = RandomPatch(rng, s);
      const double radius = BoundingRadius(patch);
      // From anywhere within 3 bounding radii, towards a point within one of the apex.
      const Vector3d origin = patch.apex_W() + 3.0 * radius * Uniform(rng, 0, 1) * RandomUnit(rng);
      const Vector3d aim = patch.apex_W() + radius * Uniform(rng, 0, 1) * RandomUnit(rng);
      if ((aim - origin).norm() < 1e-9) continue;
      const Vector3d direction = aim - origin;
      const std::optional<RayHit> hit = IntersectRay(patch, origin, direction);
      const std::optional<double> march = MarchRay(patch, origin, direction);
      ASSERT_EQ(hit.has_value(), march.has_value()) << ToString(s) << " " << i;
      if (!hit) {
        ++misses;
        continue;
      }
      ++hits;
      CheckHit(patch, origin, direction, *hit);
      const double scale = std::max(1.0, hit->range_m);
      EXPECT_NEAR(hit->range_m, *march, 1e-9 * scale) << ToString(s);
      max_gap = std::max(max_gap, std::abs(hit->range_m - *march) / scale);
    }
  }
  std::printf("  %d hits, %d misses: max |t - t_march| = %.3g (over max(1 m, t))\n", hits, misses,
              max_gap);
}

// A vertical line crosses a height field once, at its own u: outside the boundary (or outside
// the cap's domain) that is a miss, from above and from below.
TEST(IntersectRay, VerticalRaysOutsideTheBoundaryMiss) {
  std::mt19937 rng(13);
  for (SurfaceType s : kAllTypes) {
    for (int i = 0; i < 100; ++i) {
      const Patch patch = RandomPatch(rng, s);
      const auto [lo, hi] = patch.boundary().BoundingBox();
      Vector2d u;
      do {
        u = Vector2d(Uniform(rng, 2 * lo.x(), 2 * hi.x()), Uniform(rng, 2 * lo.y(), 2 * hi.y()));
      } while (patch.boundary().Contains(u));
      const double far = 10.0 * BoundingRadius(patch);
      const Vector3d up = patch.pose().DirectionToWorld(Vector3d::UnitZ());
      const Vector3d base = patch.pose().ToWorld(Vector3d(u.x(), u.y(), 0.0));
      EXPECT_FALSE(IntersectRay(patch, base + far * up, -up).has_value()) << ToString(s);
      EXPECT_FALSE(IntersectRay(patch, base - far * up, up).has_value()) << ToString(s);
      // Inside, the same rays hit at zl(u).
      const Vector2d v = RandomInside(rng, patch.boundary());
      const Vector3d on = patch.SurfacePointWorld(v);
      const std::optional<RayHit> down = IntersectRay(patch, on + far * up, -up);
      ASSERT_TRUE(down.has_value());
      EXPECT_LE((down->p_W - on).norm(), 1e-12 * far);
    }
  }
}

TEST(IntersectRay, ParallelAndInPlaneRaysOnAPlane) {
  const Patch plane(SurfaceType::kPlane, {0.0, 0.0}, Boundary::Circle(0.5), Pose());
  // Parallel above and below: no hit.
  EXPECT_FALSE(IntersectRay(plane, {-2.0, 0.0, 0.1}, {1.0, 0.0, 0.0}).has_value());
  EXPECT_FALSE(IntersectRay(plane, {-2.0, 0.0, -1e-300}, {1.0, 0.0, 0.0}).has_value());
  // In the plane: it enters the circle at x = -0.5.
  const std::optional<RayHit> in = IntersectRay(plane, {-2.0, 0.0, 0.0}, {3.0, 0.0, 0.0});
  ASSERT_TRUE(in.has_value());
  EXPECT_DOUBLE_EQ(in->range_m, 1.5);
  EXPECT_EQ(in->n_W, Vector3d::UnitZ());
  // Starting inside: at once. Missing the circle, or pointing away: no hit.
  EXPECT_EQ(IntersectRay(plane, {0.1, 0.2, 0.0}, {1.0, 1.0, 0.0})->range_m, 0.0);
  EXPECT_FALSE(IntersectRay(plane, {-2.0, 0.6, 0.0}, {1.0, 0.0, 0.0}).has_value());
  EXPECT_FALSE(IntersectRay(plane, {-2.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}).has_value());
  // The same for each polygon boundary (Cyrus-Beck entry).
  const Patch quad(SurfaceType::kPlane, {0.0, 0.0}, Boundary::Quad(1.0, 2.0, 1.0, 0.5, 0.6),
                   Pose());
  const std::vector<Vector2d> v = quad.boundary().Vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    // Aim at the middle of edge i from outside, in the plane.
    const Vector2d mid = 0.5 * (v[i] + v[(i + 1) % v.size()]);
    const Vector2d start = 3.0 * mid;
    const std::optional<RayHit> hit =
        IntersectRay(quad, {start.x(), start.y(), 0.0}, {-mid.x(), -mid.y(), 0.0});
    ASSERT_TRUE(hit.has_value()) << i;
    EXPECT_NEAR(hit->range_m, 2.0 * mid.norm(), 1e-12) << i;
  }
  const Patch rectangle(SurfaceType::kPlane, {0.0, 0.0}, Boundary::Rectangle(1.0, 0.5), Pose());
  EXPECT_NEAR(IntersectRay(rectangle, {3.0, 3.0, 0.0}, {-1.0, -1.0, 0.0})->range_m,
              std::sqrt(2.0) * 2.5, 1e-12);
  const Patch ellipse(SurfaceType::kPlane, {0.0, 0.0}, Boundary::Ellipse(1.0, 0.5), Pose());
  EXPECT_NEAR(IntersectRay(ellipse, {0.0, -3.0, 0.0}, {0.0, 1.0, 0.0})->range_m, 2.5, 1e-12);
}

// Rays along straight lines of the surface: a cylindric paraboloid's axis direction, a saddle's
// rulings x = +-y, and a cylinder's apex line.
TEST(IntersectRay, RaysAlongRulingsEnterTheBoundary) {
  const Patch cylindric(SurfaceType::kCylindricParaboloid, {0.0, 4.0},
                        Boundary::Rectangle(0.3, 0.2), Pose());
  const double y0 = 0.125;
  const double z0 = 0.5 * 4.0 * y0 * y0;  // exact in binary
  const std::optional<RayHit> along = IntersectRay(cylindric, {-1.0, y0, z0}, {1.0, 0.0, 0.0});
  ASSERT_TRUE(along.has_value());
  EXPECT_DOUBLE_EQ(along->range_m, 0.7);
  EXPECT_FALSE(IntersectRay(cylindric, {-1.0, y0, z0 + 1e-3}, {1.0, 0.0, 0.0}).has_value());
  EXPECT_FALSE(
      IntersectRay(cylindric, {-1.0, 0.25, 0.125}, {1.0, 0.0, 0.0}).has_value());  // |y| > dy

  const Patch saddle(SurfaceType::kHyperbolicParaboloid, {1.0, -1.0}, Boundary::Ellipse(0.5, 0.5),
                     Pose());
  const std::optional<RayHit> ruling = IntersectRay(saddle, {-1.0, -1.0, 0.0}, {1.0, 1.0, 0.0});
  ASSERT_TRUE(ruling.has_value());
  EXPECT_NEAR(ruling->range_m, std::sqrt(2.0) - 0.5, 1e-12);
  EXPECT_EQ(IntersectRay(saddle, {0.1, -0.1, 0.0}, {-1.0, 1.0, 0.0})->range_m, 0.0);

  const Patch cylinder(SurfaceType::kCylinder, {0.0, -2.0}, Boundary::Rectangle(1.0, 0.4), Pose());
  const std::optional<RayHit> apex_line = IntersectRay(cylinder, {5.0, 0.0, 0.0}, {-1.0, 0.0, 0.0});
  ASSERT_TRUE(apex_line.has_value());
  EXPECT_DOUBLE_EQ(apex_line->range_m, 4.0);
}

// Tangent rays: a double root, ill conditioned. On a dome the tangent line stays above the
// surface, so the ray may only touch it at about the tangent point; lifted off the surface it
// misses, lowered into it it hits close to the tangent point.
TEST(IntersectRay, GrazingRaysTouchOnlyNearTheTangentPoint) {
  // Exactly representable: the unit dome's apex, a = -1, b = 2, c = -1, discriminant 0.
  const Patch dome(SurfaceType::kSphere, {-1.0, -1.0}, Boundary::Circle(0.9), Pose());
  const std::optional<RayHit> apex = IntersectRay(dome, {-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  ASSERT_TRUE(apex.has_value());
  EXPECT_EQ(apex->range_m, 1.0);
  EXPECT_EQ(apex->p_W, Vector3d::Zero());

  std::mt19937 rng(14);
  int touched = 0;
  for (SurfaceType s : {SurfaceType::kEllipticParaboloid, SurfaceType::kCircularParaboloid,
                        SurfaceType::kSphere, SurfaceType::kCylinder}) {
    for (int i = 0; i < 200; ++i) {
      Patch patch = RandomPatch(rng, s);
      if (patch.k().maxCoeff() > 0.0) {  // make it a dome
        patch = Patch(s, -patch.k(), patch.boundary(), patch.pose());
      }
      const Vector2d u = RandomInside(rng, patch.boundary());
      const Vector3d p = patch.SurfacePointWorld(u);
      const Vector3d n = patch.NormalWorld(u);
      const Vector3d tangent = n.cross(RandomUnit(rng)).normalized();
      const double length = BoundingRadius(patch);
      const Vector3d origin = p - 2.0 * length * tangent;
      const double scale = std::max(1.0, 2.0 * length);
      const std::optional<RayHit> touch = IntersectRay(patch, origin, tangent);
      if (touch) {
        ++touched;
        EXPECT_LE((touch->p_W - p).norm(), 1e-6 * scale) << ToString(s);
      }
      const double lift = 1e-6 * length;
      EXPECT_FALSE(IntersectRay(patch, origin + lift * n, tangent).has_value()) << ToString(s);
      const std::optional<RayHit> into = IntersectRay(patch, origin - lift * n, tangent);
      const std::optional<double> march = MarchRay(patch, origin - lift * n, tangent, 200000);
      ASSERT_EQ(into.has_value(), march.has_value()) << ToString(s);
      if (into) {
        EXPECT_NEAR(into->range_m, *march, 1e-9 * scale) << ToString(s);
      }
    }
  }
  std::printf("  %d of 800 exactly tangent rays touched (the rest missed by rounding)\n", touched);
}

// Sphere: the ray meets the whole sphere twice; only the cap half counts.
TEST(IntersectRay, SphereRaysSkipTheFarHemisphere) {
  const Patch bowl(SurfaceType::kSphere, {1.0, 1.0}, Boundary::Circle(1.0), Pose());
  const double z = 1.0 - std::sqrt(0.96);
  // From above: the upper (far) hemisphere first, then the cap.
  const std::optional<RayHit> down = IntersectRay(bowl, {0.2, 0.0, 5.0}, {0.0, 0.0, -1.0});
  ASSERT_TRUE(down.has_value());
  EXPECT_NEAR(down->range_m, 5.0 - z, 1e-14);
  EXPECT_NEAR(down->p_W.z(), z, 1e-14);
  EXPECT_NEAR(down->n_W.dot(Vector3d(-0.2, 0.0, 1.0 - z)), 1.0, 1e-14);  // toward the centre
  // From below: the cap first.
  const std::optional<RayHit> up = IntersectRay(bowl, {0.2, 0.0, -5.0}, {0.0, 0.0, 1.0});
  ASSERT_TRUE(up.has_value());
  EXPECT_NEAR(up->range_m, 5.0 + z, 1e-14);
  // A horizontal ray above the rim plane crosses only the far hemisphere: no hit.
  EXPECT_FALSE(IntersectRay(bowl, {-3.0, 0.0, 1.5}, {1.0, 0.0, 0.0}).has_value());
  // Paraboloid, vertical ray: a = 0, one root.
  const Patch paraboloid(SurfaceType::kCircularParaboloid, {2.0, 2.0}, Boundary::Circle(1.0),
                         Pose());
  const std::optional<RayHit> vertical =
      IntersectRay(paraboloid, {0.5, 0.0, -3.0}, {0.0, 0.0, 2.0});
  ASSERT_TRUE(vertical.has_value());
  EXPECT_DOUBLE_EQ(vertical->range_m, 3.25);
}

TEST(IntersectRay, OriginOnTheSurfaceAndDirectionLength) {
  // An origin exactly on the surface (c = 0) hits at t = 0: a plane point, a sphere's apex.
  const Patch plane(SurfaceType::kPlane, {0.0, 0.0}, Boundary::Circle(1.0), Pose());
  EXPECT_EQ(IntersectRay(plane, {0.25, 0.5, 0.0}, {0.0, 0.3, -1.0})->range_m, 0.0);
  const Patch sphere(SurfaceType::kSphere, {2.0, 2.0}, Boundary::Circle(0.5), Pose());
  EXPECT_EQ(IntersectRay(sphere, Vector3d::Zero(), {0.0, 0.0, -1.0})->range_m, 0.0);
  EXPECT_EQ(IntersectRay(sphere, Vector3d::Zero(), {0.0, 1.0, 1.0})->range_m, 0.0);
  // (A surface point that is not exactly representable may round to either side, so its root
  // may come out as a tiny negative t: not a hit. Nothing to test there.)
  std::mt19937 rng(15);
  for (SurfaceType s : kAllTypes) {
    const Patch patch = RandomPatch(rng, s);
    const Vector2d u = RandomInside(rng, patch.boundary());
    const Vector3d p = patch.SurfacePointWorld(u);
    const Vector3d n = patch.NormalWorld(u);
    // The range is along the unit direction whatever the direction's length.
    const Vector3d origin = p + 0.7 * n;
    const std::optional<RayHit> a = IntersectRay(patch, origin, -n);
    const std::optional<RayHit> b = IntersectRay(patch, origin, -1e-3 * n);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->range_m, 0.7, 1e-12);
    EXPECT_NEAR(b->range_m, a->range_m, 1e-12);
  }
}

TEST(IntersectRay, BadInputThrowsNamingTheField) {
  const Patch patch(SurfaceType::kPlane, {0.0, 0.0}, Boundary::Circle(1.0), Pose());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto throws = [&](const Vector3d& o, const Vector3d& d, const std::string& text) {
    try {
      IntersectRay(patch, o, d);
      ADD_FAILURE() << "did not throw; expected " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  throws({0.0, 0.0, 1.0}, Vector3d::Zero(), "direction_W");
  throws({0.0, 0.0, 1.0}, {0.0, nan, -1.0}, "direction_W");
  throws({0.0, 0.0, 1.0}, {0.0, 0.0, -inf}, "direction_W");
  throws({nan, 0.0, 1.0}, {0.0, 0.0, -1.0}, "origin_W");
}

}  // namespace
}  // namespace foothold
