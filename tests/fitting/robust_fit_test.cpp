// Robust losses against 5% gross outliers.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/fitting/surface_fit.h"
#include "support/surface_sampler.h"

namespace foothold {
namespace {

struct Errors {
  double k = 0.0;       // RMS |k - k_true| (1/m)
  double normal = 0.0;  // RMS angle (rad) to the true normal at the fitted apex
  int wrong_type = 0;
};

// Over `trials` elliptic patches (k = (2, 5), 10 cm, 500 points, 2.4 mm depth noise): every 20th
// point (5%) moved along its ray by 2 to 10 cm, toward the sensor (`one_sided`) or either way.
void Measure(const FitOptions& options, bool outliers, bool one_sided, int trials, Errors* e) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> offset(0.02, 0.10);
  for (int t = 0; t < trials; ++t) {
    const Patch patch =
        test::PatchInView(SurfaceType::kEllipticParaboloid, {2, 5}, Boundary::Ellipse(0.1, 0.08),
                          Eigen::Vector3d(0.2, -0.1, 1.0), 1.2, 0.4, rng);
    std::vector<Eigen::Vector3d> points =
        test::SampleDepthCloud(patch, 500, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
    for (std::size_t i = 0; i < points.size(); i += 20) {
      const double sign = one_sided || i % 40 == 0 ? -1.0 : 1.0;
      const double d = offset(rng);
      if (outliers) points[i] *= 1.0 + sign * d / points[i].norm();
    }
    const SurfaceFit fit = FitSurface(points, options);
    ASSERT_TRUE(fit.HasSurface());
    const Eigen::Vector3d u = patch.pose().ToLocal(fit.X_WL.t());
    const double cosine = fit.X_WL.R().col(2).dot(patch.NormalWorld(u.head<2>()));
    e->k += (fit.k - patch.k()).squaredNorm() / trials;
    e->normal += std::pow(std::acos(std::min(1.0, cosine)), 2) / trials;
    e->wrong_type += fit.surface != SurfaceType::kEllipticParaboloid;
  }
  e->k = std::sqrt(e->k);
  e->normal = std::sqrt(e->normal);
}

FitOptions WithLoss(RobustLoss loss) {
  FitOptions o;
  o.surface = SurfaceChoice::kParaboloid;
  o.robust_loss = loss;
  return o;
}

// Measured over 40 trials (RMS |dk| in 1/m, RMS normal error in rad, fits of the wrong type):
//                      two-sided outliers          one-sided (toward the sensor)
//   clean, plain       0.209  0.0035   0            0.209  0.0035   0
//   5%,    plain       2.674  0.0326  32            1.660  0.0339  15
//   5%,    Huber       0.254  0.0044   0            0.244  0.0050   0
//   5%,    Cauchy      0.218  0.0038   0            0.217  0.0039   0
TEST(RobustFit, RecoversCurvatureAndNormalFromFivePercentGrossOutliers) {
  constexpr int kTrials = 40;
  for (bool one_sided : {false, true}) {
    Errors clean, plain, huber, cauchy;
    Measure(WithLoss(RobustLoss::kNone), false, one_sided, kTrials, &clean);
    Measure(WithLoss(RobustLoss::kNone), true, one_sided, kTrials, &plain);
    Measure(WithLoss(RobustLoss::kHuber), true, one_sided, kTrials, &huber);
    Measure(WithLoss(RobustLoss::kCauchy), true, one_sided, kTrials, &cauchy);
    EXPECT_LT(cauchy.k, 1.25 * clean.k);
    EXPECT_LT(cauchy.normal, 1.25 * clean.normal);
    EXPECT_EQ(cauchy.wrong_type, 0);
    EXPECT_LT(huber.k, 1.5 * clean.k);
    EXPECT_LT(huber.normal, 1.6 * clean.normal);
    EXPECT_EQ(huber.wrong_type, 0);
    // Without a robust loss the same outliers ruin the fit.
    EXPECT_GT(plain.k, 4.0 * clean.k);
    EXPECT_GT(plain.normal, 4.0 * clean.normal);
    EXPECT_GT(plain.wrong_type, 5);
  }
}

TEST(RobustFit, CostsLittleOnCleanData) {
  Errors plain, cauchy, huber;
  Measure(WithLoss(RobustLoss::kNone), false, false, 40, &plain);
  Measure(WithLoss(RobustLoss::kCauchy), false, false, 40, &cauchy);
  Measure(WithLoss(RobustLoss::kHuber), false, false, 40, &huber);
  // The constants c (FitOptions::robust_scale_m) aim at 95% efficiency: ~3% more RMS error.
  EXPECT_LT(cauchy.k, 1.1 * plain.k);
  EXPECT_LT(huber.k, 1.1 * plain.k);
  EXPECT_LT(cauchy.normal, 1.1 * plain.normal);
}

TEST(RobustFit, ReportsTheScaleItUsed) {
  std::mt19937_64 rng(32);
  const Patch patch = test::PatchInView(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.1),
                                        Eigen::Vector3d(0, 0, 1), 1.0, 0.3, rng);
  // Normal-direction noise of exactly 2 mm (the ray is close to the normal).
  const test::DepthNoise noise{0.002, 0.0, 0.002};
  const std::vector<Eigen::Vector3d> points =
      test::SampleDepthCloud(patch, 2000, Eigen::Vector3d::Zero(), noise, rng);
  FitOptions o = WithLoss(RobustLoss::kCauchy);
  o.surface = SurfaceChoice::kPlane;
  const SurfaceFit automatic = FitSurface(points, o);
  // b = 2.385 sigma, sigma from the MAD of the distances.
  EXPECT_NEAR(automatic.robust_scale_m, 2.385 * 0.002, 0.0005);
  o.robust_scale_m = 0.01;
  EXPECT_DOUBLE_EQ(FitSurface(points, o).robust_scale_m, 0.01);
  EXPECT_EQ(FitSurface(points, WithLoss(RobustLoss::kNone)).robust_scale_m, 0.0);
}

TEST(RobustFit, WorksForEverySurfaceChoice) {
  std::mt19937_64 rng(33);
  struct Case {
    SurfaceType surface;
    Eigen::Vector2d k;
    Boundary boundary;
    SurfaceChoice choice;
  };
  const Case cases[] = {
      {SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.1), SurfaceChoice::kPlane},
      {SurfaceType::kSphere, {-9, -9}, Boundary::Circle(0.1), SurfaceChoice::kSphere},
      {SurfaceType::kCylinder, {0, -9}, Boundary::Rectangle(0.1, 0.1), SurfaceChoice::kCylinder},
  };
  for (const Case& c : cases) {
    const Patch patch = test::PatchInView(c.surface, c.k, c.boundary,
                                          Eigen::Vector3d(0.1, 0.1, 1.0), 1.0, 0.3, rng);
    std::vector<Eigen::Vector3d> points =
        test::SampleDepthCloud(patch, 500, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
    for (std::size_t i = 0; i < points.size(); i += 20) points[i] *= 0.95;  // ~5 cm in front
    FitOptions o;
    o.surface = c.choice;
    const SurfaceFit plain = FitSurface(points, o);
    o.robust_loss = RobustLoss::kCauchy;
    const SurfaceFit robust = FitSurface(points, o);
    ASSERT_TRUE(robust.HasSurface());
    EXPECT_EQ(robust.surface, c.surface);
    EXPECT_LT(std::abs(robust.k.y() - c.k.y()),
              0.5 * std::max(std::abs(plain.k.y() - c.k.y()), 0.1));
    // The height of the apex above the true surface: the outliers pull the plain fit up.
    const auto height = [&](const SurfaceFit& f) {
      const Eigen::Vector3d u = patch.pose().ToLocal(f.X_WL.t());
      return std::abs(u.z() - patch.Height(u.head<2>()));
    };
    EXPECT_LT(height(robust), 0.5 * height(plain)) << ToString(c.surface);
    EXPECT_TRUE(robust.has_covariance);
  }
}

}  // namespace
}  // namespace foothold
