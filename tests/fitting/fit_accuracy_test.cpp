// Accuracy of the surface fit on the 10 patch types: points sampled from a known patch with
// depth-sensor noise, fitted back with the default options (surface = auto).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "foothold/fitting/surface_fit.h"
#include "support/fit_truth.h"
#include "support/surface_sampler.h"
#include "support/type_cases.h"

namespace foothold {
namespace {

using Case = test::TypeCase;

std::vector<Case> Cases() { return test::FootholdScaleTypeCases(); }

// The angle (rad) between unit vectors, accurate near 0 (acos is not).
double Angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

struct Worst {
  int wrong_type = 0;
  double k = 0.0;            // max |k - k_true| (1/m)
  double normal = 0.0;       // max angle (rad) to the true normal at the anchor
  double apex_height = 0.0;  // max |height of the fitted apex above the true surface| (m)
};

// `trials` patches at 0.8 to 1.5 m in a 30 deg cone, normals within 0.5 rad of facing the
// sensor, 500 points each with DepthNoise scaled by `noise` (1: 1.6 to 3 mm).
Worst Measure(const Case& c, double noise, int trials, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> range(0.8, 1.5);
  const test::DepthNoise base;
  const test::DepthNoise scaled{noise * base.base_m, noise * base.quadratic_per_m,
                                noise * base.max_m};
  Worst w;
  for (int t = 0; t < trials; ++t) {
    const Eigen::Vector3d direction(0.5 * u(rng), 0.5 * u(rng), 1.0);
    const Patch patch =
        test::PatchInView(c.surface, c.k, c.boundary, direction, range(rng), 0.5, rng);
    const std::vector<Eigen::Vector3d> points =
        test::SampleDepthCloud(patch, 500, Eigen::Vector3d::Zero(), scaled, rng);
    const SurfaceFit fit = FitSurface(points);
    EXPECT_EQ(fit.status, FitStatus::kConverged) << c.name;
    if (fit.surface != c.surface) {
      ++w.wrong_type;
      continue;
    }
    const test::FitTruth truth = test::TrueAnchorValues(patch, true, fit.X_WL, points);
    w.k = std::max(w.k, (fit.k - patch.k()).cwiseAbs().maxCoeff());
    w.normal = std::max(w.normal, Angle(fit.X_WL.R().col(2), truth.normal_W));
    w.apex_height = std::max(w.apex_height, std::abs(truth.apex_height_m));
  }
  return w;
}

// Measured worst cases over 50 trials per type (max |dk| in 1/m, normal error in mrad, apex
// height in mm; wrong types out of 50). Noise-free paraboloids are not exact under the default
// constrain_apex: the apex is bound to the line through the centroid, which misses the true apex
// by millimeters (FitAccuracy.ExactWithoutTheApexConstraint shows the exact recovery).
//
//                     noise-free                        depth noise 1.6-3 mm
//   type              wrong  |dk|    normal  height     wrong  |dk|    normal  height
//   elliptic            0   0.0026    1.20   0.003        0   0.321    5.95   0.570
//   hyperbolic          0   0.0020    0.65   0.003        0   0.267    6.38   0.416
//   cylindric           0   0.0035    2.31   0.007        0   0.261    6.76   0.385
//   circular            0   0.0013    1.37   0.005        0   0.257    7.57   0.833
//   plane circle        0   0         0      0            0   0        7.52   0.425
//   plane ellipse       0   0         0      0            0   0        6.96   0.328
//   plane rectangle     0   0         0      0            0   0        7.78   0.284
//   plane quad          0   0         0      0            1   0        8.55   0.204
//   sphere              0   0         0      0            0   0.088    5.49   0.838
//   cylinder            0   0         0      0            0   0.093    4.73   0.520
//
// Tolerances: about 1.5 times the worst measured value over all types of a group.
constexpr int kMaxWrongTypes = 3;                  // of 50 (measured 1: a plane, z = 3 test)
constexpr double kExactParaboloidK = 0.006;        // 1/m (measured 0.0035)
constexpr double kExactParaboloidNormal = 0.0035;  // rad (measured 0.0023)
constexpr double kExactParaboloidHeight = 1.5e-5;  // m (measured 7e-6)
// Planes, spheres, cylinders: exact to the solver's tolerances (measured 9e-8 1/m, 4e-8 rad,
// 1.1e-9 m).
constexpr double kExactOtherK = 3e-7;
constexpr double kExactOtherNormal = 1.5e-7;
constexpr double kExactOtherHeight = 5e-9;
constexpr double kNoisyParaboloidK = 0.5;  // 1/m (measured 0.32)
constexpr double kNoisyRoundK = 0.15;      // sphere, cylinder (measured 0.093)
constexpr double kNoisyNormal = 0.013;     // rad (measured 0.0086)
constexpr double kNoisyHeight = 0.0013;    // m (measured 0.00084)

TEST(FitAccuracy, EveryPatchTypeIsRecovered) {
  constexpr int kTrials = 50;
  std::mt19937_64 rng(41);
  for (const Case& c : Cases()) {
    const bool round = c.surface == SurfaceType::kSphere || c.surface == SurfaceType::kCylinder;
    const bool curved_paraboloid = !round && c.surface != SurfaceType::kPlane;
    for (double noise : {0.0, 1.0}) {
      const Worst w = Measure(c, noise, kTrials, rng);
      const std::string tag = c.name + (noise == 0.0 ? " exact" : " noisy");
      RecordProperty(tag + " wrong", std::to_string(w.wrong_type));
      RecordProperty(tag + " k", std::to_string(w.k));
      RecordProperty(tag + " normal", std::to_string(w.normal));
      RecordProperty(tag + " height", std::to_string(w.apex_height));
      if (noise == 0.0) {
        EXPECT_EQ(w.wrong_type, 0) << tag;
        EXPECT_LT(w.k, curved_paraboloid ? kExactParaboloidK : kExactOtherK) << tag;
        EXPECT_LT(w.normal, curved_paraboloid ? kExactParaboloidNormal : kExactOtherNormal) << tag;
        EXPECT_LT(w.apex_height, curved_paraboloid ? kExactParaboloidHeight : kExactOtherHeight)
            << tag;
      } else {
        EXPECT_LE(w.wrong_type, kMaxWrongTypes) << tag;
        EXPECT_LT(w.k, round ? kNoisyRoundK : kNoisyParaboloidK) << tag;
        EXPECT_LT(w.normal, kNoisyNormal) << tag;
        EXPECT_LT(w.apex_height, kNoisyHeight) << tag;
      }
    }
  }
}

// Without the apex constraint a noise-free patch of any type is recovered to rounding (the
// solver's tolerances): curvatures, normal and apex at the true apex.
TEST(FitAccuracy, ExactWithoutTheApexConstraint) {
  std::mt19937_64 rng(42);
  FitOptions options;
  options.constrain_apex = false;
  for (const Case& c : Cases()) {
    for (int t = 0; t < 10; ++t) {
      const Patch patch = test::PatchInView(c.surface, c.k, c.boundary,
                                            Eigen::Vector3d(0.2, 0.1, 1.0), 1.2, 0.5, rng);
      const std::vector<Eigen::Vector3d> points =
          test::SampleDepthCloud(patch, 400, Eigen::Vector3d::Zero(), test::NoNoise(), rng);
      const SurfaceFit fit = FitSurface(points, options);
      ASSERT_EQ(fit.surface, c.surface) << c.name;
      EXPECT_LT((fit.k - patch.k()).cwiseAbs().maxCoeff(), 3e-7) << c.name;
      const test::FitTruth truth = test::TrueAnchorValues(patch, false, fit.X_WL, points);
      EXPECT_LT(Angle(fit.X_WL.R().col(2), truth.normal_W), 1.5e-7) << c.name;
      EXPECT_LT(std::abs(truth.apex_height_m), 5e-9) << c.name;
      if (c.surface == SurfaceType::kEllipticParaboloid ||
          c.surface == SurfaceType::kHyperbolicParaboloid ||
          c.surface == SurfaceType::kCircularParaboloid) {
        EXPECT_LT((fit.X_WL.t() - patch.apex_W()).norm(), 1e-6) << c.name;
      }
      if (c.surface == SurfaceType::kCylindricParaboloid) {  // free along the axis (local x)
        const Eigen::Vector3d d = patch.pose().ToLocal(fit.X_WL.t());
        EXPECT_LT(d.tail<2>().norm(), 1e-6) << c.name;
      }
      EXPECT_LT(fit.rms_distance_m, 5e-9) << c.name;
    }
  }
}

}  // namespace
}  // namespace foothold
