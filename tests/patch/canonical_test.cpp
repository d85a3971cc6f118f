#include "foothold/patch/canonical.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "support/random_patch.h"

namespace foothold {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// u' = (y, -x): local coordinates in the frame turned by +90 deg about z.
Eigen::Vector2d Turn(const Eigen::Vector2d& u) { return {u.y(), -u.x()}; }

// Interior (random, inside the boundary) and perimeter points of a patch, in local u.
std::vector<Eigen::Vector2d> PatchPoints(const Patch& p, std::mt19937_64& rng) {
  std::vector<Eigen::Vector2d> out = p.boundary().SamplePerimeter(64);
  const auto [lo, hi] = p.boundary().BoundingBox();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  while (out.size() < 200) {
    const Eigen::Vector2d u = lo + Eigen::Vector2d(unit(rng), unit(rng)).cwiseProduct(hi - lo);
    if (p.boundary().Contains(u)) out.push_back(u);
  }
  return out;
}

void ExpectSameBoundary(const Boundary& b, const Boundary& turned, std::mt19937_64& rng) {
  const auto [lo, hi] = b.BoundingBox();
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const Eigen::Vector2d half = 0.5 * (hi - lo);
  std::uniform_real_distribution<double> unit(-1.5, 1.5);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector2d u = mid + Eigen::Vector2d(unit(rng) * half.x(), unit(rng) * half.y());
    // Both implicit functions are invariant under the turn (Eq. 2 in the swapped radii; Eq. 4
    // distances are rigid-motion invariant).
    EXPECT_NEAR(turned.Implicit(Turn(u)), b.Implicit(u),
                64 * kEps * (1.0 + std::abs(b.Implicit(u))))
        << ToString(b.type());
    if (std::abs(b.Implicit(u)) > 1e-12) {
      EXPECT_EQ(turned.Contains(Turn(u)), b.Contains(u));
    }
  }
  EXPECT_NEAR(turned.Area(), b.Area(), 16 * kEps * b.Area());
  EXPECT_EQ(turned.CircumscribedRadius(), b.CircumscribedRadius());
  EXPECT_NEAR(turned.InscribedRadius(), b.InscribedRadius(), 16 * kEps * b.CircumscribedRadius());
}

TEST(Canonical, QuarterTurnBoundaryDescribesTheSameRegion) {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 50; ++trial) {
    for (BoundaryType t : {BoundaryType::kCircle, BoundaryType::kEllipse, BoundaryType::kRectangle,
                           BoundaryType::kQuad}) {
      const Boundary b = test::RandomBoundary(t, rng);
      const Boundary turned = QuarterTurnBoundary(b);
      EXPECT_EQ(turned.type(), b.type());
      ExpectSameBoundary(b, turned, rng);
    }
  }
}

TEST(Canonical, QuarterTurnQuadMapsVerticesOneStepBack) {
  // d' = (d2, d3, d4, d1), gamma' = pi/2 - gamma: new v_i is old v_{i+1} in the turned frame.
  const Boundary q = Boundary::Quad(0.1, 0.2, 0.3, 0.4, 0.3);
  const Boundary t = QuarterTurnBoundary(q);
  const std::span<const double> d = t.parameters();
  EXPECT_EQ(d[0], 0.2);
  EXPECT_EQ(d[1], 0.3);
  EXPECT_EQ(d[2], 0.4);
  EXPECT_EQ(d[3], 0.1);
  EXPECT_EQ(d[4], M_PI / 2 - 0.3);
  const std::vector<Eigen::Vector2d> v = q.Vertices();
  const std::vector<Eigen::Vector2d> w = t.Vertices();
  for (int i = 0; i < 4; ++i) EXPECT_LT((w[i] - Turn(v[(i + 1) % 4])).norm(), 4 * kEps);
  // Four turns give back the original parameters (up to the rounding of pi/2 - gamma).
  Boundary b = q;
  for (int i = 0; i < 4; ++i) b = QuarterTurnBoundary(b);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(b.parameters()[i], q.parameters()[i], 4 * kEps);
  // A gamma below half an ulp of pi/2 still gives a valid quad.
  EXPECT_NO_THROW(QuarterTurnBoundary(Boundary::Quad(0.1, 0.1, 0.1, 0.1, 1e-20)));
  EXPECT_LT(QuarterTurnBoundary(Boundary::Quad(0.1, 0.1, 0.1, 0.1, 1e-20)).parameters()[4],
            M_PI / 2);
}

TEST(Canonical, CanonicalPatchIsUnchangedBitForBit) {
  std::mt19937_64 rng(32);
  for (const Patch& p : test::RandomPatches(10, rng)) {
    if (!IsCanonical(p)) continue;
    const Patch c = Canonicalize(p);
    EXPECT_EQ(c.surface(), p.surface());
    EXPECT_EQ(c.k(), p.k());
    EXPECT_EQ(c.boundary(), p.boundary());
    EXPECT_EQ(c.pose().r(), p.pose().r());
    EXPECT_EQ(c.pose().t(), p.pose().t());
  }
  // Always canonical.
  for (const test::PatchCombo& combo : test::AllPatchCombos()) {
    if (combo.surface == SurfaceType::kPlane || combo.surface == SurfaceType::kCircularParaboloid ||
        combo.surface == SurfaceType::kSphere || combo.surface == SurfaceType::kCylinder) {
      for (int i = 0; i < 10; ++i) EXPECT_TRUE(IsCanonical(test::RandomPatch(combo, rng)));
    }
  }
}

TEST(Canonical, SwappedPatchHasTheSameWorldGeometry) {
  std::mt19937_64 rng(33);
  int swapped = 0;
  for (const Patch& p : test::RandomPatches(40, rng)) {
    const Patch c = Canonicalize(p);
    ASSERT_TRUE(IsCanonical(c));
    EXPECT_EQ(c.surface(), p.surface());
    if (IsCanonical(p)) continue;
    ++swapped;
    EXPECT_EQ(c.k(), Eigen::Vector2d(p.k().y(), p.k().x()));
    // The apex stays; the apex normal stays.
    EXPECT_EQ(c.apex_W(), p.apex_W());
    EXPECT_LT((c.apex_normal_W() - p.apex_normal_W()).norm(), 1e-12);
    // Points on the patch and on its boundary, and their normals, stay where they were.
    for (const Eigen::Vector2d& u : PatchPoints(p, rng)) {
      EXPECT_LT((c.SurfacePointWorld(Turn(u)) - p.SurfacePointWorld(u)).norm(), 1e-12)
          << ToString(p.surface());
      EXPECT_LT((c.NormalWorld(Turn(u)) - p.NormalWorld(u)).norm(), 1e-12);
      EXPECT_NEAR(c.boundary().Implicit(Turn(u)), p.boundary().Implicit(u), 1e-12);
    }
    // Random world points near the patch are classified the same way: inside/outside the
    // boundary (projected along the local z axis) and above/below the surface.
    std::normal_distribution<double> n(0.0, 1.0);
    const double s = p.boundary().CircumscribedRadius();
    for (int i = 0; i < 300; ++i) {
      const Eigen::Vector3d q_W = p.apex_W() + 1.2 * s * Eigen::Vector3d(n(rng), n(rng), n(rng));
      const Eigen::Vector3d q_L = p.pose().ToLocal(q_W);
      const Eigen::Vector3d q_C = c.pose().ToLocal(q_W);
      const double f_L = p.boundary().Implicit(q_L.head<2>());
      const double f_C = c.boundary().Implicit(q_C.head<2>());
      EXPECT_NEAR(f_C, f_L, 1e-12 * (1.0 + std::abs(f_L)));  // conics: dimensionless, can be large
      if (std::abs(f_L) > 1e-9) {
        EXPECT_EQ(c.boundary().Contains(q_C.head<2>()), p.boundary().Contains(q_L.head<2>()));
      }
      const double above_L = q_L.z() - p.Height(q_L.head<2>());
      const double above_C = q_C.z() - c.Height(q_C.head<2>());
      EXPECT_NEAR(above_C, above_L, 1e-12 * (1.0 + std::abs(above_L)));
    }
  }
  EXPECT_GT(swapped, 40);  // the random set has plenty of out-of-order patches
}

TEST(Canonical, CylindricParaboloidAxisMovesToLocalX) {
  const Pose X(Eigen::Vector3d(0.3, -0.2, 1.1), Eigen::Vector3d(0.5, 1.5, -0.2));
  const Patch p(SurfaceType::kCylindricParaboloid, {-6.0, 0.0}, Boundary::Rectangle(0.3, 0.1), X);
  const Patch c = Canonicalize(p);
  EXPECT_EQ(c.k(), Eigen::Vector2d(0.0, -6.0));
  EXPECT_EQ(c.boundary(), Boundary::Rectangle(0.1, 0.3));
  // [kx, 0] has its axis (the zero-curvature direction) along the old local y; the canonical
  // [0, ky] has it along its own local x, which in the world is the old local y.
  EXPECT_LT((c.pose().R().col(0) - p.pose().R().col(1)).norm(), 1e-15);
  EXPECT_LT((c.pose().R().col(1) + p.pose().R().col(0)).norm(), 1e-15);
  EXPECT_EQ(c.CurvatureList(), (std::vector<double>{0.0, -6.0}));
}

TEST(Canonical, EllipticAndHyperbolicSwap) {
  const Patch e(SurfaceType::kEllipticParaboloid, {5.0, 2.0}, Boundary::Ellipse(0.3, 0.1), Pose());
  const Patch ce = Canonicalize(e);
  EXPECT_EQ(ce.k(), Eigen::Vector2d(2.0, 5.0));
  EXPECT_EQ(ce.boundary(), Boundary::Ellipse(0.1, 0.3));
  const Patch h(SurfaceType::kHyperbolicParaboloid, {-5.0, 2.0}, Boundary::Ellipse(0.3, 0.1),
                Pose());
  EXPECT_EQ(Canonicalize(h).k(), Eigen::Vector2d(2.0, -5.0));
  // |kx| = |ky|: already canonical.
  const Patch tie(SurfaceType::kHyperbolicParaboloid, {-2.0, 2.0}, Boundary::Ellipse(0.3, 0.1),
                  Pose());
  EXPECT_TRUE(IsCanonical(tie));
  EXPECT_EQ(Canonicalize(tie).k(), tie.k());
}

}  // namespace
}  // namespace foothold
