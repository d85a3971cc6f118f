// The curvature classification (FitOptions::curvature_tolerance and curvature_significance) and
// the constrained refit of the chosen type.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/fitting/quadric_model.h"
#include "foothold/fitting/surface_fit.h"
#include "foothold/geometry/so3.h"
#include "foothold/patch/sampling.h"
#include "support/surface_sampler.h"

namespace foothold {
namespace {

// The fraction of fits of `trials` noisy neighborhoods (10 cm patches at 1.2 m, 2.4 mm depth
// noise) that come out as `type`, for a cylindric paraboloid of curvature k (a plane if k = 0).
double FractionOf(SurfaceType type, double k, int n, const FitOptions& options, int trials) {
  std::mt19937_64 rng(5);
  int hits = 0;
  for (int t = 0; t < trials; ++t) {
    const bool plane = k == 0.0;
    const Patch patch =
        test::PatchInView(plane ? SurfaceType::kPlane : SurfaceType::kCylindricParaboloid, {0.0, k},
                          plane ? Boundary::Circle(0.1) : Boundary::Rectangle(0.09, 0.09),
                          Eigen::Vector3d(0.3, 0.2, 1.0), 1.2, 0.5, rng);
    const SurfaceFit fit = FitSurface(
        test::SampleDepthCloud(patch, n, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng),
        options);
    hits += fit.surface == type;
  }
  return static_cast<double>(hits) / trials;
}

// Why ktol alone cannot work and what the defaults do instead. Measured with 400 trials each
// (percent of fits of the true type):
//
//                       defaults (ktol 0.1, z 3)   ktol 0.1 alone   ktol 1 alone
//   plane,   n =  50           97.2                     0.5             99.0
//   plane,   n = 100           97.8                     3.8            100
//   plane,   n = 500           98.8                    33.8            100
//   k = 2,   n =  50           98.2                    26.5             99.0
//   k = 1,   n = 100           92.0                    36.5             50.0
//   k = 1,   n = 500           99.8                    69.8             53.2
//   k = 0.5, n = 500           98.0                    69.5              0
//
// (ktol 0.1 alone loses curved fits to the circular and elliptic types, whose noise-level
// curvature differences it takes for real; ktol 1 alone flattens what 500 points resolve.)
TEST(Classification, SignificanceKeepsPlanesFlatAndResolvesWhatThePointsResolve) {
  constexpr int kTrials = 400;
  FitOptions defaults;
  defaults.surface = SurfaceChoice::kParaboloid;
  FitOptions matlab = defaults;
  matlab.curvature_significance = 0.0;
  matlab.curvature_tolerance = 0.1;
  FitOptions original_cpp = matlab;
  original_cpp.curvature_tolerance = 1.0;

  for (int n : {50, 100, 500}) {
    EXPECT_GE(FractionOf(SurfaceType::kPlane, 0.0, n, defaults, kTrials), 0.95) << n;
  }
  EXPECT_GE(FractionOf(SurfaceType::kCylindricParaboloid, 2.0, 50, defaults, kTrials), 0.95);
  EXPECT_GE(FractionOf(SurfaceType::kCylindricParaboloid, 1.0, 500, defaults, kTrials), 0.97);
  EXPECT_GE(FractionOf(SurfaceType::kCylindricParaboloid, 0.5, 500, defaults, kTrials), 0.95);

  EXPECT_LT(FractionOf(SurfaceType::kPlane, 0.0, 50, matlab, kTrials), 0.05);
  EXPECT_LT(FractionOf(SurfaceType::kPlane, 0.0, 500, matlab, kTrials), 0.5);
  EXPECT_LT(FractionOf(SurfaceType::kCylindricParaboloid, 1.0, 500, original_cpp, kTrials), 0.6);
  EXPECT_LT(FractionOf(SurfaceType::kCylindricParaboloid, 0.5, 500, original_cpp, kTrials), 0.05);
}

// Noise-free points of a paraboloid with curvatures k, fitted with ktol 0.1 and no significance
// test (so that only the rule order decides).
SurfaceFit FitExact(const Eigen::Vector2d& k, std::mt19937_64& rng) {
  const SurfaceType type =
      k.x() * k.y() < 0 ? SurfaceType::kHyperbolicParaboloid : SurfaceType::kEllipticParaboloid;
  const Patch patch = test::PatchInView(type, k, Boundary::Ellipse(0.1, 0.1),
                                        Eigen::Vector3d(0, 0.3, 1), 1.0, 0.4, rng);
  FitOptions options;
  options.surface = SurfaceChoice::kParaboloid;
  options.curvature_significance = 0.0;
  options.curvature_tolerance = 0.1;
  options.constrain_apex = false;
  return FitSurface(SampleUniform(patch, 400, rng), options);
}

TEST(Classification, RulesApplyInOrderAndTheSmallerChangeWins) {
  std::mt19937_64 rng(6);
  struct Case {
    Eigen::Vector2d k;
    SurfaceType expected;
  };
  const Case cases[] = {
      {{0.05, 0.08}, SurfaceType::kPlane},
      {{-0.06, 0.07}, SurfaceType::kPlane},
      {{0.05, 2.0}, SurfaceType::kCylindricParaboloid},
      {{-0.2, 0.05}, SurfaceType::kCylindricParaboloid},  // |kx - ky| = 0.25: not circular
      {{0.095, 0.5}, SurfaceType::kCylindricParaboloid},
      {{1.0, 1.05}, SurfaceType::kCircularParaboloid},
      // Both step-2 tests pass: min |k| against |kx - ky| / 2.
      {{0.09, 0.11}, SurfaceType::kCircularParaboloid},   // 0.01 < 0.09
      {{0.06, 0.15}, SurfaceType::kCircularParaboloid},   // 0.045 < 0.06
      {{0.02, 0.11}, SurfaceType::kCylindricParaboloid},  // 0.02 < 0.045
      {{-0.3, 0.35}, SurfaceType::kHyperbolicParaboloid},
      {{2.0, 2.2}, SurfaceType::kEllipticParaboloid},
  };
  for (const Case& c : cases) {
    const SurfaceFit fit = FitExact(c.k, rng);
    ASSERT_TRUE(fit.HasSurface());
    EXPECT_EQ(fit.surface, c.expected) << c.k.transpose() << " -> " << ToString(fit.surface);
  }
}

// The cost sum f_i^2 of the returned surface in world parameters b = (K, r, c).
double Cost(const SurfaceFit& fit, const Eigen::Matrix3d& R, const Eigen::Vector3d& c,
            const Eigen::Vector2d& k, std::span<const Eigen::Vector3d> points) {
  QuadricVector b;
  b << k.x(), k.y(), 0.0, Log(R), c;
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) sum += std::pow(QuadricResidual(b, p), 2);
  (void)fit;
  return sum;
}

// The returned parameters are the least-squares optimum of the chosen type: no perturbation that
// keeps the type (a common k for circular, kx = 0 for cylindric) lowers the cost.
TEST(Classification, TheRefitIsTheOptimumOfTheChosenType) {
  std::mt19937_64 rng(7);
  for (const Eigen::Vector2d& k : {Eigen::Vector2d(1.0, 1.3), Eigen::Vector2d(0.1, 3.0)}) {
    const Patch patch =
        test::PatchInView(SurfaceType::kEllipticParaboloid, k, Boundary::Ellipse(0.1, 0.1),
                          Eigen::Vector3d(0, 0, 1), 1.0, 0.4, rng);
    const std::vector<Eigen::Vector3d> points =
        test::SampleDepthCloud(patch, 500, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
    FitOptions options;
    options.surface = SurfaceChoice::kParaboloid;
    options.constrain_apex = false;
    options.curvature_tolerance = 0.5;  // makes (1, 1.3) circular and (0.1, 3) cylindric
    options.curvature_significance = 0.0;
    options.function_tolerance = 1e-12;
    const SurfaceFit fit = FitSurface(points, options);
    ASSERT_TRUE(fit.HasSurface());
    const bool circular = fit.surface == SurfaceType::kCircularParaboloid;
    ASSERT_TRUE(circular || fit.surface == SurfaceType::kCylindricParaboloid);
    const Eigen::Matrix3d R = fit.X_WL.R();
    const Eigen::Vector3d c = fit.X_WL.t();
    const double best = Cost(fit, R, c, fit.k, points);
    const double h = 1e-4;
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector2d dk = circular ? Eigen::Vector2d(h, h) : Eigen::Vector2d(0.0, h);
      EXPECT_GE(Cost(fit, R, c, fit.k + sign * dk, points), best);
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Matrix3d turned = R * Exp(sign * h * Eigen::Vector3d::Unit(axis));
        EXPECT_GE(Cost(fit, turned, c, fit.k, points), best * (1 - 1e-12)) << axis;
        EXPECT_GE(Cost(fit, R, c + sign * h * R.col(axis), fit.k, points), best * (1 - 1e-12));
      }
    }
  }
}

}  // namespace
}  // namespace foothold
