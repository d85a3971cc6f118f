// Spheres and cylinders: their anchoring, and when kAuto prefers them to a paraboloid
// (FitOptions::non_paraboloid_factor).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "foothold/fitting/surface_fit.h"
#include "foothold/patch/sampling.h"
#include "support/surface_sampler.h"

namespace foothold {
namespace {

Eigen::Vector3d Centroid(std::span<const Eigen::Vector3d> points) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) m += p;
  return m / static_cast<double>(points.size());
}

TEST(SphereFit, AnchorsTheApexAtTheSpherePointNearestTheCentroid) {
  std::mt19937_64 rng(51);
  for (double k : {-9.0, 6.0}) {  // a dome and a bowl
    const Patch patch = test::PatchInView(SurfaceType::kSphere, {k, k}, Boundary::Circle(0.1),
                                          Eigen::Vector3d(0.3, 0, 1), 1.0, 0.6, rng);
    const std::vector<Eigen::Vector3d> points = SampleUniform(patch, 300, rng);
    FitOptions options;
    options.surface = SurfaceChoice::kSphere;
    const SurfaceFit fit = FitSurface(points, options);
    ASSERT_EQ(fit.status, FitStatus::kConverged);
    ASSERT_EQ(fit.surface, SurfaceType::kSphere);
    EXPECT_NEAR(fit.k.x(), k, 1e-7);
    EXPECT_EQ(fit.k.x(), fit.k.y());
    const Eigen::Vector3d o = patch.apex_W() + patch.apex_normal_W() / k;  // the true centre
    const Eigen::Vector3d c = fit.X_WL.t();
    const Eigen::Vector3d n = fit.X_WL.R().col(2);
    EXPECT_NEAR((c - o).norm(), 1.0 / std::abs(k), 1e-9);
    // c, the centre and the centroid are collinear; the normal is the outward radial direction
    // (from the centre through c for a dome, toward the centre for a bowl), which is also the
    // fitted centre c + n / k.
    EXPECT_LT((c - o).normalized().cross((Centroid(points) - o).normalized()).norm(), 1e-9);
    EXPECT_LT((c + n / fit.k.x() - o).norm(), 1e-8);
    EXPECT_NEAR(fit.X_WL.r().z(), 0.0, 1e-12);  // minimal rotation from the world z
    EXPECT_GT(n.dot(-c), 0.0);                  // faces the sensor at the origin
  }
}

TEST(CylinderFit, TheAxisIsLocalXAndTheApexIsOnTheCentroidLine) {
  std::mt19937_64 rng(52);
  for (double k : {-9.0, 7.0}) {
    const Patch patch =
        test::PatchInView(SurfaceType::kCylinder, {0.0, k}, Boundary::Rectangle(0.12, 0.1),
                          Eigen::Vector3d(-0.2, 0.1, 1), 1.0, 0.6, rng);
    const std::vector<Eigen::Vector3d> points = SampleUniform(patch, 300, rng);
    FitOptions options;
    options.surface = SurfaceChoice::kCylinder;
    const SurfaceFit fit = FitSurface(points, options);
    ASSERT_EQ(fit.status, FitStatus::kConverged);
    ASSERT_EQ(fit.surface, SurfaceType::kCylinder);
    EXPECT_EQ(fit.k.x(), 0.0);
    EXPECT_NEAR(fit.k.y(), k, 1e-7);
    EXPECT_NEAR(std::abs(fit.X_WL.R().col(0).dot(patch.pose().R().col(0))), 1.0, 1e-10);
    // The apex on the cylinder, on the line through the centroid along the plane-fit normal.
    const Eigen::Vector3d a = patch.pose().R().col(0);
    const Eigen::Vector3d o = patch.apex_W() + patch.apex_normal_W() / k;
    const Eigen::Vector3d c = fit.X_WL.t();
    const Eigen::Vector3d radial = (c - o) - (c - o).dot(a) * a;
    EXPECT_NEAR(radial.norm(), 1.0 / std::abs(k), 1e-9);
    const Eigen::Vector3d m = Centroid(points);
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points) S += (p - m) * (p - m).transpose();
    const Eigen::Vector3d np =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvectors().col(0);
    EXPECT_LT((c - m).cross(np).norm(), 1e-9);
  }
}

// The fraction of `trials` noisy fits (300 points, 2.4 mm) of a patch that kAuto returns as
// `type`.
double AutoFraction(SurfaceType truth, const Eigen::Vector2d& k, const Boundary& boundary,
                    SurfaceType type, int n, const FitOptions& options, int trials) {
  std::mt19937_64 rng(53);
  int hits = 0;
  for (int t = 0; t < trials; ++t) {
    const Patch patch =
        test::PatchInView(truth, k, boundary, Eigen::Vector3d(0.2, 0.3, 1.0), 1.2, 0.5, rng);
    const SurfaceFit fit = FitSurface(
        test::SampleDepthCloud(patch, n, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng),
        options);
    hits += fit.surface == type;
  }
  return static_cast<double>(hits) / trials;
}

// Measured (200 trials, 300 points unless noted; percent returned as a sphere or cylinder):
//                                      default (factor 0.9)    factor 1
//   plane, 50 points                          0                  60.5
//   cylindric paraboloid k = 6                0
//   elliptic paraboloid (2, 5)                0
//   sphere   |k| r = 0.5  -> sphere           0                  89.0
//   sphere   |k| r = 0.8  -> sphere          15.0               100
//   sphere   |k| r = 0.95 -> sphere         100                 100
//   cylinder |k| d = 0.5  -> cylinder         0                  81.0
//   cylinder |k| d = 0.8  -> cylinder         2.5               100
//   cylinder |k| d = 0.95 -> cylinder       100                 100
// With factor 1 the extra freedom of a sphere or cylinder wins on pure noise (a plane is a
// sphere with k -> 0); 0.9 keeps those and the small caps (which a paraboloid fits as well) in
// the paraboloid family.
TEST(AutoChoice, ANonParaboloidOnlyWhenItFitsClearlyBetter) {
  const FitOptions defaults;
  constexpr int kTrials = 200;
  const auto other = [&](SurfaceType truth, const Eigen::Vector2d& k, const Boundary& b, int n) {
    return AutoFraction(truth, k, b, SurfaceType::kSphere, n, defaults, kTrials) +
           AutoFraction(truth, k, b, SurfaceType::kCylinder, n, defaults, kTrials);
  };
  EXPECT_LE(other(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.1), 50), 0.01);
  EXPECT_LE(other(SurfaceType::kCylindricParaboloid, {0, 6}, Boundary::Rectangle(0.1, 0.1), 300),
            0.01);
  EXPECT_LE(other(SurfaceType::kEllipticParaboloid, {2, 5}, Boundary::Ellipse(0.1, 0.1), 300),
            0.01);
  EXPECT_LE(AutoFraction(SurfaceType::kSphere, {-5, -5}, Boundary::Circle(0.1),
                         SurfaceType::kSphere, 300, defaults, kTrials),
            0.05);
  EXPECT_GE(AutoFraction(SurfaceType::kSphere, {-9.5, -9.5}, Boundary::Circle(0.1),
                         SurfaceType::kSphere, 300, defaults, kTrials),
            0.97);
  EXPECT_GE(AutoFraction(SurfaceType::kCylinder, {0, -9.5}, Boundary::Rectangle(0.1, 0.1),
                         SurfaceType::kCylinder, 300, defaults, kTrials),
            0.97);
  // A factor of 1 resolves the marginal caps but turns most noisy planes round.
  FitOptions eager;
  eager.non_paraboloid_factor = 1.0;
  EXPECT_GE(AutoFraction(SurfaceType::kSphere, {-8, -8}, Boundary::Circle(0.1),
                         SurfaceType::kSphere, 300, eager, kTrials),
            0.97);
  EXPECT_GE(AutoFraction(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.1), SurfaceType::kSphere,
                         50, eager, kTrials) +
                AutoFraction(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.1),
                             SurfaceType::kCylinder, 50, eager, kTrials),
            0.3);
}

TEST(AutoChoice, ReportsTheCandidatesItCompared) {
  std::mt19937_64 rng(54);
  const Patch patch = test::PatchInView(SurfaceType::kSphere, {-9.5, -9.5}, Boundary::Circle(0.1),
                                        Eigen::Vector3d(0, 0, 1), 1.0, 0.3, rng);
  const std::vector<Eigen::Vector3d> points =
      test::SampleDepthCloud(patch, 300, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
  const SurfaceFit fit = FitSurface(points);
  EXPECT_EQ(fit.surface, SurfaceType::kSphere);
  EXPECT_LT(fit.sphere_error_m, 0.9 * fit.paraboloid_error_m);
  EXPECT_LT(fit.sphere_error_m, fit.cylinder_error_m);
  EXPECT_GT(fit.sphere_error_m, 0.001);  // about the noise
  FitOptions sphere_only;
  sphere_only.surface = SurfaceChoice::kSphere;
  const SurfaceFit forced = FitSurface(points, sphere_only);
  EXPECT_TRUE(std::isnan(forced.paraboloid_error_m));
  EXPECT_TRUE(std::isnan(forced.cylinder_error_m));
  EXPECT_NEAR(forced.sphere_error_m, fit.sphere_error_m, 1e-9);
  EXPECT_NEAR(forced.k.x(), fit.k.x(), 1e-6);
  // The sphere kAuto chose (ranked on its error alone, then refined) has its covariance, as the
  // forced one does.
  ASSERT_TRUE(fit.has_covariance);
  ASSERT_TRUE(forced.has_covariance);
  ASSERT_EQ(fit.covariance.rows(), forced.covariance.rows());
  EXPECT_LT((fit.covariance - forced.covariance).norm(), 1e-3 * forced.covariance.norm());
}

}  // namespace
}  // namespace foothold
