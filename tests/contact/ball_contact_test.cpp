// The spherical foot on every surface type (paper Appendix I, at any offset): exact solution
// against a brute-force search of the ball-surface gap, and the closed forms.
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "contact/oracle.h"
#include "foothold/common/error.h"
#include "foothold/contact/spherical_foot.h"
#include "support/random_patch.h"

namespace foothold {
namespace {

using test::Chance;
using test::LogUniform;
using test::RandomPatchOfReach;
using test::Uniform;

constexpr double kTol = 1e-9;  // contact tolerance (m)

struct Worst {
  double delta_error = 0.0;
  double penetration = 0.0;
  double gap = 0.0;
  double missing = 0.0;
  std::map<std::string, int> types;
  int cases = 0;
};

void CheckAgainstBruteForce(const Patch& patch, const SphericalFoot& foot, const Eigen::Vector2d& o,
                            Worst* worst) {
  const double R = foot.radius_m();
  const ContactSet set = foot.Localize(patch, 0.7, o, kTol);
  // Centre height at which the ball's lower surface meets the surface above o + p.
  auto h = [&](const Eigen::Vector2d& p) {
    return patch.Height(o + p) + std::sqrt(std::max(0.0, R * R - p.squaredNorm()));
  };
  const test::OracleResult bf = test::MaximizeByBruteForce(h, {true, R, R});
  const double centre = set.delta_m + R;
  const std::string where =
      std::string(ToString(patch.surface())) + " k = (" + internal::ToText(patch.k().x()) + ", " +
      internal::ToText(patch.k().y()) + ") R " + internal::ToText(R) + " o = (" +
      internal::ToText(o.x()) + ", " + internal::ToText(o.y()) + ")";
  EXPECT_LE(bf.max_value, centre + 1e-12) << where;  // no penetration anywhere sampled
  EXPECT_NEAR(centre, bf.max_value, kTol) << where;
  worst->penetration = std::max(worst->penetration, bf.max_value - centre);
  worst->delta_error = std::max(worst->delta_error, std::abs(centre - bf.max_value));

  auto check_point = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d u = p.head<2>();
    EXPECT_LE((u - o).norm(), R * (1 + 1e-12)) << where;
    EXPECT_NEAR(p.z(), patch.Height(u), 1e-15) << where;
    const double gap = centre - h(u - o);
    EXPECT_LE(gap, kTol) << where;
    EXPECT_GE(gap, -1e-12) << where;
    worst->gap = std::max(worst->gap, std::abs(gap));
  };
  for (const Eigen::Vector3d& p : set.points_L) check_point(p);
  for (const ContactLine& line : set.lines_L) {
    for (const Eigen::Vector3d& p : line.points_L) check_point(p);
  }
  for (const Eigen::Vector3d& p : set.surface_L) check_point(p);
  // No contact is missing: every brute-force maximum within the tolerance is on the reported
  // skeleton or joined to it by a straight path inside the contact set (gap <= tol).
  const double slack = test::PolylineSlack(set);
  auto h_L = [&](const Eigen::Vector2d& u) { return h(u - o); };
  for (std::size_t i = 0; i < bf.local_maxima.size(); ++i) {
    if (bf.local_values[i] < centre - 0.5 * kTol) continue;
    const Eigen::Vector2d u = o + bf.local_maxima[i];
    const double d = test::DistanceToContact(set, u);
    if (d > 1e-6 + slack) {
      auto in_disk = [&](const Eigen::Vector2d& v) { return (v - o).norm() <= R; };
      EXPECT_TRUE(test::JoinedAbove(h_L, in_disk, u, test::NearestReported(set, u), centre - kTol))
          << where << " unreported maximum at " << u.transpose() << ", " << d << " m away";
    } else {
      worst->missing = std::max(worst->missing, d);
    }
  }
  EXPECT_FALSE(set.AllPoints().empty()) << where;
  ++worst->types[std::string(ToString(set.type))];
  ++worst->cases;
}

TEST(BallContact, MatchesBruteForceOnRandomPatchesOfEveryType) {
  std::mt19937 rng(1171);
  for (SurfaceType surface : kAllSurfaceTypes) {
    Worst worst;
    int below = 0;  // cases with a curvature above 1/R (more than one contact possible)
    for (int n = 0; n < 500; ++n) {
      const SphericalFoot foot(LogUniform(rng, 0.01, 0.1));
      const double R = foot.radius_m();
      const Patch patch = RandomPatchOfReach(surface, R * Uniform(rng, 1.05, 2.5), 0.5, 80.0, rng);
      Eigen::Vector2d o = Eigen::Vector2d::Zero();
      bool found = false;
      for (int tries = 0; tries < 100 && !found; ++tries) {
        o = Chance(rng, 0.3)
                ? Eigen::Vector2d::Zero()
                : Eigen::Vector2d(Uniform(rng, -1.5, 1.5) * R, Uniform(rng, -1.5, 1.5) * R);
        found = foot.Contained(patch.boundary(), 0.0, o);
      }
      if (!found) continue;
      if (patch.k().maxCoeff() * R > 1.0) ++below;
      CheckAgainstBruteForce(patch, foot, o, &worst);
      if (HasFailure()) return;
    }
    EXPECT_GT(worst.cases, 300) << ToString(surface);
    std::cout << "[ball " << ToString(surface) << "] cases " << worst.cases
              << " (k R > 1: " << below << ") |delta - bf| max " << worst.delta_error
              << " m, penetration max " << worst.penetration << " m, gap max " << worst.gap
              << " m, missing max " << worst.missing << " m; types:";
    for (const auto& [type, count] : worst.types) std::cout << " " << type << " " << count;
    std::cout << "\n";
  }
}

TEST(BallContact, SmallOffsetsOnAxesMatchBruteForce) {
  // Near the symmetric cases the contacts come in nearly tied pairs: offsets of 0, 1e-12,
  // 1e-7 and 1e-4 m along each axis.
  std::mt19937 rng(5);
  Worst worst;
  for (SurfaceType surface :
       {SurfaceType::kEllipticParaboloid, SurfaceType::kHyperbolicParaboloid,
        SurfaceType::kCylindricParaboloid, SurfaceType::kCircularParaboloid}) {
    for (int n = 0; n < 12; ++n) {
      const SphericalFoot foot(0.05);
      const Patch patch = RandomPatchOfReach(surface, 0.08, 10.0, 60.0, rng);
      for (double e : {0.0, 1e-12, 1e-7, 1e-4}) {
        for (const Eigen::Vector2d& o :
             {Eigen::Vector2d(e, 0), Eigen::Vector2d(0, e), Eigen::Vector2d(e, -e)}) {
          if (!foot.Contained(patch.boundary(), 0.0, o)) continue;
          CheckAgainstBruteForce(patch, foot, o, &worst);
          if (HasFailure()) return;
        }
      }
    }
  }
  EXPECT_GT(worst.cases, 100);
}

Patch Flat(SurfaceType surface, const Eigen::Vector2d& k, const Boundary& b) {
  return Patch(surface, k, b, Pose());
}

TEST(BallContact, ConvexAndFlatTouchAtTheApexWhenCentred) {
  const SphericalFoot foot(0.04);
  for (const Patch& p :
       {Flat(SurfaceType::kPlane, {0, 0}, Boundary::Rectangle(0.1, 0.1)),
        Flat(SurfaceType::kEllipticParaboloid, {-5, -9}, Boundary::Ellipse(0.1, 0.1)),
        Flat(SurfaceType::kCylindricParaboloid, {0, -9}, Boundary::Rectangle(0.1, 0.1)),
        Flat(SurfaceType::kSphere, {-5, -5}, Boundary::Circle(0.1)),
        Flat(SurfaceType::kCylinder, {0, -5}, Boundary::Rectangle(0.1, 0.1)),
        // Concave, but flatter than the ball (k < 1/R = 25): still the apex.
        Flat(SurfaceType::kEllipticParaboloid, {5, 20}, Boundary::Ellipse(0.1, 0.1)),
        Flat(SurfaceType::kSphere, {8, 8}, Boundary::Circle(0.1))}) {
    const ContactSet set = foot.Localize(p, 0.0, {0, 0}, kTol);
    EXPECT_EQ(set.type, ContactType::kPoints) << ToString(p.surface());
    ASSERT_EQ(set.points_L.size(), 1u);
    EXPECT_LT(set.points_L[0].norm(), 1e-15);
    EXPECT_NEAR(set.delta_m, 0.0, 1e-15);
  }
}

TEST(BallContact, ConcaveParaboloidSteeperThanTheBallGivesEq11) {
  // ky R > 1: lift (ky R - 1)^2 / (2 ky) (Eq. 11 with kappa = 1/R) and contacts at
  // (0, +-sqrt(R^2 - 1/ky^2), (ky R^2 - 1/ky) / 2) (not the paper's [0, +-2|delta|/kx, delta]).
  const double R = 0.05;
  for (const Patch& p :
       {Flat(SurfaceType::kEllipticParaboloid, {2, 30}, Boundary::Ellipse(0.1, 0.1)),
        Flat(SurfaceType::kCylindricParaboloid, {0, 30}, Boundary::Rectangle(0.1, 0.1)),
        Flat(SurfaceType::kHyperbolicParaboloid, {-4, 30}, Boundary::Ellipse(0.1, 0.1))}) {
    const double ky = 30;
    const double kappa = 1 / R;
    const ContactSet set = SphericalFoot(R).Localize(p, 0.0, {0, 0}, kTol);
    EXPECT_NEAR(set.delta_m, (kappa - ky) * (kappa - ky) / (2 * kappa * kappa * ky), 1e-16);
    ASSERT_EQ(set.points_L.size(), 2u) << ToString(p.surface());
    for (const Eigen::Vector3d& c : set.points_L) {
      EXPECT_NEAR(c.x(), 0.0, 1e-16);
      EXPECT_NEAR(std::abs(c.y()), std::sqrt(R * R - 1 / (ky * ky)), 1e-15);
      EXPECT_NEAR(c.z(), (ky * R * R - 1 / ky) / 2, 1e-16);
    }
  }
}

TEST(BallContact, CircularParaboloidSteeperThanTheBallGivesARing) {
  const double R = 0.05;
  const double k = 40;
  const Patch bowl = Flat(SurfaceType::kCircularParaboloid, {k, k}, Boundary::Circle(0.1));
  const ContactSet set = SphericalFoot(R).Localize(bowl, 0.0, {0, 0}, kTol);
  EXPECT_EQ(set.type, ContactType::kLine);
  ASSERT_EQ(set.lines_L.size(), 1u);
  EXPECT_TRUE(set.points_L.empty());
  EXPECT_NEAR(set.delta_m, (k * R - 1) * (k * R - 1) / (2 * k), 1e-16);
  const double radius = std::sqrt(R * R - 1 / (k * k));
  for (const Eigen::Vector3d& p : set.lines_L[0].points_L) {
    EXPECT_NEAR(p.head<2>().norm(), radius, 1e-15);
  }
  EXPECT_EQ(set.lines_L[0].points_L.front(), set.lines_L[0].points_L.back());  // closed
  // Off centre the ring breaks into one contact.
  const ContactSet off = SphericalFoot(R).Localize(bowl, 0.0, {0.01, 0.0}, kTol);
  EXPECT_EQ(off.type, ContactType::kPoints);
  EXPECT_EQ(off.points_L.size(), 1u);
}

TEST(BallContact, SphereAndCylinderClosedForms) {
  // Dome, off centre: tangent on the line of centres, not at the apex.
  const double rho = 0.1;
  const double R = 0.02;
  const Eigen::Vector2d o(0.03, 0.01);
  const Patch dome = Flat(SurfaceType::kSphere, {-1 / rho, -1 / rho}, Boundary::Circle(0.1));
  ContactSet set = SphericalFoot(R).Localize(dome, 0.0, o, kTol);
  ASSERT_EQ(set.points_L.size(), 1u);
  EXPECT_LT((set.points_L[0].head<2>() - rho * o / (rho + R)).norm(), 1e-16);
  EXPECT_NEAR(set.delta_m, std::sqrt((rho + R) * (rho + R) - o.squaredNorm()) - rho - R, 1e-16);
  // Bowl: internally tangent.
  const Patch bowl = Flat(SurfaceType::kSphere, {1 / rho, 1 / rho}, Boundary::Circle(0.1));
  set = SphericalFoot(R).Localize(bowl, 0.0, o, kTol);
  ASSERT_EQ(set.points_L.size(), 1u);
  EXPECT_LT((set.points_L[0].head<2>() - rho * o / (rho - R)).norm(), 1e-16);
  EXPECT_NEAR(set.delta_m, rho - std::sqrt((rho - R) * (rho - R) - o.squaredNorm()) - R, 1e-16);
  // A ball of the bowl's own radius fills it: the whole hemisphere is in contact.
  set = SphericalFoot(rho).Localize(bowl, 0.0, {0, 0}, kTol);
  EXPECT_EQ(set.type, ContactType::kSurface);
  EXPECT_NEAR(set.delta_m, 0.0, 1e-16);
  // A ball of a trough's own radius lies along the cross-section arc (paper: [0, +-dy, zl]).
  const Patch trough = Flat(SurfaceType::kCylinder, {0, 1 / rho}, Boundary::Rectangle(0.2, rho));
  set = SphericalFoot(rho).Localize(trough, 0.0, {0.05, 0}, kTol);
  EXPECT_EQ(set.type, ContactType::kLine);
  ASSERT_EQ(set.lines_L.size(), 1u);
  const auto& arc = set.lines_L[0].points_L;
  EXPECT_NEAR(arc.front().y(), -rho, 1e-16);
  EXPECT_NEAR(arc.back().y(), rho, 1e-16);
  EXPECT_NEAR(arc.front().z(), rho, 1e-16);
  for (const Eigen::Vector3d& p : arc) EXPECT_EQ(p.x(), 0.05);
}

TEST(BallContact, PlaneTouchesBelowTheCentreAndYawDoesNotMatter) {
  const SphericalFoot foot(0.03);
  const Patch plane = Flat(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.2));
  const ContactSet a = foot.Localize(plane, 0.0, {0.05, -0.02}, kTol);
  ASSERT_EQ(a.points_L.size(), 1u);
  EXPECT_EQ(a.points_L[0], Eigen::Vector3d(0.05, -0.02, 0.0));
  EXPECT_EQ(a.delta_m, 0.0);
  const Patch saddle =
      Flat(SurfaceType::kHyperbolicParaboloid, {30, -8}, Boundary::Ellipse(0.2, 0.1));
  const ContactSet b = foot.Localize(saddle, 0.0, {0.01, 0.02}, kTol);
  const ContactSet c = foot.Localize(saddle, 2.5, {0.01, 0.02}, kTol);
  EXPECT_EQ(b.delta_m, c.delta_m);
  EXPECT_EQ(b.AllPoints(), c.AllPoints());
}

TEST(BallContact, BadArgumentsThrow) {
  const SphericalFoot foot(0.05);
  const Patch plane = Flat(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.2));
  EXPECT_THROW(foot.Localize(plane, NAN, {0, 0}, kTol), std::invalid_argument);
  EXPECT_THROW(foot.Localize(plane, 0.0, {0, NAN}, kTol), std::invalid_argument);
  EXPECT_THROW(foot.Localize(plane, 0.0, {0, 0}, -1.0), std::invalid_argument);
  // The ball's disk leaves the hemisphere (|u| <= 0.1 m).
  const Patch bowl = Flat(SurfaceType::kSphere, {10, 10}, Boundary::Circle(0.1));
  EXPECT_THROW(foot.Localize(bowl, 0.0, {0.06, 0}, kTol), std::invalid_argument);
  EXPECT_NO_THROW(foot.Localize(bowl, 0.0, {0.05, 0}, kTol));
  const Patch trough = Flat(SurfaceType::kCylinder, {0, 10}, Boundary::Rectangle(0.3, 0.1));
  EXPECT_THROW(foot.Localize(trough, 0.0, {0, -0.051}, kTol), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
