// Property: over wide random ranges (patch and foot sizes 1 cm .. 1 m, curvatures up to the
// physical limit |k| r = 1 of spheres and cylinders, paraboloid slopes |k| r up to 3, any pose
// within 1e3 m, offsets anywhere in the boundary's box, yaws anywhere) the contact analysis never
// throws for a valid query and never outputs a NaN or an infinity.
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/contact/contact_analysis.h"
#include "foothold/contact/rectangular_foot.h"
#include "foothold/contact/spherical_foot.h"

namespace foothold {
namespace {

class Rng {
 public:
  explicit Rng(unsigned seed) : rng_(seed) {}
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  double Log(double lo, double hi) { return std::exp(Uniform(std::log(lo), std::log(hi))); }
  double Sign() { return Uniform(0, 1) < 0.5 ? -1.0 : 1.0; }
  int Int(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

 private:
  std::mt19937_64 rng_;
};

Boundary RandomBoundary(BoundaryType type, Rng& rng) {
  switch (type) {
    case BoundaryType::kCircle:
      return Boundary::Circle(rng.Log(0.01, 1.0));
    case BoundaryType::kEllipse:
      return Boundary::Ellipse(rng.Log(0.01, 1.0), rng.Log(0.01, 1.0));
    case BoundaryType::kRectangle:
      return Boundary::Rectangle(rng.Log(0.01, 1.0), rng.Log(0.01, 1.0));
    case BoundaryType::kQuad:
      return Boundary::Quad(rng.Log(0.01, 1.0), rng.Log(0.01, 1.0), rng.Log(0.01, 1.0),
                            rng.Log(0.01, 1.0), rng.Uniform(1e-6, M_PI / 2 - 1e-6));
  }
  return Boundary::Circle(1.0);
}

// A random valid patch; spheres and cylinders reach |k| d = 1 exactly in a tenth of the cases.
Patch RandomPatch(Rng& rng) {
  const Pose X_WL(
      Eigen::Vector3d(rng.Uniform(-3, 3), rng.Uniform(-3, 3), rng.Uniform(-3, 3)),
      Eigen::Vector3d(rng.Uniform(-1e3, 1e3), rng.Uniform(-1e3, 1e3), rng.Uniform(-1e3, 1e3)));
  switch (rng.Int(7)) {
    case 0:
      return Patch(SurfaceType::kPlane, {0, 0},
                   RandomBoundary(static_cast<BoundaryType>(rng.Int(4)), rng), X_WL);
    case 1: {
      const Boundary b = RandomBoundary(BoundaryType::kEllipse, rng);
      const double r = b.CircumscribedRadius();
      const double kx = rng.Sign() * rng.Log(1e-3, 3.0) / r;
      double ky = std::copysign(rng.Log(1e-3, 3.0) / r, kx);
      if (ky == kx) ky *= 1.5;
      return Patch(SurfaceType::kEllipticParaboloid, {kx, ky}, b, X_WL);
    }
    case 2: {
      const Boundary b = RandomBoundary(BoundaryType::kEllipse, rng);
      const double r = b.CircumscribedRadius();
      const double kx = rng.Sign() * rng.Log(1e-3, 3.0) / r;
      return Patch(SurfaceType::kHyperbolicParaboloid,
                   {kx, -std::copysign(rng.Log(1e-3, 3.0) / r, kx)}, b, X_WL);
    }
    case 3: {
      const Boundary b = RandomBoundary(BoundaryType::kRectangle, rng);
      return Patch(SurfaceType::kCylindricParaboloid,
                   {0, rng.Sign() * rng.Log(1e-3, 3.0) / b.CircumscribedRadius()}, b, X_WL);
    }
    case 4: {
      const Boundary b = RandomBoundary(BoundaryType::kCircle, rng);
      const double k = rng.Sign() * rng.Log(1e-3, 3.0) / b.CircumscribedRadius();
      return Patch(SurfaceType::kCircularParaboloid, {k, k}, b, X_WL);
    }
    case 5: {
      const Boundary b = RandomBoundary(BoundaryType::kCircle, rng);
      const double limit = 1.0 / b.parameters()[0];
      const double k = rng.Sign() * (rng.Int(10) == 0 ? limit : rng.Uniform(1e-3, 1.0) * limit);
      return Patch(SurfaceType::kSphere, {k, k}, b, X_WL);
    }
    default: {
      const Boundary b = RandomBoundary(BoundaryType::kRectangle, rng);
      const double limit = 1.0 / b.parameters()[1];
      const double k = rng.Sign() * (rng.Int(10) == 0 ? limit : rng.Uniform(1e-3, 1.0) * limit);
      return Patch(SurfaceType::kCylinder, {0, k}, b, X_WL);
    }
  }
}

void ExpectFinite(const ContactAnalysis& a, const std::string& what) {
  for (const YawInterval& i : a.yaw_intervals) {
    ASSERT_TRUE(std::isfinite(i.lo) && std::isfinite(i.hi)) << what;
    ASSERT_TRUE(0 <= i.lo && i.lo <= i.hi && i.hi <= 2 * M_PI) << what;
  }
  if (!a.contact) {
    ASSERT_FALSE(a.reason.empty()) << what;
    ASSERT_NE(a.rejection, ContactRejection::kNone) << what << a.reason;
    ASSERT_NE(a.rejection, ContactRejection::kNotRepresentable) << what << a.reason;
    ASSERT_EQ(a.reason.find("not representable"), std::string::npos) << what << a.reason;
    return;
  }
  ASSERT_EQ(a.rejection, ContactRejection::kNone) << what;
  const Contact& c = *a.contact;
  ASSERT_TRUE(std::isfinite(c.yaw_rad) && std::isfinite(c.set.delta_m)) << what;
  for (const Eigen::Vector3d& p : c.set.AllPoints()) ASSERT_TRUE(p.allFinite()) << what;
  for (const Eigen::Vector3d& p : c.points_W) ASSERT_TRUE(p.allFinite()) << what;
  ASSERT_TRUE(c.X_WS.R().allFinite() && c.X_WS.t().allFinite()) << what;
  ASSERT_TRUE(std::isfinite(c.support.area_m2) && std::isfinite(c.support.width_m) &&
              std::isfinite(c.support.margin_m))
      << what;
  if (c.residual) {
    ASSERT_TRUE(std::isfinite(c.residual->rms_m)) << what;
    ASSERT_TRUE(c.residual->points_in_footprint == 0 || std::isfinite(c.residual->max_height_m))
        << what;
  }
}

TEST(ContactProperty, NoNanOrInfinityOverWideRandomRanges) {
  Rng rng(20261213);
  int contacts = 0;
  constexpr int kCases = 4000;
  for (int i = 0; i < kCases; ++i) {
    const Patch patch = RandomPatch(rng);
    std::unique_ptr<Foot> foot;
    if (rng.Int(2) == 0) {
      foot = std::make_unique<RectangularFoot>(rng.Log(0.01, 1.0), rng.Log(0.01, 1.0));
    } else {
      foot = std::make_unique<SphericalFoot>(rng.Log(0.01, 1.0));
    }
    ContactQuery q;
    const auto [lo, hi] = patch.boundary().BoundingBox();
    if (rng.Int(2) == 0) q.offset_L = {rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y())};
    if (rng.Int(3) == 0) q.yaw_rad = rng.Uniform(-10, 10);
    if (rng.Int(3) == 0)
      q.heading_W = Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    std::vector<Eigen::Vector3f> cloud;
    if (rng.Int(2) == 0) {
      for (int j = 0; j < 20; ++j) {
        cloud.push_back(
            patch
                .SurfacePointWorld(
                    Eigen::Vector2d(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y())) * 0.5)
                .cast<float>());
      }
      q.cloud_W = std::span<const Eigen::Vector3f>(cloud);
    }
    const std::string what = "case " + std::to_string(i) + ": " +
                             std::string(ToString(patch.surface())) + " " + foot->Description();
    ContactAnalysis a;
    ASSERT_NO_THROW(a = AnalyzeContact(patch, *foot, q)) << what;
    ExpectFinite(a, what);
    if (HasFatalFailure()) return;
    contacts += a.contact.has_value() ? 1 : 0;
  }
  // Not vacuous: many random feet fit and are placed.
  EXPECT_GT(contacts, kCases / 5);
}

}  // namespace
}  // namespace foothold
