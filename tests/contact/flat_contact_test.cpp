// The flat rectangular sole on every surface type: exact enumeration against brute force, and
// the paper's cases (Sec. IV-C) in closed form.
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "contact/oracle.h"
#include "foothold/common/error.h"
#include "foothold/contact/rectangular_foot.h"
#include "support/random_patch.h"

namespace foothold {
namespace {

using test::Chance;
using test::RandomPatchOfReach;
using test::Uniform;

// Rz(yaw) v.
Eigen::Vector2d Rotate(double yaw, const Eigen::Vector2d& v) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

constexpr double kTol = 1e-9;  // contact tolerance (m)

struct Worst {
  double delta_error = 0.0;  // |delta - brute force| (m)
  double penetration = 0.0;  // largest sample above the sole (m)
  double off_surface = 0.0;  // largest |zl(u) - delta| of a reported point (m)
  double missing = 0.0;      // largest distance from a brute-force maximum to the set (m)
  std::map<std::string, int> types;
  int cases = 0;
};

// Checks one placement against brute force; returns false (with failures) on a mismatch.
void CheckAgainstBruteForce(const Patch& patch, const RectangularFoot& foot, double yaw,
                            const Eigen::Vector2d& o, Worst* worst) {
  const ContactSet set = foot.Localize(patch, yaw, o, kTol);
  const double hx = 0.5 * foot.length_m();
  const double hy = 0.5 * foot.width_m();
  auto to_L = [&](const Eigen::Vector2d& p_S) { return Eigen::Vector2d(o + Rotate(yaw, p_S)); };
  auto to_S = [&](const Eigen::Vector2d& u) { return Rotate(-yaw, u - o); };
  auto f = [&](const Eigen::Vector2d& p_S) { return patch.Height(to_L(p_S)); };
  const test::SampleDomain box{false, hx, hy};
  const test::OracleResult bf = test::MaximizeByBruteForce(f, box);
  const std::string where =
      std::string(ToString(patch.surface())) + " k = (" + internal::ToText(patch.k().x()) + ", " +
      internal::ToText(patch.k().y()) + ") yaw " + internal::ToText(yaw) + " o = (" +
      internal::ToText(o.x()) + ", " + internal::ToText(o.y()) + ") foot " + foot.Description();

  // No sample penetrates the sole, and the sole is as low as brute force finds.
  EXPECT_LE(bf.max_value, set.delta_m + 1e-12) << where;
  EXPECT_NEAR(set.delta_m, bf.max_value, kTol) << where;
  worst->penetration = std::max(worst->penetration, bf.max_value - set.delta_m);
  worst->delta_error = std::max(worst->delta_error, std::abs(set.delta_m - bf.max_value));

  // Every reported point is on the surface, in the footprint, at height delta.
  auto check_point = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d u = p.head<2>();
    const Eigen::Vector2d s = to_S(u);
    EXPECT_LE(std::abs(s.x()), hx + 1e-12) << where;
    EXPECT_LE(std::abs(s.y()), hy + 1e-12) << where;
    EXPECT_NEAR(p.z(), patch.Height(u), 1e-15) << where;
    EXPECT_LE(set.delta_m - patch.Height(u), kTol) << where;
    EXPECT_GE(set.delta_m - patch.Height(u), -1e-15) << where;
    worst->off_surface = std::max(worst->off_surface, std::abs(patch.Height(u) - set.delta_m));
  };
  for (const Eigen::Vector3d& p : set.points_L) check_point(p);
  for (const ContactLine& line : set.lines_L) {
    ASSERT_EQ(line.points_L.size(), 2u) << where;
    for (int i = 0; i <= 10; ++i) {
      const Eigen::Vector3d a = line.points_L[0];
      const Eigen::Vector3d b = line.points_L[1];
      const Eigen::Vector2d u = a.head<2>() + (b - a).head<2>() * (i / 10.0);
      check_point(patch.SurfacePointLocal(u));
    }
  }
  for (const Eigen::Vector3d& p : set.surface_L) check_point(p);
  if (set.type == ContactType::kSurface) {
    for (int i = 0; i <= 8; ++i) {
      for (int j = 0; j <= 8; ++j) {
        const Eigen::Vector2d s(-hx + 2 * hx * i / 8.0, -hy + 2 * hy * j / 8.0);
        EXPECT_LE(set.delta_m - f(s), kTol) << where;
      }
    }
  }
  // No contact is missing: every brute-force local maximum within the tolerance is on the
  // reported skeleton or joined to it by a straight path inside the contact set.
  auto zl = [&](const Eigen::Vector2d& u) { return patch.Height(u); };
  for (std::size_t i = 0; i < bf.local_maxima.size(); ++i) {
    if (bf.local_values[i] < set.delta_m - 0.5 * kTol) continue;
    const Eigen::Vector2d u = to_L(bf.local_maxima[i]);
    const double d = test::DistanceToContact(set, u);
    if (d > 1e-6) {
      auto in_sole = [&](const Eigen::Vector2d& v) { return box.Contains(to_S(v)); };
      EXPECT_TRUE(
          test::JoinedAbove(zl, in_sole, u, test::NearestReported(set, u), set.delta_m - kTol))
          << where << " unreported maximum at S = " << bf.local_maxima[i].transpose() << ", " << d
          << " m away";
    } else {
      worst->missing = std::max(worst->missing, d);
    }
  }
  // The type matches what is present.
  if (!set.surface_L.empty()) {
    EXPECT_EQ(set.type, ContactType::kSurface);
  } else if (!set.lines_L.empty()) {
    EXPECT_EQ(set.type, ContactType::kLine);
  } else {
    EXPECT_EQ(set.type, ContactType::kPoints);
    EXPECT_FALSE(set.points_L.empty()) << where;
  }
  ++worst->types[std::string(ToString(set.type))];
  ++worst->cases;
}

TEST(FlatContact, MatchesBruteForceOnRandomPatchesOfEveryType) {
  std::mt19937 rng(20170101);
  for (SurfaceType surface : kAllSurfaceTypes) {
    Worst worst;
    for (int n = 0; n < 600; ++n) {
      const double length = Uniform(rng, 0.05, 0.35);
      const RectangularFoot foot(length, length * Uniform(rng, 0.3, 1.0));
      const double reach = 0.5 * std::hypot(foot.length_m(), foot.width_m());
      const Patch patch = RandomPatchOfReach(surface, reach, 0.1, 30.0, rng);
      // A valid placement: the paper's centred case or a random offset, at a yaw that fits.
      bool found = false;
      double yaw = 0.0;
      Eigen::Vector2d o = Eigen::Vector2d::Zero();
      for (int tries = 0; tries < 200 && !found; ++tries) {
        yaw = Uniform(rng, 0.0, 2.0 * M_PI);
        o = Chance(rng, 0.3)
                ? Eigen::Vector2d::Zero()
                : Eigen::Vector2d(Uniform(rng, -0.6, 0.6) * reach, Uniform(rng, -0.6, 0.6) * reach);
        found = foot.Contained(patch.boundary(), yaw, o);
      }
      if (!found) continue;
      CheckAgainstBruteForce(patch, foot, yaw, o, &worst);
      if (HasFailure()) return;
    }
    EXPECT_GT(worst.cases, 400) << ToString(surface);
    std::cout << "[flat " << ToString(surface) << "] cases " << worst.cases << " |delta - bf| max "
              << worst.delta_error << " m, penetration max " << worst.penetration
              << " m, |zl - delta| max " << worst.off_surface << " m, missing max " << worst.missing
              << " m; types:";
    for (const auto& [type, count] : worst.types) std::cout << " " << type << " " << count;
    std::cout << "\n";
  }
}

TEST(FlatContact, ExactAtStructuredYawsAndOffsets) {
  // Yaws on the symmetry axes and offsets on the axes, where contacts tie and lines appear.
  std::mt19937 rng(42);
  Worst worst;
  for (SurfaceType surface : kAllSurfaceTypes) {
    for (int n = 0; n < 20; ++n) {
      const RectangularFoot foot(0.2, 0.1);
      const Patch patch = RandomPatchOfReach(surface, 0.13, 0.2, 20.0, rng);
      for (double yaw : {0.0, M_PI / 2, M_PI, 1.5 * M_PI, M_PI / 4}) {
        for (const Eigen::Vector2d& o :
             {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.01, 0), Eigen::Vector2d(0, -0.01)}) {
          if (!foot.Contained(patch.boundary(), yaw, o)) continue;
          CheckAgainstBruteForce(patch, foot, yaw, o, &worst);
          if (HasFailure()) return;
        }
      }
    }
  }
  EXPECT_GT(worst.cases, 150);
}

Patch Flat(SurfaceType surface, const Eigen::Vector2d& k, const Boundary& b) {
  return Patch(surface, k, b, Pose());
}

TEST(FlatContact, PlaneIsAWholeSoleContact) {
  const RectangularFoot foot(0.2, 0.1);
  const Patch plane = Flat(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.2));
  const ContactSet set = foot.Localize(plane, 0.3, {0.01, -0.02}, kTol);
  EXPECT_EQ(set.type, ContactType::kSurface);
  EXPECT_EQ(set.delta_m, 0.0);
  ASSERT_EQ(set.surface_L.size(), 4u);
  EXPECT_TRUE(set.points_L.empty());
  EXPECT_TRUE(set.lines_L.empty());
}

TEST(FlatContact, ConvexDomesTouchAtTheApex) {
  const RectangularFoot foot(0.2, 0.1);
  for (const Patch& p :
       {Flat(SurfaceType::kEllipticParaboloid, {-3, -5}, Boundary::Ellipse(0.2, 0.15)),
        Flat(SurfaceType::kCircularParaboloid, {-4, -4}, Boundary::Circle(0.2)),
        Flat(SurfaceType::kSphere, {-4, -4}, Boundary::Circle(0.2))}) {
    for (double yaw : {0.0, 0.4, 2.0}) {
      const ContactSet set = foot.Localize(p, yaw, {0, 0}, kTol);
      EXPECT_EQ(set.type, ContactType::kPoints);
      EXPECT_EQ(set.delta_m, 0.0);
      ASSERT_EQ(set.points_L.size(), 1u);
      EXPECT_EQ(set.points_L[0].norm(), 0.0);
    }
  }
}

TEST(FlatContact, ConvexRidgeIsTheXAxisClippedByTheSole) {
  // The ridge (y = 0 in L) clipped by the rotated rectangle: ends at +-(a, 0) with
  // a = min(hx / |cos phi|, hy / |sin phi|). In the sole frame these are +-(hy / tan phi, -hy)
  // when theta < phi mod pi < pi - theta (theta = atan(hy / hx)), else +-(hx, -hx tan phi):
  // the paper's Sec. IV-C formula gives the sole-frame points with the sign of y flipped.
  const double hx = 0.1;
  const double hy = 0.05;
  const RectangularFoot foot(2 * hx, 2 * hy);
  for (const Patch& p :
       {Flat(SurfaceType::kCylindricParaboloid, {0, -6}, Boundary::Rectangle(0.2, 0.2)),
        Flat(SurfaceType::kCylinder, {0, -4}, Boundary::Rectangle(0.2, 0.2))}) {
    for (double yaw : {0.0, 0.2, 0.4636, 0.7, 1.2, M_PI / 2, 2.0, 2.9, 3.5, 5.0}) {
      const ContactSet set = foot.Localize(p, yaw, {0, 0}, kTol);
      ASSERT_EQ(set.type, ContactType::kLine) << yaw;
      ASSERT_EQ(set.lines_L.size(), 1u) << yaw;
      EXPECT_TRUE(set.points_L.empty());
      EXPECT_EQ(set.delta_m, 0.0);
      const double c = std::abs(std::cos(yaw));
      const double s = std::abs(std::sin(yaw));
      const double a = std::min(c > 0 ? hx / c : INFINITY, s > 0 ? hy / s : INFINITY);
      const Eigen::Vector3d e0 = set.lines_L[0].points_L[0];
      const Eigen::Vector3d e1 = set.lines_L[0].points_L[1];
      EXPECT_NEAR(std::abs(e0.x()), a, 1e-15);
      EXPECT_NEAR(e0.x(), -e1.x(), 1e-15);
      EXPECT_EQ(e0.y(), 0.0);
      EXPECT_EQ(e1.y(), 0.0);
      // The sole-frame form.
      const double theta = std::atan(hy / hx);
      const double phi = std::fmod(yaw, M_PI);
      if (phi > 1e-9 && phi < M_PI - 1e-9) {
        const Eigen::Vector2d end_S =
            Rotate(-yaw, e0.head<2>().x() > 0 ? e0.head<2>() : e1.head<2>());
        const Eigen::Vector2d expected = (phi > theta && phi < M_PI - theta)
                                             ? Eigen::Vector2d(hy / std::tan(phi), -hy)
                                             : Eigen::Vector2d(hx, -hx * std::tan(phi));
        EXPECT_LT(std::min((end_S - expected).norm(), (end_S + expected).norm()), 1e-15) << yaw;
      }
    }
  }
}

TEST(FlatContact, ConcaveBowlsTouchAtTheHighestCorners) {
  const double hx = 0.1;
  const double hy = 0.05;
  const RectangularFoot foot(2 * hx, 2 * hy);
  const Patch bowl = Flat(SurfaceType::kEllipticParaboloid, {3, 5}, Boundary::Ellipse(0.2, 0.2));
  // Aligned: the four corners tie.
  ContactSet set = foot.Localize(bowl, 0.0, {0, 0}, kTol);
  EXPECT_EQ(set.type, ContactType::kPoints);
  EXPECT_EQ(set.points_L.size(), 4u);
  EXPECT_DOUBLE_EQ(set.delta_m, 0.5 * (3 * hx * hx + 5 * hy * hy));
  // Turned: two opposite corners.
  set = foot.Localize(bowl, 0.3, {0, 0}, kTol);
  EXPECT_EQ(set.points_L.size(), 2u);
  EXPECT_LT((set.points_L[0].head<2>() + set.points_L[1].head<2>()).norm(), 1e-15);
  // A concave cylindric paraboloid, aligned: the two long edges are lines.
  const Patch trough =
      Flat(SurfaceType::kCylindricParaboloid, {0, 4}, Boundary::Rectangle(0.2, 0.2));
  set = foot.Localize(trough, 0.0, {0, 0}, kTol);
  EXPECT_EQ(set.type, ContactType::kLine);
  EXPECT_EQ(set.lines_L.size(), 2u);
  EXPECT_DOUBLE_EQ(set.delta_m, 2 * hy * hy);
}

TEST(FlatContact, HyperbolicAlignedTouchesAtTheEdgeMidpoints) {
  // kx > 0 > ky at yaw 0: max of (kx x^2 + ky y^2)/2 over the sole is at (+-hx, 0).
  const RectangularFoot foot(0.2, 0.1);
  const Patch saddle =
      Flat(SurfaceType::kHyperbolicParaboloid, {4, -3}, Boundary::Ellipse(0.2, 0.2));
  const ContactSet set = foot.Localize(saddle, 0.0, {0, 0}, kTol);
  EXPECT_EQ(set.type, ContactType::kPoints);
  ASSERT_EQ(set.points_L.size(), 2u);
  EXPECT_DOUBLE_EQ(set.delta_m, 0.5 * 4 * 0.01);
  for (const Eigen::Vector3d& p : set.points_L) {
    EXPECT_DOUBLE_EQ(std::abs(p.x()), 0.1);
    EXPECT_EQ(p.y(), 0.0);
  }
}

TEST(FlatContact, SaddleEdgeOnAnAsymptoteIsALine) {
  // kx = 1, ky = -1: zl = 0 on the line y = x. A sole below that line, with an edge on it and
  // lying in the sector where zl < 0, touches along the whole edge.
  const RectangularFoot foot(0.1, 0.04);
  const Patch saddle =
      Flat(SurfaceType::kHyperbolicParaboloid, {1, -1}, Boundary::Ellipse(0.5, 0.5));
  const double yaw = M_PI / 4;
  // Sole centre at distance hy below the line y = x, centred at the point (-0.1, -0.1) of it.
  const Eigen::Vector2d normal(1 / std::sqrt(2.0), -1 / std::sqrt(2.0));
  const Eigen::Vector2d o = Eigen::Vector2d(-0.1, -0.1) + 0.02 * normal;
  const ContactSet set = foot.Localize(saddle, yaw, o, kTol);
  EXPECT_EQ(set.type, ContactType::kLine);
  ASSERT_EQ(set.lines_L.size(), 1u);
  EXPECT_NEAR(set.delta_m, 0.0, 1e-16);
  const Eigen::Vector3d a = set.lines_L[0].points_L[0];
  const Eigen::Vector3d b = set.lines_L[0].points_L[1];
  EXPECT_NEAR(a.x(), a.y(), 1e-15);
  EXPECT_NEAR(b.x(), b.y(), 1e-15);
  EXPECT_NEAR((a - b).norm(), 0.1, 1e-15);
}

TEST(FlatContact, OffsetDomeTouchesAtTheEdgeNearestTheApex) {
  // The apex is outside the sole: the maximum is on the edge nearest it, at the foot of the
  // perpendicular for a circular dome.
  const RectangularFoot foot(0.2, 0.1);
  const Patch dome = Flat(SurfaceType::kCircularParaboloid, {-5, -5}, Boundary::Circle(0.4));
  const ContactSet set = foot.Localize(dome, 0.0, {0.0, 0.08}, kTol);
  ASSERT_EQ(set.points_L.size(), 1u);
  EXPECT_NEAR(set.points_L[0].x(), 0.0, 1e-16);
  EXPECT_NEAR(set.points_L[0].y(), 0.03, 1e-16);
  EXPECT_DOUBLE_EQ(set.delta_m, -2.5 * 0.03 * 0.03);
}

TEST(FlatContact, BadArgumentsThrow) {
  const RectangularFoot foot(0.2, 0.1);
  const Patch plane = Flat(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.2));
  EXPECT_THROW(foot.Localize(plane, NAN, {0, 0}, kTol), std::invalid_argument);
  EXPECT_THROW(foot.Localize(plane, 0.0, {INFINITY, 0}, kTol), std::invalid_argument);
  EXPECT_THROW(foot.Localize(plane, 0.0, {0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(foot.Localize(plane, 0.0, {0, 0}, NAN), std::invalid_argument);
  // A sole that leaves the hemisphere's domain (|u| <= 1/|k| = 0.12 m).
  const Patch sphere = Flat(SurfaceType::kSphere, {1 / 0.12, 1 / 0.12}, Boundary::Circle(0.12));
  try {
    foot.Localize(sphere, 0.0, {0.05, 0}, kTol);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("footprint corner"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sphere"), std::string::npos) << e.what();
  }
  const Patch cylinder = Flat(SurfaceType::kCylinder, {0, 10}, Boundary::Rectangle(0.2, 0.1));
  EXPECT_NO_THROW(foot.Localize(cylinder, M_PI / 2, {0, 0}, kTol));  // corners on the rim
  EXPECT_THROW(foot.Localize(cylinder, M_PI / 2, {0, 0.01}, kTol), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
