#include "foothold/patch/patch.h"

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "support/random_patch.h"

namespace foothold {
namespace {

using test::AllPatchCombos;
using test::PatchCombo;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr auto& kSurfaces = kAllSurfaceTypes;
constexpr auto& kBoundaries = kAllBoundaryTypes;

void ExpectInvalid(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no std::invalid_argument; expected a message with \"" << parts[0] << "\"";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    for (const std::string& part : parts) EXPECT_NE(m.find(part), std::string::npos) << m;
  }
}

// A valid boundary of each type (sized so that the curvatures used below fit).
Boundary SomeBoundary(BoundaryType type) {
  switch (type) {
    case BoundaryType::kCircle:
      return Boundary::Circle(0.2);
    case BoundaryType::kEllipse:
      return Boundary::Ellipse(0.2, 0.1);
    case BoundaryType::kRectangle:
      return Boundary::Rectangle(0.2, 0.1);
    case BoundaryType::kQuad:
      return Boundary::Quad(0.1, 0.2, 0.15, 0.12, 0.7);
  }
  return Boundary::Circle(0.2);
}

// Valid internal curvatures (kx, ky) for each surface.
Eigen::Vector2d SomeCurvatures(SurfaceType s) {
  switch (s) {
    case SurfaceType::kPlane:
      return {0, 0};
    case SurfaceType::kEllipticParaboloid:
      return {2, 3};
    case SurfaceType::kHyperbolicParaboloid:
      return {2, -3};
    case SurfaceType::kCylindricParaboloid:
      return {0, 3};
    case SurfaceType::kCircularParaboloid:
      return {3, 3};
    case SurfaceType::kSphere:
      return {-3, -3};
    case SurfaceType::kCylinder:
      return {0, 3};
  }
  return {0, 0};
}

// Random points u inside the patch's boundary and, for spheres and cylinders, with |k| |u| <= 0.95
// (away from the rim, where the gradient is infinite).
std::vector<Eigen::Vector2d> InteriorPoints(const Patch& p, int n, std::mt19937_64& rng) {
  const auto [lo, hi] = p.boundary().BoundingBox();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector2d> out;
  while (static_cast<int>(out.size()) < n) {
    const Eigen::Vector2d u = lo + Eigen::Vector2d(unit(rng), unit(rng)).cwiseProduct(hi - lo);
    if (!p.boundary().Contains(u)) continue;
    if (p.surface() == SurfaceType::kSphere && std::abs(p.k().x()) * u.norm() > 0.95) continue;
    if (p.surface() == SurfaceType::kCylinder && std::abs(p.k().y() * u.y()) > 0.95) continue;
    out.push_back(u);
  }
  return out;
}

TEST(Patch, SurfaceNamesRoundTripAndClassify) {
  for (SurfaceType s : kSurfaces) EXPECT_EQ(SurfaceTypeFromString(ToString(s)), s);
  EXPECT_EQ(ToString(SurfaceType::kCylindricParaboloid), "cylindric_paraboloid");
  ExpectInvalid([] { SurfaceTypeFromString("torus", "patches[1].surface"); },
                {"patches[1].surface", "\"torus\"", "must be one of plane"});
  for (SurfaceType s : kSurfaces) {
    EXPECT_EQ(IsParaboloid(s), s != SurfaceType::kSphere && s != SurfaceType::kCylinder);
  }
}

TEST(Patch, AllowedBoundariesAreExactlyTheTenCombos) {
  int allowed = 0;
  for (SurfaceType s : kSurfaces) {
    for (BoundaryType b : kBoundaries) {
      bool listed = false;
      for (const PatchCombo& c : AllPatchCombos()) listed |= c.surface == s && c.boundary == b;
      EXPECT_EQ(IsAllowedBoundary(s, b), listed) << ToString(s) << " " << ToString(b);
      allowed += IsAllowedBoundary(s, b);
    }
  }
  EXPECT_EQ(allowed, 10);
}

TEST(Patch, EveryComboConstructsAndKeepsItsParameters) {
  for (const PatchCombo& c : AllPatchCombos()) {
    const Boundary b = SomeBoundary(c.boundary);
    const Pose X(Eigen::Vector3d(0.1, 0.2, -0.3), Eigen::Vector3d(1, 2, 3));
    const Eigen::Vector2d k = SomeCurvatures(c.surface);
    const Patch p(c.surface, k, b, X);
    EXPECT_EQ(p.surface(), c.surface);
    EXPECT_EQ(p.k(), k);
    EXPECT_EQ(p.boundary(), b);
    EXPECT_EQ(p.pose().r(), X.r());
    EXPECT_EQ(p.pose().t(), X.t());
    EXPECT_EQ(p.apex_W(), X.t());
    EXPECT_EQ(p.apex_normal_W(), X.R().col(2));
    // The JSON curvature form round trips through FromCurvatureList.
    const std::vector<double> list = p.CurvatureList();
    EXPECT_EQ(list.size(), IsParaboloid(c.surface) ? 2u : 1u);
    const Patch q = Patch::FromCurvatureList(c.surface, list, b, X);
    EXPECT_EQ(q.k(), p.k());
  }
  // Both forms of the cylindric paraboloid.
  const Boundary rect = Boundary::Rectangle(0.2, 0.1);
  EXPECT_NO_THROW(Patch(SurfaceType::kCylindricParaboloid, {4, 0}, rect, Pose()));
  EXPECT_NO_THROW(Patch(SurfaceType::kCylindricParaboloid, {0, -4}, rect, Pose()));
  // The JSON form of a sphere and a cylinder: one curvature.
  const double ks[] = {-2.0};
  EXPECT_EQ(Patch::FromCurvatureList(SurfaceType::kSphere, ks, Boundary::Circle(0.2), Pose()).k(),
            Eigen::Vector2d(-2, -2));
  EXPECT_EQ(Patch::FromCurvatureList(SurfaceType::kCylinder, ks, rect, Pose()).k(),
            Eigen::Vector2d(0, -2));
  // Tiny curvatures whose product underflows still have signs.
  EXPECT_NO_THROW(
      Patch(SurfaceType::kEllipticParaboloid, {1e-200, 2e-200}, Boundary::Ellipse(1, 1), Pose()));
  EXPECT_NO_THROW(Patch(SurfaceType::kHyperbolicParaboloid, {1e-200, -2e-200},
                        Boundary::Ellipse(1, 1), Pose()));
}

TEST(Patch, NonFiniteCurvatureThrowsNamingTheIndex) {
  for (const PatchCombo& c : AllPatchCombos()) {
    for (double bad : {kNaN, kInf, -kInf}) {
      for (int i = 0; i < 2; ++i) {
        Eigen::Vector2d k = SomeCurvatures(c.surface);
        k(i) = bad;
        ExpectInvalid([&] { Patch(c.surface, k, SomeBoundary(c.boundary), Pose()); },
                      {"k[" + std::to_string(i) + "]", "must be finite"});
      }
      if (!IsParaboloid(c.surface)) {
        const double list[] = {bad};
        ExpectInvalid(
            [&] { Patch::FromCurvatureList(c.surface, list, SomeBoundary(c.boundary), Pose()); },
            {"k[0]", "must be finite"});
      }
    }
  }
}

TEST(Patch, CurvaturesInconsistentWithTheTypeThrow) {
  struct Bad {
    SurfaceType s;
    Eigen::Vector2d k;
    std::string rule;
  };
  const Bad cases[] = {
      {SurfaceType::kPlane, {1, 0}, "a plane has k = [0, 0]"},
      {SurfaceType::kPlane, {0, -1}, "a plane has k = [0, 0]"},
      {SurfaceType::kEllipticParaboloid, {2, 2}, "elliptic paraboloid"},
      {SurfaceType::kEllipticParaboloid, {2, -3}, "elliptic paraboloid"},
      {SurfaceType::kEllipticParaboloid, {0, 3}, "elliptic paraboloid"},
      {SurfaceType::kEllipticParaboloid, {0, 0}, "elliptic paraboloid"},
      {SurfaceType::kHyperbolicParaboloid, {2, 3}, "hyperbolic paraboloid"},
      {SurfaceType::kHyperbolicParaboloid, {-2, -3}, "hyperbolic paraboloid"},
      {SurfaceType::kHyperbolicParaboloid, {0, -3}, "hyperbolic paraboloid"},
      {SurfaceType::kCylindricParaboloid, {0, 0}, "exactly one zero curvature"},
      {SurfaceType::kCylindricParaboloid, {1, 2}, "exactly one zero curvature"},
      {SurfaceType::kCircularParaboloid, {1, 2}, "kx = ky != 0"},
      {SurfaceType::kCircularParaboloid, {0, 0}, "kx = ky != 0"},
      {SurfaceType::kSphere, {0, 0}, "sphere"},
      {SurfaceType::kSphere, {1, 2}, "sphere"},
      {SurfaceType::kCylinder, {0, 0}, "cylinder"},
      {SurfaceType::kCylinder, {2, 0}, "cylinder"},
      {SurfaceType::kCylinder, {1, 2}, "cylinder"},
  };
  for (const Bad& c : cases) {
    const BoundaryType b =
        c.s == SurfaceType::kPlane ? BoundaryType::kCircle
        : c.s == SurfaceType::kEllipticParaboloid || c.s == SurfaceType::kHyperbolicParaboloid
            ? BoundaryType::kEllipse
        : c.s == SurfaceType::kCylindricParaboloid || c.s == SurfaceType::kCylinder
            ? BoundaryType::kRectangle
            : BoundaryType::kCircle;
    ExpectInvalid(
        [&] { Patch(c.s, c.k, SomeBoundary(b), Pose()); },
        {"k = [" + internal::ToText(c.k.x()) + ", " + internal::ToText(c.k.y()) + "]", c.rule});
  }
  // The JSON form of a sphere and a cylinder: zero curvature, wrong count.
  const double zero[] = {0.0};
  ExpectInvalid(
      [&] { Patch::FromCurvatureList(SurfaceType::kSphere, zero, Boundary::Circle(0.1), Pose()); },
      {"k", "sphere"});
  const double two[] = {1.0, 2.0};
  ExpectInvalid(
      [&] {
        Patch::FromCurvatureList(SurfaceType::kCylinder, two, Boundary::Rectangle(0.1, 0.1),
                                 Pose());
      },
      {"k.size = 2", "takes 1 curvature"});
  const double one[] = {1.0};
  ExpectInvalid(
      [&] {
        Patch::FromCurvatureList(SurfaceType::kEllipticParaboloid, one, Boundary::Ellipse(0.1, 0.1),
                                 Pose());
      },
      {"k.size = 1", "takes 2 curvatures"});
  ExpectInvalid(
      [&] { Patch::FromCurvatureList(SurfaceType::kPlane, {}, Boundary::Circle(0.1), Pose()); },
      {"k.size = 0"});
}

TEST(Patch, DisallowedBoundariesThrow) {
  int tried = 0;
  for (SurfaceType s : kSurfaces) {
    for (BoundaryType b : kBoundaries) {
      if (IsAllowedBoundary(s, b)) continue;
      ++tried;
      ExpectInvalid([&] { Patch(s, SomeCurvatures(s), SomeBoundary(b), Pose()); },
                    {"boundary = " + std::string(ToString(b)),
                     "a " + std::string(ToString(s)) + " patch cannot have this boundary"});
    }
  }
  EXPECT_EQ(tried, 18);
}

TEST(Patch, SphereAndCylinderMustExistOverTheBoundary) {
  // |k| d = 1 exactly: the full hemisphere / half-cylinder is accepted.
  EXPECT_NO_THROW(Patch(SurfaceType::kSphere, {4, 4}, Boundary::Circle(0.25), Pose()));
  EXPECT_NO_THROW(Patch(SurfaceType::kSphere, {-4, -4}, Boundary::Circle(0.25), Pose()));
  EXPECT_NO_THROW(Patch(SurfaceType::kCylinder, {0, -2}, Boundary::Rectangle(3.0, 0.5), Pose()));
  // The axis direction (dx) is unconstrained; dy is.
  const double above = std::nextafter(4.0, 5.0);
  ExpectInvalid(
      [&] {
        Patch(SurfaceType::kSphere, {above, above}, Boundary::Circle(0.25), Pose());
      },
      {"|k| d", "|k| r <= 1"});
  ExpectInvalid(
      [&] {
        Patch(SurfaceType::kSphere, {-5, -5}, Boundary::Circle(0.25), Pose());
      },
      {"|k| d = 1.25", "|k| r <= 1"});
  ExpectInvalid(
      [&] {
        Patch(SurfaceType::kCylinder, {0, 2.5}, Boundary::Rectangle(0.1, 0.5), Pose());
      },
      {"|k| d[1] = 1.25", "|k| dy <= 1"});
  ExpectInvalid(
      [&] {
        Patch(SurfaceType::kCylinder, {0, -std::nextafter(2.0, 3.0)}, Boundary::Rectangle(0.1, 0.5),
              Pose());
      },
      {"|k| d[1]"});
}

TEST(Patch, HeightMatchesTheDefiningEquations) {
  std::mt19937_64 rng(21);
  for (const Patch& p : test::RandomPatches(20, rng)) {
    const double kx = p.k().x();
    const double ky = p.k().y();
    for (const Eigen::Vector2d& u : InteriorPoints(p, 50, rng)) {
      const double z = p.Height(u);
      const Eigen::Vector3d q = p.SurfacePointLocal(u);
      EXPECT_EQ(q.head<2>(), u);
      EXPECT_EQ(q.z(), z);
      if (p.surface() == SurfaceType::kSphere) {
        // On the sphere of radius 1/|k| centred at (0, 0, 1/k), on the apex's side (Eq. 5).
        const Eigen::Vector3d c(0, 0, 1 / kx);
        EXPECT_NEAR((q - c).norm(), 1 / std::abs(kx), 1e-14 / std::abs(kx));
        EXPECT_LE(std::abs(z), 1 / std::abs(kx));
        EXPECT_GE(z * kx, 0.0);
      } else if (p.surface() == SurfaceType::kCylinder) {
        // On the cylinder of radius 1/|k| about the line y = 0, z = 1/k (Eq. 6).
        EXPECT_NEAR(std::hypot(q.y(), q.z() - 1 / ky), 1 / std::abs(ky), 1e-14 / std::abs(ky));
        EXPECT_GE(z * ky, 0.0);
      } else {
        // Eq. 1.
        EXPECT_NEAR(z, 0.5 * (kx * u.x() * u.x() + ky * u.y() * u.y()),
                    4 * kEps * (std::abs(z) + 1e-3));
      }
    }
    EXPECT_EQ(p.Height(Eigen::Vector2d::Zero()), 0.0);
    EXPECT_EQ(p.NormalLocal(Eigen::Vector2d::Zero()), Eigen::Vector3d::UnitZ());
  }
}

TEST(Patch, GradientAndNormalMatchFiniteDifferences) {
  std::mt19937_64 rng(22);
  for (const Patch& p : test::RandomPatches(20, rng)) {
    const double scale = p.boundary().CircumscribedRadius();
    const double h = 1e-5 * scale;
    for (const Eigen::Vector2d& u : InteriorPoints(p, 40, rng)) {
      const Eigen::Vector2d ex(h, 0);
      const Eigen::Vector2d ey(0, h);
      const Eigen::Vector2d fd((p.Height(u + ex) - p.Height(u - ex)) / (2 * h),
                               (p.Height(u + ey) - p.Height(u - ey)) / (2 * h));
      const Eigen::Vector2d g = p.HeightGradient(u);
      EXPECT_LT((g - fd).norm(), 1e-6 * (1.0 + g.norm()))
          << ToString(p.surface()) << " u " << u.transpose() << " g " << g.transpose();
      // The normal is the unit vector along (-grad zl, 1).
      const Eigen::Vector3d n = p.NormalLocal(u);
      EXPECT_NEAR(n.norm(), 1.0, 8 * kEps);
      EXPECT_GT(n.z(), 0.0);
      const Eigen::Vector3d tx =
          (p.SurfacePointLocal(u + ex) - p.SurfacePointLocal(u - ex)) / (2 * h);
      const Eigen::Vector3d ty =
          (p.SurfacePointLocal(u + ey) - p.SurfacePointLocal(u - ey)) / (2 * h);
      EXPECT_LT(std::abs(n.dot(tx.normalized())), 1e-6) << ToString(p.surface());
      EXPECT_LT(std::abs(n.dot(ty.normalized())), 1e-6) << ToString(p.surface());
    }
  }
}

TEST(Patch, WorldPointsAndNormalsFollowThePose) {
  std::mt19937_64 rng(23);
  for (const Patch& p : test::RandomPatches(20, rng)) {
    const Pose& X = p.pose();
    const double h = 1e-5 * p.boundary().CircumscribedRadius();
    for (const Eigen::Vector2d& u : InteriorPoints(p, 30, rng)) {
      const Eigen::Vector3d p_W = p.SurfacePointWorld(u);
      EXPECT_LT((p_W - X.ToWorld(p.SurfacePointLocal(u))).norm(), 4 * kEps * (1 + p_W.norm()));
      EXPECT_LT((X.ToLocal(p_W) - p.SurfacePointLocal(u)).norm(), 32 * kEps * (1 + p_W.norm()));
      const Eigen::Vector3d n_W = p.NormalWorld(u);
      EXPECT_LT((n_W - X.R() * p.NormalLocal(u)).norm(), 4 * kEps);
      EXPECT_NEAR(n_W.norm(), 1.0, 16 * kEps);
      // Orthogonal to the world-frame tangents.
      const Eigen::Vector3d tx = p.SurfacePointWorld(u + Eigen::Vector2d(h, 0)) -
                                 p.SurfacePointWorld(u - Eigen::Vector2d(h, 0));
      const Eigen::Vector3d ty = p.SurfacePointWorld(u + Eigen::Vector2d(0, h)) -
                                 p.SurfacePointWorld(u - Eigen::Vector2d(0, h));
      EXPECT_LT(std::abs(n_W.dot(tx.normalized())), 1e-6);
      EXPECT_LT(std::abs(n_W.dot(ty.normalized())), 1e-6);
    }
    EXPECT_EQ(p.SurfacePointWorld(Eigen::Vector2d::Zero()), p.apex_W());
    EXPECT_LT((p.NormalWorld(Eigen::Vector2d::Zero()) - p.apex_normal_W()).norm(), 4 * kEps);
  }
}

TEST(Patch, CurvatureSignIsConcavePositive) {
  // Positive curvature bends toward +z (a bowl, opening toward the sensor), negative away.
  const Eigen::Vector2d u(0.05, 0.03);
  for (double k : {3.0, -3.0}) {
    const Patch sphere(SurfaceType::kSphere, {k, k}, Boundary::Circle(0.1), Pose());
    const Patch bowl(SurfaceType::kCircularParaboloid, {k, k}, Boundary::Circle(0.1), Pose());
    EXPECT_GT(sphere.Height(u) * k, 0.0);
    EXPECT_GT(bowl.Height(u) * k, 0.0);
    // The paraboloid osculates the sphere at the apex: same second-order behaviour.
    const Eigen::Vector2d tiny = 1e-4 * u;
    EXPECT_NEAR(sphere.Height(tiny) / bowl.Height(tiny), 1.0, 1e-7);
  }
}

TEST(Patch, RimOfAFullHemisphereAndHalfCylinder) {
  // |k| d = 1: points on the boundary are on the rim, height 1/k, within rounding of it.
  for (double k : {4.0, -4.0, 1.0 / 0.3}) {
    const double r = 1.0 / std::abs(k);
    if (std::abs(k) * r > 1.0) continue;
    const Patch sphere(SurfaceType::kSphere, {k, k}, Boundary::Circle(r), Pose());
    for (const Eigen::Vector2d& u : sphere.boundary().SamplePerimeter(97)) {
      const double z = sphere.Height(u);
      ASSERT_TRUE(std::isfinite(z)) << u.transpose();
      // Near the rim z = (1 - sqrt(w))/k with w ~ eps: about sqrt(eps)/|k| of rounding.
      EXPECT_NEAR(z, 1 / k, 1e-7 / std::abs(k));
      const Eigen::Vector3d n = sphere.NormalLocal(u);
      EXPECT_TRUE(n.allFinite());
      EXPECT_NEAR(n.z(), 0.0, 1e-7);
    }
    // Clearly outside the domain: NaN.
    EXPECT_TRUE(std::isnan(sphere.Height(Eigen::Vector2d(1.001 * r, 0.0))));
    EXPECT_TRUE(std::isnan(sphere.HeightGradient(Eigen::Vector2d(1.001 * r, 0.0)).x()));
    const Patch cyl(SurfaceType::kCylinder, {0, k}, Boundary::Rectangle(0.7, r), Pose());
    for (const Eigen::Vector2d& u : cyl.boundary().SamplePerimeter(97)) {
      ASSERT_TRUE(std::isfinite(cyl.Height(u))) << u.transpose();
      EXPECT_LE(std::abs(cyl.Height(u)), 1 / std::abs(k));
    }
    EXPECT_NEAR(cyl.Height(Eigen::Vector2d(0.3, r)), 1 / k, 1e-7 / std::abs(k));
    EXPECT_TRUE(std::isnan(cyl.Height(Eigen::Vector2d(0.0, 1.001 * r))));
  }
}

}  // namespace
}  // namespace foothold
