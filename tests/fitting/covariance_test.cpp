// The reported parameter covariance against Monte Carlo: repeated fits of fresh noisy samples of
// one known patch.
#include <cmath>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/fitting/surface_fit.h"
#include "support/fit_truth.h"
#include "support/surface_sampler.h"

namespace foothold {
namespace {

// Running mean and variance.
struct Moments {
  double sum = 0.0;
  double sum2 = 0.0;
  int n = 0;
  void Add(double v) {
    sum += v;
    sum2 += v * v;
    ++n;
  }
  double Mean() const { return sum / n; }
  double Variance() const { return (sum2 - sum * sum / n) / (n - 1); }
};

struct Case {
  std::string name;
  SurfaceType surface;
  Eigen::Vector2d k;
  Boundary boundary;
  SurfaceChoice choice;
  bool constrain_apex;
};

// Empirical against mean reported variance of: the curvature(s), the normal's tilt about the
// fitted local x and y (against the true normal at the anchor), the apex height and, without the
// apex constraint, the apex's in-plane position.
//
// Measured ratios (reported / empirical variance, 400 trials of 300 points):
//   elliptic      kx 0.97  ky 0.96  tilt 0.97 1.00  height 0.97
//   hyperbolic    kx 0.99  ky 0.96  tilt 0.97 1.04  height 0.97
//   plane                           tilt 1.03 1.01  height 0.99
//   sphere        k  1.05           tilt 1.23 1.24  height 0.79
//   cylinder      k  1.27           tilt 1.20 1.07  height 0.80
// The sphere and cylinder (|k| r = 0.8) are further off because the depth noise is along the
// rays: on their steep flanks the normal-distance noise is smaller than on top, which the
// homoscedastic s^2 (J^T J)^-1 does not know.
//   elliptic, free apex: kx 1.03  ky 1.05  height 0.99, but the tilt (53, 1026) and the in-plane
//     apex position (1151, 55) are overstated up to ~10^3 times: sliding the apex along the surface
//     while tilting changes the residuals only through terms ~ k^2 x^3 (first order) and k delta^2
//     (second), so the linearisation's near-null direction is not where the cost is flat (see
//     SurfaceFit::covariance). Those ratios are only checked to be > 1 (conservative).
TEST(Covariance, MatchesTheMonteCarloSpreadWithinAFactorOf1_5) {
  const Case cases[] = {
      {"elliptic",
       SurfaceType::kEllipticParaboloid,
       {2.0, 5.0},
       Boundary::Ellipse(0.1, 0.08),
       SurfaceChoice::kParaboloid,
       true},
      {"elliptic free apex",
       SurfaceType::kEllipticParaboloid,
       {2.0, 5.0},
       Boundary::Ellipse(0.1, 0.08),
       SurfaceChoice::kParaboloid,
       false},
      {"hyperbolic",
       SurfaceType::kHyperbolicParaboloid,
       {-3.0, 4.0},
       Boundary::Ellipse(0.1, 0.1),
       SurfaceChoice::kParaboloid,
       true},
      {"plane",
       SurfaceType::kPlane,
       {0.0, 0.0},
       Boundary::Circle(0.1),
       SurfaceChoice::kPlane,
       true},
      {"sphere",
       SurfaceType::kSphere,
       {-8.0, -8.0},
       Boundary::Circle(0.1),
       SurfaceChoice::kSphere,
       true},
      {"cylinder",
       SurfaceType::kCylinder,
       {0.0, 8.0},
       Boundary::Rectangle(0.1, 0.1),
       SurfaceChoice::kCylinder,
       true},
  };
  constexpr int kTrials = 400;
  constexpr int kPoints = 300;
  for (const Case& c : cases) {
    std::mt19937_64 rng(21);
    const Patch patch = test::PatchInView(c.surface, c.k, c.boundary,
                                          Eigen::Vector3d(0.2, -0.1, 1.0), 1.2, 0.4, rng);
    FitOptions options;
    options.surface = c.choice;
    options.constrain_apex = c.constrain_apex;
    // index: 0 kx, 1 ky, 2 tilt about x, 3 tilt about y, 4 apex height, 5 cx, 6 cy
    Moments empirical[7];
    double reported[7] = {};
    for (int t = 0; t < kTrials; ++t) {
      const std::vector<Eigen::Vector3d> points =
          test::SampleDepthCloud(patch, kPoints, Eigen::Vector3d::Zero(), test::DepthNoise{}, rng);
      const SurfaceFit fit = FitSurface(points, options);
      ASSERT_TRUE(fit.has_covariance) << c.name;
      ASSERT_EQ(fit.surface, c.surface) << c.name << " trial " << t;
      const test::FitTruth truth =
          test::TrueAnchorValues(patch, c.constrain_apex, fit.X_WL, points);
      const Eigen::Matrix3d R = fit.X_WL.R();
      const Eigen::Vector3d m = R.transpose() * truth.normal_W;
      const Eigen::Vector3d d = R.transpose() * (fit.X_WL.t() - patch.apex_W());
      const double values[7] = {fit.k.x(),           fit.k.y(), m.y(), -m.x(),
                                truth.apex_height_m, d.x(),     d.y()};
      const int index[7] = {kCovKx, kCovKy, kCovThetaX, kCovThetaY, kCovCz, kCovCx, kCovCy};
      for (int i = 0; i < 7; ++i) {
        empirical[i].Add(values[i]);
        reported[i] += fit.covariance(index[i], index[i]) / kTrials;
      }
    }
    const char* names[7] = {"kx", "ky", "tilt x", "tilt y", "apex height", "apex x", "apex y"};
    for (int i = 0; i < 7; ++i) {
      const bool fitted = (i != 0 || c.surface != SurfaceType::kCylinder) &&
                          (i >= 2 || c.surface != SurfaceType::kPlane) &&
                          (i < 5 || !c.constrain_apex);
      if (!fitted) continue;
      const double ratio = reported[i] / empirical[i].Variance();
      RecordProperty(c.name + " " + names[i], std::to_string(ratio));
      const bool conservative_only = !c.constrain_apex && (i == 2 || i == 3 || i >= 5);
      if (conservative_only) {
        EXPECT_GT(ratio, 1.0) << c.name << " " << names[i];
        continue;
      }
      EXPECT_GT(ratio, 1.0 / 1.5) << c.name << " " << names[i];
      EXPECT_LT(ratio, 1.5) << c.name << " " << names[i];
    }
  }
}

}  // namespace
}  // namespace foothold
