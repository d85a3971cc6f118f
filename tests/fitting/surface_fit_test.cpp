// FitSurface: orientation, canonical form, degenerate input, options, solver tolerances.
#include "foothold/fitting/surface_fit.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "foothold/geometry/so3.h"
#include "foothold/patch/sampling.h"
#include "support/surface_sampler.h"

namespace foothold {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Patch EllipticPatch(std::mt19937_64& rng, const Eigen::Vector2d& k = {2.0, 5.0}) {
  return test::PatchInView(SurfaceType::kEllipticParaboloid, k, Boundary::Ellipse(0.1, 0.08),
                           Eigen::Vector3d(0.3, 0.2, 1.0), 1.2, 0.5, rng);
}

void ExpectNoSurface(const SurfaceFit& fit, FitStatus status) {
  EXPECT_EQ(fit.status, status) << ToString(fit.status);
  EXPECT_FALSE(fit.HasSurface());
  EXPECT_TRUE(fit.k.allFinite());
  EXPECT_TRUE(fit.X_WL.t().allFinite());
  EXPECT_FALSE(fit.has_covariance);
  EXPECT_TRUE(fit.covariance.isZero());
}

TEST(FitSurface, AnExactPlaneFacesTheViewpoint) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Patch plane = test::PatchInView(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.1),
                                          Eigen::Vector3d(0.1, -0.4, 1.0), 1.5, 1.0, rng);
    const std::vector<Eigen::Vector3d> points = SampleUniform(plane, 200, rng);
    const Eigen::Vector3d n = plane.apex_normal_W();
    for (double side : {1.0, -1.0}) {
      FitOptions options;
      options.viewpoint_W = plane.apex_W() + side * 2.0 * n;
      const SurfaceFit fit = FitSurface(points, options);
      ASSERT_EQ(fit.status, FitStatus::kConverged);
      EXPECT_EQ(fit.surface, SurfaceType::kPlane);
      EXPECT_EQ(fit.k, Eigen::Vector2d::Zero());
      EXPECT_NEAR(fit.X_WL.R().col(2).dot(side * n), 1.0, 1e-12);
      // The apex is on the plane; the spin is the minimal rotation from the world z axis.
      EXPECT_NEAR(n.dot(fit.X_WL.t() - plane.apex_W()), 0.0, 1e-12);
      EXPECT_NEAR(fit.X_WL.r().z(), 0.0, 1e-12);
      EXPECT_LT(fit.rms_distance_m, 1e-12);
      EXPECT_EQ(fit.num_points, 200);
    }
  }
}

TEST(FitSurface, TheViewpointSideSetsTheCurvatureSigns) {
  std::mt19937_64 rng(2);
  const Patch patch = EllipticPatch(rng);
  const std::vector<Eigen::Vector3d> points = SampleUniform(patch, 300, rng);
  FitOptions options;
  options.constrain_apex = false;  // the exact apex is then representable
  const Eigen::Vector3d n = patch.apex_normal_W();
  for (double side : {1.0, -1.0}) {
    options.viewpoint_W = patch.apex_W() + side * 3.0 * n;
    const SurfaceFit fit = FitSurface(points, options);
    ASSERT_EQ(fit.status, FitStatus::kConverged);
    EXPECT_EQ(fit.surface, SurfaceType::kEllipticParaboloid);
    EXPECT_NEAR(fit.k.x(), side * 2.0, 1e-8);
    EXPECT_NEAR(fit.k.y(), side * 5.0, 1e-8);
    EXPECT_NEAR(fit.X_WL.R().col(2).dot(side * n), 1.0, 1e-10);
    // The free apex is the weakest direction (it slides with the tilt): the solve stops on
    // parameter_tolerance with it some nanometers off.
    EXPECT_LT((fit.X_WL.t() - patch.apex_W()).norm(), 1e-7);
  }
}

TEST(FitSurface, CurvaturesComeOutInCanonicalOrder) {
  // The same surface given with |kx| > |ky|: the fit reports (2, 5) with local x along the old y.
  std::mt19937_64 rng(3);
  for (const Eigen::Vector2d& k : {Eigen::Vector2d(5.0, 2.0), Eigen::Vector2d(-6.0, 3.0)}) {
    const SurfaceType type =
        k.x() * k.y() > 0 ? SurfaceType::kEllipticParaboloid : SurfaceType::kHyperbolicParaboloid;
    const Patch patch = test::PatchInView(type, k, Boundary::Ellipse(0.08, 0.1),
                                          Eigen::Vector3d(0, 0, 1), 1.0, 0.4, rng);
    FitOptions options;
    options.constrain_apex = false;
    const SurfaceFit fit = FitSurface(SampleUniform(patch, 300, rng), options);
    ASSERT_EQ(fit.status, FitStatus::kConverged);
    EXPECT_EQ(fit.surface, type);
    EXPECT_NEAR(fit.k.x(), k.y(), 1e-8);
    EXPECT_NEAR(fit.k.y(), k.x(), 1e-8);
    EXPECT_NEAR(std::abs(fit.X_WL.R().col(0).dot(patch.pose().R().col(1))), 1.0, 1e-9);
    // Of the two frames R and R Rz(pi), the one with the smaller angle.
    const Eigen::Matrix3d turned = fit.X_WL.R() * Eigen::Vector3d(-1, -1, 1).asDiagonal();
    EXPECT_LE(fit.X_WL.r().norm(), Log(turned).norm() + 1e-12);
  }
}

TEST(FitSurface, TheConstrainedApexLiesOnTheCentroidLineOfThePlaneFit) {
  std::mt19937_64 rng(4);
  const Patch patch = EllipticPatch(rng);
  const std::vector<Eigen::Vector3d> points =
      test::SampleDepthCloud(patch, 400, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) m += p;
  m /= static_cast<double>(points.size());
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) S += (p - m) * (p - m).transpose();
  const Eigen::Vector3d n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvectors().col(0);
  const SurfaceFit fit = FitSurface(points);
  ASSERT_EQ(fit.status, FitStatus::kConverged);
  EXPECT_LT((fit.X_WL.t() - m).cross(n).norm(), 1e-12);
  FitOptions free;
  free.constrain_apex = false;
  const SurfaceFit unconstrained = FitSurface(points, free);
  EXPECT_GT((unconstrained.X_WL.t() - m).cross(n).norm(), 1e-4);
}

TEST(FitSurface, DegenerateInputIsAStatusNeverACrash) {
  ExpectNoSurface(FitSurface({}), FitStatus::kTooFewPoints);
  const std::vector<Eigen::Vector3d> one = {Eigen::Vector3d(1, 2, 3)};
  ExpectNoSurface(FitSurface(one), FitStatus::kTooFewPoints);

  // Fewer points than the models need: p + 1 (plane 4, paraboloid 7 or 9).
  std::vector<Eigen::Vector3d> square = {{0, 0, 1},        {0.1, 0, 1},     {0, 0.1, 1},
                                         {0.1, 0.1, 1.01}, {0.05, 0.02, 1}, {0.02, 0.07, 1}};
  FitOptions plane;
  plane.surface = SurfaceChoice::kPlane;
  ExpectNoSurface(FitSurface(std::span(square).first(3), plane), FitStatus::kTooFewPoints);
  EXPECT_EQ(FitSurface(std::span(square).first(4), plane).status, FitStatus::kConverged);
  ExpectNoSurface(FitSurface(square), FitStatus::kTooFewPoints);  // 6 < 7
  square.push_back({0.08, 0.03, 1.0});
  EXPECT_TRUE(FitSurface(square).HasSurface());
  FitOptions free;
  free.constrain_apex = false;
  ExpectNoSurface(FitSurface(square, free), FitStatus::kTooFewPoints);  // 7 < 9

  const std::vector<Eigen::Vector3d> coincident(50, Eigen::Vector3d(0.3, -0.2, 1.1));
  ExpectNoSurface(FitSurface(coincident), FitStatus::kCoincidentPoints);
  std::vector<Eigen::Vector3d> jitter;  // within a micrometer
  for (int i = 0; i < 50; ++i)
    jitter.push_back(coincident[0] + 1e-7 * Eigen::Vector3d(i % 3, i % 5, i % 7));
  ExpectNoSurface(FitSurface(jitter), FitStatus::kCoincidentPoints);

  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 50; ++i)
    line.push_back(Eigen::Vector3d(1, 2, 3) + 0.01 * i * Eigen::Vector3d(1, -1, 0.5));
  ExpectNoSurface(FitSurface(line), FitStatus::kCollinearPoints);
  std::vector<Eigen::Vector3d> strip = line;  // 1e-4 of its length wide
  for (int i = 0; i < 50; ++i)
    strip[static_cast<std::size_t>(i)] += 5e-5 * (i % 2 ? 1.0 : -1.0) * Eigen::Vector3d(0, 0, 1);
  ExpectNoSurface(FitSurface(strip), FitStatus::kCollinearPoints);
  FitOptions lax;
  lax.collinear_tolerance = 0.0;
  EXPECT_TRUE(FitSurface(strip, lax).HasSurface() ||
              FitSurface(strip, lax).status == FitStatus::kNumericalFailure);
}

TEST(FitSurface, NonFinitePointsAreDroppedOrRejected) {
  std::mt19937_64 rng(5);
  const Patch patch = EllipticPatch(rng);
  const std::vector<Eigen::Vector3d> clean =
      test::SampleDepthCloud(patch, 300, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
  std::vector<Eigen::Vector3d> dirty;
  int bad = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    if (i % 17 == 3) {
      dirty.push_back(Eigen::Vector3d(kNaN, 0, 0));
      dirty.push_back(Eigen::Vector3d(0, kInf, 1));
      dirty.push_back(Eigen::Vector3d(0, 1, -kInf));
      bad += 3;
    }
    dirty.push_back(clean[i]);
  }
  const SurfaceFit a = FitSurface(clean);
  const SurfaceFit b = FitSurface(dirty);
  ASSERT_TRUE(b.HasSurface());
  EXPECT_EQ(b.num_dropped, bad);
  EXPECT_EQ(b.num_points, 300);
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.X_WL.t(), b.X_WL.t());
  FitOptions strict;
  strict.drop_non_finite = false;
  ExpectNoSurface(FitSurface(dirty, strict), FitStatus::kNonFinitePoints);
  const std::vector<Eigen::Vector3d> all_bad(20, Eigen::Vector3d(kNaN, kNaN, kNaN));
  const SurfaceFit none = FitSurface(all_bad);
  ExpectNoSurface(none, FitStatus::kTooFewPoints);
  EXPECT_EQ(none.num_dropped, 20);
}

TEST(FitSurface, SubsamplingIsDeterministicAndEvenlySpread) {
  std::mt19937_64 rng(6);
  const Patch patch = EllipticPatch(rng);
  const std::vector<Eigen::Vector3d> points =
      test::SampleDepthCloud(patch, 1000, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
  FitOptions options;
  options.max_points = 150;
  std::vector<Eigen::Vector3d> picked;
  for (std::size_t i = 0; i < 150; ++i) picked.push_back(points[i * 1000 / 150]);
  const SurfaceFit a = FitSurface(points, options);
  const SurfaceFit b = FitSurface(picked);
  EXPECT_EQ(a.num_points, 150);
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.X_WL.t(), b.X_WL.t());
  EXPECT_EQ(FitSurface(points, options).k, a.k);  // the same every time
  options.max_points = 5000;                      // more than there are: all of them
  EXPECT_EQ(FitSurface(points, options).num_points, 1000);
}

TEST(FitSurface, FarFromTheOriginGivesTheSameSurface) {
  std::mt19937_64 rng(7);
  const Patch patch = EllipticPatch(rng);
  std::vector<Eigen::Vector3d> points =
      test::SampleDepthCloud(patch, 400, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
  const SurfaceFit near = FitSurface(points);
  const Eigen::Vector3d offset(3e3, -4e3, 1e3);
  for (Eigen::Vector3d& p : points) p += offset;
  FitOptions options;
  options.viewpoint_W = offset;
  const SurfaceFit far = FitSurface(points, options);
  ASSERT_TRUE(far.HasSurface());
  EXPECT_EQ(far.surface, near.surface);
  // Coordinates of 5e3 m carry ~1e-12 m of rounding, on a 0.1 m patch ~1e-11 relative.
  EXPECT_LT((far.k - near.k).norm(), 1e-6);
  EXPECT_LT((far.X_WL.t() - offset - near.X_WL.t()).norm(), 1e-8);
}

TEST(FitSurface, IterationLimitIsAStatusWithASurface) {
  std::mt19937_64 rng(8);
  const Patch patch = EllipticPatch(rng);
  FitOptions options;
  options.max_iterations = 1;
  options.surface = SurfaceChoice::kParaboloid;
  const SurfaceFit fit = FitSurface(
      test::SampleDepthCloud(patch, 300, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng),
      options);
  EXPECT_EQ(fit.status, FitStatus::kMaxIterations);
  EXPECT_TRUE(fit.HasSurface());
  EXPECT_EQ(fit.last_solve.termination, LmTermination::kMaxIterations);
}

// The default function_tolerance (1e-6) stops close enough: the parameters differ from a solve
// run to rounding (all tolerances 0) by under 1% of their standard deviation.
TEST(FitSurface, DefaultToleranceStopsWellWithinTheStatisticalError) {
  std::mt19937_64 rng(9);
  double worst = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector2d k = trial % 2 ? Eigen::Vector2d(2.0, 5.0) : Eigen::Vector2d(-3.0, 4.0);
    const SurfaceType type =
        trial % 2 ? SurfaceType::kEllipticParaboloid : SurfaceType::kHyperbolicParaboloid;
    const Patch patch = test::PatchInView(type, k, Boundary::Ellipse(0.1, 0.08),
                                          Eigen::Vector3d(0.2, 0.1, 1.0), 1.2, 0.5, rng);
    const std::vector<Eigen::Vector3d> points = test::SampleDepthCloud(
        patch, 60 + 20 * trial, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
    FitOptions options;
    options.surface = SurfaceChoice::kParaboloid;
    options.constrain_apex = trial % 4 < 2;
    const SurfaceFit fit = FitSurface(points, options);
    options.function_tolerance = 0.0;
    options.parameter_tolerance = 0.0;
    options.gradient_tolerance = 0.0;
    options.max_iterations = 200;
    const SurfaceFit tight = FitSurface(points, options);
    ASSERT_TRUE(fit.has_covariance);
    ASSERT_EQ(fit.surface, tight.surface);
    Eigen::Matrix<double, 8, 1> d;
    d.head<2>() = fit.k - tight.k;
    d.segment<3>(2) = Log(tight.X_WL.R().transpose() * fit.X_WL.R());
    d.tail<3>() = tight.X_WL.R().transpose() * (fit.X_WL.t() - tight.X_WL.t());
    for (int i = 0; i < 8; ++i) {
      const double sigma = std::sqrt(tight.covariance(i, i));
      if (sigma > 0.0) worst = std::max(worst, std::abs(d(i)) / sigma);
    }
  }
  EXPECT_LT(worst, 0.01);
  RecordProperty("worst_error_in_sigmas", std::to_string(worst));
}

TEST(FitSurface, CovarianceIsSymmetricPositiveSemidefiniteAndZeroInFixedDirections) {
  std::mt19937_64 rng(10);
  const Patch plane = test::PatchInView(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.1),
                                        Eigen::Vector3d(0, 0, 1), 1.0, 0.5, rng);
  FitOptions options;
  options.surface = SurfaceChoice::kPlane;
  const SurfaceFit fit = FitSurface(
      test::SampleDepthCloud(plane, 200, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng),
      options);
  ASSERT_TRUE(fit.has_covariance);
  const Eigen::Matrix<double, 8, 8>& C = fit.covariance;
  EXPECT_LT((C - C.transpose()).norm(), 1e-15 * C.norm());
  using Matrix8d = Eigen::Matrix<double, 8, 8>;
  const double smallest = Eigen::SelfAdjointEigenSolver<Matrix8d>(C).eigenvalues().minCoeff();
  EXPECT_GT(smallest, -1e-12 * C.norm());
  // A plane fits its tilt and its height; k, the spin and the in-plane apex are not fitted.
  for (int i : {kCovKx, kCovKy, kCovCx, kCovCy}) {
    EXPECT_LT(C.row(i).norm(), 1e-12 * C.norm()) << i;
  }
  for (int i : {kCovThetaX, kCovThetaY, kCovCz}) EXPECT_GT(C(i, i), 0.0) << i;
}

TEST(FitOptions, EveryInvalidOptionThrowsNamingItself) {
  const auto expect_throw = [](FitOptions o, const std::string& field) {
    try {
      o.Validate();
      ADD_FAILURE() << field << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("FitOptions." + field), std::string::npos) << e.what();
    }
    EXPECT_THROW(FitSurface({}, o), std::invalid_argument);
  };
  FitOptions o;
  o.surface = static_cast<SurfaceChoice>(9);
  expect_throw(o, "surface");
  o = {};
  o.robust_loss = static_cast<RobustLoss>(-1);
  expect_throw(o, "robust_loss");
  o = {};
  o.curvature_tolerance = -0.1;
  expect_throw(o, "curvature_tolerance");
  o = {};
  o.curvature_significance = kNaN;
  expect_throw(o, "curvature_significance");
  o = {};
  o.non_paraboloid_factor = 0.0;
  expect_throw(o, "non_paraboloid_factor");
  o.non_paraboloid_factor = 1.5;
  expect_throw(o, "non_paraboloid_factor");
  o = {};
  o.viewpoint_W.y() = kInf;
  expect_throw(o, "viewpoint_W[1]");
  o = {};
  o.robust_scale_m = -1e-3;
  expect_throw(o, "robust_scale_m");
  o = {};
  o.max_points = -1;
  expect_throw(o, "max_points");
  o = {};
  o.coincident_tolerance_m = kNaN;
  expect_throw(o, "coincident_tolerance_m");
  o = {};
  o.collinear_tolerance = 1.0;
  expect_throw(o, "collinear_tolerance");
  o = {};
  o.max_iterations = 0;
  expect_throw(o, "max_iterations");
  o = {};
  o.function_tolerance = -1.0;
  expect_throw(o, "function_tolerance");
  o = {};
  o.parameter_tolerance = kInf;
  expect_throw(o, "parameter_tolerance");
  o = {};
  o.gradient_tolerance = -kInf;
  expect_throw(o, "gradient_tolerance");
  FitOptions{}.Validate();
}

TEST(FitOptions, NamesRoundTrip) {
  for (SurfaceChoice c : {SurfaceChoice::kAuto, SurfaceChoice::kPlane, SurfaceChoice::kParaboloid,
                          SurfaceChoice::kSphere, SurfaceChoice::kCylinder}) {
    EXPECT_EQ(SurfaceChoiceFromString(ToString(c)), c);
  }
  EXPECT_THROW(SurfaceChoiceFromString("torus"), std::invalid_argument);
  EXPECT_EQ(ToString(FitStatus::kConverged), "converged");
  EXPECT_EQ(ToString(FitStatus::kCollinearPoints), "collinear_points");
  EXPECT_EQ(ToString(FitStatus::kNumericalFailure), "numerical_failure");
}

}  // namespace
}  // namespace foothold
