// FitPatch: surface, boundary and the validation tests.
#include "foothold/fitting/patch_fit.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/patch/sampling.h"
#include "support/surface_sampler.h"
#include "support/type_cases.h"

namespace foothold {
namespace {

using Case = test::TypeCase;

std::vector<Case> Cases() { return test::FootholdScaleTypeCases(); }

// Worst relative error of the boundary parameters against the truth scaled by
// sqrt(coverage probability) (boundary_fit.h), lengths only.
double BoundaryError(const Boundary& fitted, const Boundary& truth, double probability) {
  const std::span<const double> a = fitted.parameters();
  const std::span<const double> b = truth.parameters();
  const std::size_t lengths = truth.type() == BoundaryType::kQuad ? 4 : b.size();
  double worst = 0.0;
  for (std::size_t i = 0; i < lengths; ++i) {
    worst = std::max(worst, std::abs(a[i] / (std::sqrt(probability) * b[i]) - 1.0));
  }
  return worst;
}

TEST(FitPatch, AcceptsEveryPatchTypeWithItsBoundary) {
  std::mt19937_64 rng(61);
  for (const Case& c : Cases()) {
    double worst = 0.0;
    int wrong_type = 0;  // a noisy plane is called curved in ~1-3% of fits (classification_test)
    for (int t = 0; t < 10; ++t) {
      const Patch truth = test::PatchInView(c.surface, c.k, c.boundary,
                                            Eigen::Vector3d(0.1, 0.2, 1.0), 1.2, 0.5, rng);
      const std::vector<Eigen::Vector3d> points =
          test::SampleDepthCloud(truth, 800, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
      FitOptions options;
      options.plane_boundary = c.boundary.type();
      const PatchFit fit = FitPatch(points, options);
      ASSERT_TRUE(fit.accepted()) << c.name << ": " << fit.message;
      ASSERT_TRUE(fit.patch.has_value());
      if (fit.patch->surface() != c.surface) {
        ++wrong_type;
        continue;
      }
      EXPECT_EQ(fit.patch->boundary().type(), c.boundary.type()) << c.name;
      EXPECT_EQ(fit.message, "accepted");
      EXPECT_LT(fit.rms_distance_m, 0.004) << c.name;
      EXPECT_GE(fit.coverage, 0.75) << c.name;
      EXPECT_TRUE(std::isfinite(fit.curvature_extent));
      EXPECT_TRUE(std::isnan(fit.rejected_value));
      if (c.boundary.type() != BoundaryType::kQuad) {
        worst = std::max(worst, BoundaryError(fit.patch->boundary(), c.boundary,
                                              options.boundary_coverage_probability));
      }
    }
    EXPECT_LE(wrong_type, 1) << c.name;
    // Boundaries from evenly spread points come back within a few percent (measured: at most
    // 7.4%, a cylinder's half-width; the moments of 800 points).
    EXPECT_LT(worst, 0.11) << c.name;
    RecordProperty(c.name + " boundary error", std::to_string(worst));
  }
}

void ExpectRejected(const PatchFit& fit, PatchRejection rejection, const std::string& message) {
  EXPECT_FALSE(fit.accepted());
  EXPECT_EQ(fit.rejection, rejection) << ToString(fit.rejection) << ": " << fit.message;
  EXPECT_NE(fit.message.find(message), std::string::npos) << fit.message;
}

std::vector<Eigen::Vector3d> PlanePoints(int n, double noise_m, std::mt19937_64& rng) {
  const Patch plane = test::PatchInView(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.1),
                                        Eigen::Vector3d(0, 0, 1), 1.0, 0.3, rng);
  return test::SampleDepthCloud(plane, n, Eigen::Vector3d::Zero(), {noise_m, 0.0, noise_m}, rng);
}

TEST(FitPatch, EachValidationTestRejectsOnItsOwnWithItsValue) {
  std::mt19937_64 rng(62);
  // 1. points
  {
    const PatchFit fit = FitPatch(PlanePoints(8, 0.002, rng));
    ExpectRejected(fit, PatchRejection::kTooFewPoints, "points 8 < min_points 10");
    EXPECT_EQ(fit.rejected_value, 8.0);
    EXPECT_EQ(fit.rejected_threshold, 10.0);
    EXPECT_FALSE(fit.patch.has_value());
  }
  // The surface fit: collinear points.
  {
    std::vector<Eigen::Vector3d> line;
    for (int i = 0; i < 40; ++i) line.push_back(Eigen::Vector3d(0.01 * i, 0.0, 1.0));
    ExpectRejected(FitPatch(line), PatchRejection::kSurfaceFit, "collinear_points");
  }
  const Patch elliptic =
      test::PatchInView(SurfaceType::kEllipticParaboloid, {2, 5}, Boundary::Ellipse(0.1, 0.08),
                        Eigen::Vector3d(0, 0, 1), 1.0, 0.3, rng);
  const std::vector<Eigen::Vector3d> points =
      test::SampleDepthCloud(elliptic, 800, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
  ASSERT_TRUE(FitPatch(points).accepted());
  // 2. curvature bounds
  {
    FitOptions o;
    o.max_curvature = 4.0;
    const PatchFit fit = FitPatch(points, o);
    ExpectRejected(fit, PatchRejection::kCurvatureBounds, "> max_curvature 4");
    EXPECT_NEAR(fit.rejected_value, 5.0, 0.5);
    EXPECT_FALSE(fit.patch.has_value());
    o = {};
    o.min_curvature = 2.5;
    ExpectRejected(FitPatch(points, o), PatchRejection::kCurvatureBounds, "< min_curvature 2.5");
  }
  // 3. curvature extent: 5 1/m over a ~10 cm radius is ~0.5.
  {
    FitOptions o;
    o.max_curvature_extent = 0.3;
    const PatchFit fit = FitPatch(points, o);
    ExpectRejected(fit, PatchRejection::kCurvatureExtent, "> max_curvature_extent 0.3");
    EXPECT_GT(fit.curvature_extent, 0.3);
    EXPECT_NEAR(fit.curvature_extent,
                fit.surface.k.y() * fit.patch->boundary().CircumscribedRadius(), 1e-12);
    EXPECT_TRUE(std::isnan(fit.rms_distance_m));  // not reached
  }
  // 4. residual: 2 cm noise.
  {
    const PatchFit fit = FitPatch(PlanePoints(500, 0.02, rng));
    ExpectRejected(fit, PatchRejection::kResidual, "> max_residual_m 0.01");
    EXPECT_GT(fit.rms_distance_m, 0.01);
    EXPECT_EQ(fit.rejected_value, fit.rms_distance_m);
    EXPECT_TRUE(fit.patch.has_value());
    EXPECT_TRUE(std::isnan(fit.coverage));
  }
  // 5. coverage: a ring of points, the circle over it has an empty middle.
  {
    const Patch plane = test::PatchInView(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.1),
                                          Eigen::Vector3d(0, 0, 1), 1.0, 0.3, rng);
    std::vector<Eigen::Vector3d> ring;
    for (const Eigen::Vector3d& p : SampleUniform(plane, 3000, rng)) {
      if ((p - plane.apex_W()).norm() > 0.075) ring.push_back(p);
    }
    const PatchFit fit = FitPatch(ring);
    ExpectRejected(fit, PatchRejection::kCoverage, "< min_coverage 0.75");
    EXPECT_LT(fit.coverage, 0.75);
    EXPECT_LT(fit.rms_distance_m, 1e-9);
  }
}

TEST(FitPatch, ABoundaryThatCannotBeFittedIsARejection) {
  // A plane quad needs a convex hull of at least 4 vertices: points on a triangle's edges and
  // inside it have 3.
  std::vector<Eigen::Vector3d> triangle;
  const Eigen::Vector3d a(0, 0, 1), b(0.1, 0, 1), c(0, 0.1, 1);
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0;
    triangle.push_back(a + t * (b - a));
    triangle.push_back(b + t * (c - b));
    triangle.push_back(c + t * (a - c));
    triangle.push_back(a + 0.3 * t * (b - a) + 0.3 * (1 - t) * (c - a));
  }
  FitOptions o;
  o.plane_boundary = BoundaryType::kQuad;
  const PatchFit fit = FitPatch(triangle, o);
  ASSERT_TRUE(fit.surface.HasSurface());
  ExpectRejected(fit, PatchRejection::kBoundaryFit, "boundary fit: ");
  EXPECT_FALSE(fit.patch.has_value());
}

TEST(FitPatch, NonFinitePointsAreIgnoredOrRejected) {
  std::mt19937_64 rng(63);
  std::vector<Eigen::Vector3d> points = PlanePoints(500, 0.002, rng);
  const PatchFit clean = FitPatch(points);
  for (int i = 0; i < 30; ++i) {
    points.push_back(Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  }
  const PatchFit dirty = FitPatch(points);
  ASSERT_TRUE(dirty.accepted()) << dirty.message;
  EXPECT_EQ(dirty.rms_distance_m, clean.rms_distance_m);
  EXPECT_EQ(dirty.coverage, clean.coverage);
  EXPECT_EQ(dirty.surface.num_dropped, 30);
  FitOptions strict;
  strict.drop_non_finite = false;
  ExpectRejected(FitPatch(points, strict), PatchRejection::kSurfaceFit, "non_finite_points");
}

TEST(FitPatch, InvalidPatchOptionsThrow) {
  const auto expect_throw = [](FitOptions o, const std::string& field) {
    try {
      FitPatch({}, o);
      ADD_FAILURE() << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("FitOptions." + field), std::string::npos) << e.what();
    }
  };
  FitOptions o;
  o.boundary_coverage_probability = 0.0;
  expect_throw(o, "boundary_coverage_probability");
  o = {};
  o.min_points = 0;
  expect_throw(o, "min_points");
  o = {};
  o.min_curvature = 2.0;
  o.max_curvature = 1.0;
  expect_throw(o, "min_curvature");
  o = {};
  o.max_curvature_extent = 0.0;
  expect_throw(o, "max_curvature_extent");
  o = {};
  o.max_residual_m = -1.0;
  expect_throw(o, "max_residual_m");
  o = {};
  o.min_coverage = 1.5;
  expect_throw(o, "min_coverage");
  o = {};
  o.coverage.target_cells = 0;
  expect_throw(o, "coverage.target_cells");
  o = {};
  o.plane_boundary = static_cast<BoundaryType>(7);
  expect_throw(o, "plane_boundary");
}

TEST(FitPatch, RejectionNames) {
  EXPECT_EQ(ToString(PatchRejection::kNone), "none");
  EXPECT_EQ(ToString(PatchRejection::kCoverage), "coverage");
  EXPECT_EQ(ToString(PatchRejection::kCurvatureExtent), "curvature_extent");
}

}  // namespace
}  // namespace foothold
