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
#include "support/random_patch.h"

namespace foothold {
namespace {

using test::LogUniform;
using test::RandomInt;
using test::Uniform;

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
  std::mt19937_64 rng(20261213);
  int contacts = 0;
  constexpr int kCases = 4000;
  for (int i = 0; i < kCases; ++i) {
    const Patch patch = test::RandomPatchOverWideRanges(rng);
    std::unique_ptr<Foot> foot;
    if (RandomInt(rng, 2) == 0) {
      foot =
          std::make_unique<RectangularFoot>(LogUniform(rng, 0.01, 1.0), LogUniform(rng, 0.01, 1.0));
    } else {
      foot = std::make_unique<SphericalFoot>(LogUniform(rng, 0.01, 1.0));
    }
    ContactQuery q;
    const auto [lo, hi] = patch.boundary().BoundingBox();
    if (RandomInt(rng, 2) == 0)
      q.offset_L = {Uniform(rng, lo.x(), hi.x()), Uniform(rng, lo.y(), hi.y())};
    if (RandomInt(rng, 3) == 0) q.yaw_rad = Uniform(rng, -10, 10);
    if (RandomInt(rng, 3) == 0)
      q.heading_W = Eigen::Vector3d(Uniform(rng, -1, 1), Uniform(rng, -1, 1), Uniform(rng, -1, 1));
    std::vector<Eigen::Vector3f> cloud;
    if (RandomInt(rng, 2) == 0) {
      for (int j = 0; j < 20; ++j) {
        cloud.push_back(patch
                            .SurfacePointWorld(Eigen::Vector2d(Uniform(rng, lo.x(), hi.x()),
                                                               Uniform(rng, lo.y(), hi.y())) *
                                               0.5)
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
