// Ray intersections of the scene primitives against brute force: march along random rays in
// 1 mm steps, watch the sign of an implicit function written here independently, bisect each
// sign change, and compare with the analytic first hit and its normal.
#include "foothold/scene/primitives.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "foothold/geometry/pose.h"

namespace foothold {
namespace {

constexpr double kStep = 1e-3;  // marching step (m)

/// A surface for the oracle: F < 0 inside (below), F = 0 on the surface; `in_domain` tells
/// whether a crossing at a point belongs to the surface (holes, the bowl's rim).
struct Oracle {
  std::function<double(const Eigen::Vector3d&)> F;
  std::function<bool(const Eigen::Vector3d&)> in_domain = [](const Eigen::Vector3d&) {
    return true;
  };
};

struct MarchHit {
  double t;
  Eigen::Vector3d point;
};

std::optional<MarchHit> March(const Oracle& oracle, const Ray& ray, double t_end) {
  const double speed = ray.direction_W.norm();
  const double dt = kStep / speed;
  double t0 = 1e-12;
  double f0 = oracle.F(ray.At(t0));
  for (double t1 = t0 + dt; t0 < t_end; t0 = t1, t1 += dt) {
    const double f1 = oracle.F(ray.At(t1));
    if ((f0 < 0.0) != (f1 < 0.0)) {
      double lo = t0, hi = t1;
      const bool lo_negative = f0 < 0.0;
      for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
        const double mid = 0.5 * (lo + hi);
        if ((oracle.F(ray.At(mid)) < 0.0) == lo_negative) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      const double t = 0.5 * (lo + hi);
      if (oracle.in_domain(ray.At(t))) return MarchHit{t, ray.At(t)};
    }
    f0 = f1;
  }
  return std::nullopt;
}

Eigen::Vector3d NumericalNormal(const Oracle& oracle, const Eigen::Vector3d& p) {
  const double h = 1e-7;
  Eigen::Vector3d g;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e(i) = h;
    g(i) = (oracle.F(p + e) - oracle.F(p - e)) / (2 * h);
  }
  return g.normalized();
}

struct Counts {
  int rays = 0;
  int hits = 0;
  int tangent_skips = 0;  // analytic hits the marcher stepped over (double crossing in 1 mm)
  int normal_checks = 0;
  int beyond_march = 0;
};

/// Casts `n` random rays at a shape centred near `center` with size `extent` and checks the
/// analytic intersection against the marcher.
template <typename Shape>
Counts CheckAgainstBruteForce(const Shape& shape, const Oracle& oracle,
                              const Eigen::Vector3d& center, double extent, int n,
                              std::uint32_t seed, bool allow_inside_origins = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto random_direction = [&] {
    Eigen::Vector3d v;
    do {
      v = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    } while (v.norm() < 0.1 || v.norm() > 1.0);
    return v.normalized();
  };
  Counts counts;
  for (int i = 0; i < n; ++i) {
    Ray ray;
    const int kind = i % 10;
    if (kind < 2 && allow_inside_origins) {
      ray.origin_W = center + 0.8 * extent * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    } else {
      ray.origin_W = center + extent * (1.5 + 2.0 * (unit(rng) + 1.0)) * random_direction();
    }
    const Eigen::Vector3d target =
        center + 1.3 * extent * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    ray.direction_W = (target - ray.origin_W).normalized();
    if (kind == 9) {  // axis-parallel components exercise the slab and cap special cases
      ray.direction_W(static_cast<int>(rng() % 3)) = 0.0;
      if (ray.direction_W.norm() == 0.0) ray.direction_W = Eigen::Vector3d::UnitX();
    }
    if (kind == 8) ray.direction_W *= 2.5;  // t must follow the direction's length
    const double t_end = ((ray.origin_W - center).norm() + 3.0 * extent) / ray.direction_W.norm();

    const std::optional<RayHit> analytic = Intersect(shape, ray);
    const std::optional<MarchHit> marched = March(oracle, ray, t_end);
    ++counts.rays;
    const double tolerance = 1e-9 / ray.direction_W.norm();
    if (marched) {
      // A sign change is a real crossing: the analytic hit must be it or an earlier one.
      EXPECT_TRUE(analytic) << "ray " << i << " missed a crossing at t = " << marched->t;
      if (!analytic) continue;
      EXPECT_LE(analytic->t, marched->t + tolerance) << "ray " << i;
    }
    if (analytic) {
      ++counts.hits;
      EXPECT_NEAR(oracle.F(analytic->point_W), 0.0, 1e-9) << "ray " << i;
      EXPECT_TRUE(oracle.in_domain(analytic->point_W)) << "ray " << i;
      EXPECT_NEAR((analytic->point_W - ray.At(analytic->t)).norm(), 0.0, 1e-12) << "ray " << i;
      EXPECT_NEAR(analytic->normal_W.norm(), 1.0, 1e-12);
      if (!marched && analytic->t > t_end) {
        ++counts.beyond_march;  // an unbounded surface hit farther than the marcher looks
      } else if (!marched || marched->t > analytic->t + kStep) {
        ++counts.tangent_skips;  // the marcher stepped over an entry and exit within one step
      } else {
        EXPECT_NEAR(analytic->t, marched->t, tolerance) << "ray " << i;
        const Eigen::Vector3d n = NumericalNormal(oracle, analytic->point_W);
        if (n.allFinite()) {
          ++counts.normal_checks;
          EXPECT_GT(n.dot(analytic->normal_W), 1.0 - 1e-6) << "ray " << i;
        }
      }
    }
  }
  std::cout << "rays " << counts.rays << ", hits " << counts.hits << ", compared with the marcher "
            << counts.hits - counts.tangent_skips - counts.beyond_march << " (normals "
            << counts.normal_checks << "), stepped over " << counts.tangent_skips
            << ", beyond the marcher " << counts.beyond_march << "\n";
  // Double crossings within 1 mm need a ray within about a micrometre of tangency: rare.
  EXPECT_LE(counts.tangent_skips, n / 500) << "rays the marcher and the analytic hit disagree on";
  return counts;
}

double Max3(double a, double b, double c) { return std::max(a, std::max(b, c)); }

TEST(ScenePrimitives, EllipsoidMatchesBruteForce) {
  const Ellipsoid ellipsoid(Pose(Eigen::Vector3d(0.3, -0.5, 0.9), Eigen::Vector3d(1, 2, -0.5)),
                            Eigen::Vector3d(0.3, 0.12, 0.2));
  Oracle oracle;
  oracle.F = [&](const Eigen::Vector3d& p) {
    return ellipsoid.pose().ToLocal(p).cwiseQuotient(ellipsoid.semi_axes_m()).squaredNorm() - 1.0;
  };
  const Counts counts =
      CheckAgainstBruteForce(ellipsoid, oracle, ellipsoid.pose().t(), 0.3, 4000, 1);
  EXPECT_GT(counts.hits, 600);
  EXPECT_GT(counts.normal_checks, 600);
}

TEST(ScenePrimitives, BallMatchesBruteForce) {
  const Ellipsoid ball(Pose(Eigen::Vector3d::Zero(), Eigen::Vector3d(-1, 0, 0.2)),
                       Eigen::Vector3d::Constant(0.1));
  Oracle oracle;
  oracle.F = [&](const Eigen::Vector3d& p) { return (p - ball.pose().t()).norm() - 0.1; };
  const Counts counts = CheckAgainstBruteForce(ball, oracle, ball.pose().t(), 0.1, 4000, 2);
  EXPECT_GT(counts.hits, 600);
}

TEST(ScenePrimitives, BoxMatchesBruteForce) {
  const Box box(Pose(Eigen::Vector3d(0.2, 0.1, 0.7), Eigen::Vector3d(0.5, 0, 0.1)),
                Eigen::Vector3d(0.3, 0.2, 0.05));
  Oracle oracle;
  oracle.F = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = box.pose().ToLocal(p).cwiseAbs() - box.half_extents_m();
    return Max3(q.x(), q.y(), q.z());
  };
  const Counts counts = CheckAgainstBruteForce(box, oracle, box.pose().t(), 0.3, 4000, 3);
  EXPECT_GT(counts.hits, 500);
  EXPECT_GT(counts.normal_checks, 500);
}

TEST(ScenePrimitives, AxisAlignedBoxMatchesBruteForce) {
  const Box box(Pose(), Eigen::Vector3d(0.2, 0.1, 0.3));
  Oracle oracle;
  oracle.F = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = p.cwiseAbs() - box.half_extents_m();
    return Max3(q.x(), q.y(), q.z());
  };
  const Counts counts = CheckAgainstBruteForce(box, oracle, Eigen::Vector3d::Zero(), 0.3, 4000, 4);
  EXPECT_GT(counts.hits, 500);
}

TEST(ScenePrimitives, CylinderMatchesBruteForce) {
  const Cylinder cylinder(Pose(Eigen::Vector3d(0.1, 0.2, 1.2), Eigen::Vector3d(1, 1, 0)), 0.07,
                          0.35);
  Oracle oracle;
  oracle.F = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = cylinder.pose().ToLocal(p);
    return std::max(std::hypot(q.y(), q.z()) - 0.07, std::abs(q.x()) - 0.35);
  };
  const Counts counts =
      CheckAgainstBruteForce(cylinder, oracle, cylinder.pose().t(), 0.35, 4000, 5);
  EXPECT_GT(counts.hits, 300);
  EXPECT_GT(counts.normal_checks, 300);
}

TEST(ScenePrimitives, GroundPlaneWithHolesMatchesBruteForce) {
  const GroundPlane ground(
      0.1, {Disc{Eigen::Vector2d(0.2, 0.0), 0.3}, Disc{Eigen::Vector2d(-0.5, 0.4), 0.1}});
  Oracle oracle;
  oracle.F = [](const Eigen::Vector3d& p) { return p.z() - 0.1; };
  oracle.in_domain = [](const Eigen::Vector3d& p) {
    return (p.head<2>() - Eigen::Vector2d(0.2, 0.0)).norm() >= 0.3 &&
           (p.head<2>() - Eigen::Vector2d(-0.5, 0.4)).norm() >= 0.1;
  };
  const Counts counts =
      CheckAgainstBruteForce(ground, oracle, Eigen::Vector3d(0, 0, 0.1), 0.6, 4000, 6, false);
  EXPECT_GT(counts.hits - counts.beyond_march, 1000);
}

TEST(ScenePrimitives, ParaboloidBowlMatchesBruteForce) {
  const ParaboloidBowl bowl(Eigen::Vector2d(1.0, 0.4), 0.05, 0.25, 0.06);
  Oracle oracle;
  oracle.F = [](const Eigen::Vector3d& p) {
    const double r2 = (p.head<2>() - Eigen::Vector2d(1.0, 0.4)).squaredNorm();
    return p.z() - (0.05 - 0.06 + 0.06 * r2 / (0.25 * 0.25));
  };
  oracle.in_domain = [](const Eigen::Vector3d& p) {
    return (p.head<2>() - Eigen::Vector2d(1.0, 0.4)).norm() <= 0.25;
  };
  const Counts counts =
      CheckAgainstBruteForce(bowl, oracle, Eigen::Vector3d(1.0, 0.4, 0.02), 0.25, 4000, 7, false);
  EXPECT_GT(counts.hits, 300);
  EXPECT_NEAR(bowl.curvature(), 2 * 0.06 / (0.25 * 0.25), 1e-15);
}

TEST(ScenePrimitives, BowlAndHoledGroundAreWatertight) {
  // Every downward ray meets the ground or the bowl sunk into its hole.
  const ParaboloidBowl bowl(Eigen::Vector2d(0.0, 0.0), 0.0, 0.25, 0.06);
  const GroundPlane ground(0.0, {Disc{Eigen::Vector2d::Zero(), 0.25}});
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const Ray ray{Eigen::Vector3d(unit(rng), unit(rng), 1.0 + unit(rng) * 0.5),
                  Eigen::Vector3d(unit(rng), unit(rng), -0.05 - std::abs(unit(rng)))};
    const std::optional<RayHit> a = Intersect(ground, ray);
    const std::optional<RayHit> b = Intersect(bowl, ray);
    ASSERT_TRUE(a || b) << "ray " << i << " fell through";
  }
}

TEST(ScenePrimitives, RayFromInsideASolidReturnsItsExit) {
  const Box box(Pose(), Eigen::Vector3d(1.0, 2.0, 3.0));
  const std::optional<RayHit> hit = Intersect(box, Ray{Eigen::Vector3d::Zero(), {0, 1, 0}});
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 2.0);
  EXPECT_TRUE(hit->normal_W.isApprox(Eigen::Vector3d::UnitY()));
  const Ellipsoid ball(Pose(), Eigen::Vector3d::Constant(0.5));
  const std::optional<RayHit> exit = Intersect(ball, Ray{Eigen::Vector3d::Zero(), {0, 0, -2}});
  ASSERT_TRUE(exit);
  EXPECT_DOUBLE_EQ(exit->t, 0.25);
  EXPECT_TRUE(exit->normal_W.isApprox(-Eigen::Vector3d::UnitZ()));
}

TEST(ScenePrimitives, TMinSkipsEarlierHits) {
  const Ellipsoid ball(Pose(), Eigen::Vector3d::Constant(1.0));
  const Ray ray{Eigen::Vector3d(-3, 0, 0), Eigen::Vector3d::UnitX()};
  EXPECT_DOUBLE_EQ(Intersect(ball, ray)->t, 2.0);
  EXPECT_DOUBLE_EQ(Intersect(ball, ray, 2.5)->t, 4.0);
  EXPECT_FALSE(Intersect(ball, ray, 4.5));
  // Pointing away.
  EXPECT_FALSE(Intersect(ball, Ray{Eigen::Vector3d(-3, 0, 0), -Eigen::Vector3d::UnitX()}));
}

TEST(ScenePrimitives, TypeNames) {
  EXPECT_EQ(TypeName(Primitive(GroundPlane())), "ground_plane");
  EXPECT_EQ(TypeName(Primitive(Ellipsoid(Pose(), Eigen::Vector3d::Ones()))), "ellipsoid");
  EXPECT_EQ(TypeName(Primitive(Box(Pose(), Eigen::Vector3d::Ones()))), "box");
  EXPECT_EQ(TypeName(Primitive(Cylinder(Pose(), 1, 1))), "cylinder");
  EXPECT_EQ(TypeName(Primitive(ParaboloidBowl(Eigen::Vector2d::Zero(), 0, 1, 1))),
            "paraboloid_bowl");
}

TEST(ScenePrimitives, BadShapesThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(GroundPlane{nan}, std::invalid_argument);
  EXPECT_THROW(GroundPlane(0, {Disc{Eigen::Vector2d::Zero(), 0.0}}), std::invalid_argument);
  EXPECT_THROW(GroundPlane(0, {Disc{Eigen::Vector2d(nan, 0), 1.0}}), std::invalid_argument);
  EXPECT_THROW(Ellipsoid(Pose(), Eigen::Vector3d(1, 0, 1)), std::invalid_argument);
  EXPECT_THROW(Ellipsoid(Pose(), Eigen::Vector3d(1, nan, 1)), std::invalid_argument);
  EXPECT_THROW(Box(Pose(), Eigen::Vector3d(1, 1, -1)), std::invalid_argument);
  EXPECT_THROW(Cylinder(Pose(), 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Cylinder(Pose(), 1.0, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  EXPECT_THROW(ParaboloidBowl(Eigen::Vector2d::Zero(), 0, 1, 0), std::invalid_argument);
  EXPECT_THROW(ParaboloidBowl(Eigen::Vector2d::Zero(), nan, 1, 1), std::invalid_argument);
  try {
    Box(Pose(), Eigen::Vector3d(1, 1, -1));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Box.half_extents_m"), std::string::npos) << e.what();
  }
}

TEST(ScenePrimitives, BadRaysThrow) {
  const Box box(Pose(), Eigen::Vector3d::Ones());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Intersect(box, Ray{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}),
               std::invalid_argument);
  EXPECT_THROW(Intersect(box, Ray{Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d::UnitX()}),
               std::invalid_argument);
  EXPECT_THROW(Intersect(GroundPlane(), Ray{Eigen::Vector3d::Zero(), Eigen::Vector3d(0, nan, 1)}),
               std::invalid_argument);
}

}  // namespace
}  // namespace foothold
