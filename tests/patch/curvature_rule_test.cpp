#include "patch/curvature_rule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/patch/distance.h"
#include "foothold/patch/patch.h"

namespace foothold {
namespace {

constexpr double kDenormMin = std::numeric_limits<double>::denorm_min();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A boundary allowed for `surface` on which any k of magnitude up to |k| fits (a sphere's or a
// cylinder's |k| d is at most 1/2), so that only the curvature rule can reject a patch.
Boundary BoundaryFor(SurfaceType surface, const Eigen::Vector2d& k) {
  const double k_max = k.cwiseAbs().maxCoeff();
  const double d = std::isfinite(k_max) ? std::min(1.0, 0.5 / k_max) : 1.0;
  switch (surface) {
    case SurfaceType::kPlane:
    case SurfaceType::kCircularParaboloid:
    case SurfaceType::kSphere:
      return Boundary::Circle(d);
    case SurfaceType::kEllipticParaboloid:
    case SurfaceType::kHyperbolicParaboloid:
      return Boundary::Ellipse(d, 0.5 * d);
    case SurfaceType::kCylindricParaboloid:
    case SurfaceType::kCylinder:
      return Boundary::Rectangle(d, d);
  }
  return Boundary::Circle(d);
}

// The message of the std::invalid_argument that f throws, or nothing when it throws none.
template <typename F>
std::optional<std::string> Rejection(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

std::optional<std::string> PatchRejection(SurfaceType surface, const Eigen::Vector2d& k) {
  return Rejection([&] { Patch(surface, k, BoundaryFor(surface, k), Pose()); });
}

std::optional<std::string> DistanceRejection(SurfaceType surface, const Eigen::Vector2d& k) {
  return Rejection([&] { DistanceToSurface(surface, k, Eigen::Vector3d(0.3, -0.2, 0.5)); });
}

// The case of the issue: kx * ky underflows to 0 at k = (1e-200, 2e-200), and the copy of the
// rule in distance.cpp rejected the elliptic paraboloid that Patch built.
TEST(CurvatureRule, TinyCurvaturesAreAcceptedByPatchAndByTheFreeFunctions) {
  for (const double scale : {1e-160, 1e-200, 1e-300, kDenormMin}) {
    SCOPED_TRACE(scale);
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector2d elliptic(sign * scale, sign * 2.0 * scale);
      const Eigen::Vector2d hyperbolic(sign * scale, -sign * 2.0 * scale);
      EXPECT_EQ(PatchRejection(SurfaceType::kEllipticParaboloid, elliptic), std::nullopt);
      EXPECT_EQ(DistanceRejection(SurfaceType::kEllipticParaboloid, elliptic), std::nullopt);
      EXPECT_EQ(PatchRejection(SurfaceType::kHyperbolicParaboloid, hyperbolic), std::nullopt);
      EXPECT_EQ(DistanceRejection(SurfaceType::kHyperbolicParaboloid, hyperbolic), std::nullopt);
      EXPECT_NO_THROW(internal::RequireCurvatures(SurfaceType::kEllipticParaboloid, elliptic));
      EXPECT_NO_THROW(internal::RequireCurvatures(SurfaceType::kHyperbolicParaboloid, hyperbolic));
      // Signs that do not fit the type are rejected at this scale too.
      EXPECT_NE(PatchRejection(SurfaceType::kEllipticParaboloid, hyperbolic), std::nullopt);
      EXPECT_NE(DistanceRejection(SurfaceType::kEllipticParaboloid, hyperbolic), std::nullopt);
      EXPECT_NE(PatchRejection(SurfaceType::kHyperbolicParaboloid, elliptic), std::nullopt);
      EXPECT_NE(DistanceRejection(SurfaceType::kHyperbolicParaboloid, elliptic), std::nullopt);
      // Such a surface is the plane z = 0 to rounding: the distance is |qz|.
      const Eigen::Vector3d q_L(0.3, -0.2, 0.5);
      EXPECT_DOUBLE_EQ(DistanceToSurface(SurfaceType::kEllipticParaboloid, elliptic, q_L), 0.5);
      EXPECT_DOUBLE_EQ(DistanceToSurface(SurfaceType::kHyperbolicParaboloid, hyperbolic, q_L), 0.5);
    }
  }
}

// Patch and the free functions that take k directly accept exactly the same (type, k) pairs,
// with the same message where they reject one, over curvatures from the smallest denormal to
// the largest double, of every sign, and non-finite ones.
TEST(CurvatureRule, PatchAndTheFreeFunctionsAgreeOnEveryTypeAndScale) {
  std::vector<double> values = {0.0, kNaN, kInf, -kInf};
  for (const double m : {kDenormMin, 1e-300, 1e-200, 1e-100, 0.5, 1.0, 2.0, 1e100, 1e200, 1e300,
                         std::numeric_limits<double>::max()}) {
    values.push_back(m);
    values.push_back(-m);
  }
  int accepted = 0;
  int rejected = 0;
  for (const SurfaceType surface : kAllSurfaceTypes) {
    for (const double kx : values) {
      for (const double ky : values) {
        const Eigen::Vector2d k(kx, ky);
        SCOPED_TRACE(std::string(ToString(surface)) + " k = [" + std::to_string(kx) + ", " +
                     std::to_string(ky) + "]");
        const std::optional<std::string> by_patch = PatchRejection(surface, k);
        EXPECT_EQ(by_patch, DistanceRejection(surface, k));
        EXPECT_EQ(by_patch, Rejection([&] { internal::RequireCurvatures(surface, k); }));
        (by_patch ? rejected : accepted) += 1;
      }
    }
  }
  // Every type accepts some of these pairs and rejects others.
  EXPECT_GT(accepted, 7 * 10);
  EXPECT_GT(rejected, 7 * 10);
}

TEST(CurvatureRule, MessagesNameTheCurvaturesAndTheRule) {
  const auto message = [](SurfaceType surface, const Eigen::Vector2d& k) {
    return Rejection([&] { internal::RequireCurvatures(surface, k); }).value_or("");
  };
  EXPECT_EQ(message(SurfaceType::kEllipticParaboloid, {1e-200, -2e-200}),
            "k = [1e-200, -2e-200]: an elliptic paraboloid has kx, ky of the same sign and "
            "kx != ky");
  EXPECT_EQ(message(SurfaceType::kHyperbolicParaboloid, {0.0, 1.0}),
            "k = [0, 1]: a hyperbolic paraboloid has kx, ky nonzero of opposite signs");
  EXPECT_EQ(message(SurfaceType::kSphere, {1.0, 2.0}),
            "k = [1, 2]: a sphere has k = [k, k], k != 0");
  EXPECT_EQ(message(SurfaceType::kCylinder, {2.0, 0.0}),
            "k = [2, 0]: a cylinder has k = [0, k], k != 0 (across its axis, local y)");
  EXPECT_NE(message(SurfaceType::kPlane, {kNaN, 0.0}).find("k[0]"), std::string::npos);
  EXPECT_NE(message(SurfaceType::kPlane, {0.0, kInf}).find("k[1]"), std::string::npos);
}

}  // namespace
}  // namespace foothold
