// Property: FitPatch (and the FitSurface it runs) on arbitrary point sets never throws for valid
// options and never outputs a NaN or an infinity: noisy samples of random patches over wide
// ranges (sizes 1 cm .. 1 m, curvatures up to |k| r = 1, poses within 1e3 m, noise up to 1 cm),
// and degenerate sets: empty, all NaN, 1 to 5 points, collinear, coincident, coordinates of
// 1e9 m, mixed NaN and infinite points, huge and tiny spreads.
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "foothold/fitting/patch_fit.h"

namespace foothold {
namespace {

void ExpectFinite(const PatchFit& fit, const std::string& what) {
  const SurfaceFit& s = fit.surface;
  if (s.HasSurface()) {
    ASSERT_TRUE(s.k.allFinite()) << what;
    ASSERT_TRUE(s.X_WL.R().allFinite() && s.X_WL.t().allFinite()) << what;
    ASSERT_TRUE(s.covariance.allFinite()) << what;
    ASSERT_TRUE(std::isfinite(s.rms_distance_m) && std::isfinite(s.final_cost)) << what;
  } else {
    ASSERT_FALSE(fit.patch.has_value()) << what;
  }
  if (fit.patch) {
    ASSERT_TRUE(fit.patch->k().allFinite()) << what;
    ASSERT_TRUE(fit.patch->pose().t().allFinite()) << what;
    for (const double d : fit.patch->boundary().parameters()) ASSERT_TRUE(std::isfinite(d)) << what;
  }
  if (fit.accepted()) {
    ASSERT_TRUE(std::isfinite(fit.rms_distance_m) && std::isfinite(fit.coverage) &&
                std::isfinite(fit.curvature_extent))
        << what;
  }
}

PatchFit Fit(const std::vector<Eigen::Vector3d>& points, const FitOptions& options,
             const std::string& what) {
  PatchFit fit;
  EXPECT_NO_THROW(fit = FitPatch(points, options)) << what;
  ExpectFinite(fit, what);
  return fit;
}

TEST(FitProperty, NoiseSamplesOfRandomSurfacesOverWideRanges) {
  std::mt19937_64 rng(6);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  auto log_uniform = [&](double lo, double hi) {
    return std::exp(uniform(std::log(lo), std::log(hi)));
  };
  int accepted = 0;
  constexpr int kCases = 150;
  for (int i = 0; i < kCases; ++i) {
    // z = (kx x^2 + ky y^2) / 2 over a disk of radius r, |k| r up to 1, in a random pose.
    const double r = log_uniform(0.01, 1.0);
    const double kx = uniform(-1, 1) / r;
    const double ky = uniform(-1, 1) / r;
    const double noise = log_uniform(1e-6, 1e-2) * r;
    const Eigen::Vector3d axis = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(uniform(0, 3), axis.normalized()).toRotationMatrix();
    const Eigen::Vector3d t(uniform(-1e3, 1e3), uniform(-1e3, 1e3), uniform(-1e3, 1e3));
    std::vector<Eigen::Vector3d> points;
    const int n = 10 + static_cast<int>(uniform(0, 300));
    std::normal_distribution<double> gauss(0.0, noise);
    while (static_cast<int>(points.size()) < n) {
      const double x = uniform(-r, r), y = uniform(-r, r);
      if (x * x + y * y > r * r) continue;
      points.push_back(R * Eigen::Vector3d(x, y, 0.5 * (kx * x * x + ky * y * y) + gauss(rng)) + t);
    }
    FitOptions options;
    options.viewpoint_W = t + R.col(2);
    options.surface = static_cast<SurfaceChoice>(i % 5);
    options.robust_loss = static_cast<RobustLoss>(i % 3);
    const std::string what = "case " + std::to_string(i);
    accepted += Fit(points, options, what).accepted() ? 1 : 0;
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(accepted, kCases / 4);  // not vacuous
}

TEST(FitProperty, DegenerateSetsAreStatusesNeverNan) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::pair<std::string, std::vector<Eigen::Vector3d>>> sets;
  sets.push_back({"empty", {}});
  sets.push_back({"all NaN", std::vector<Eigen::Vector3d>(50, Eigen::Vector3d(nan, nan, nan))});
  for (int n = 1; n <= 5; ++n) {
    std::vector<Eigen::Vector3d> few;
    for (int i = 0; i < n; ++i) few.emplace_back(0.1 * u(rng), 0.1 * u(rng), 1 + 0.01 * u(rng));
    sets.push_back({std::to_string(n) + " points", few});
  }
  std::vector<Eigen::Vector3d> line, same, far, mixed, tiny, huge;
  for (int i = 0; i < 60; ++i) {
    const double s = u(rng);
    line.emplace_back(s, 2 * s, -s);
    same.emplace_back(0.3, -0.2, 1.1);
    far.emplace_back(1e9 + 0.1 * u(rng), 1e9 + 0.1 * u(rng), 1e9 + 0.001 * u(rng));
    mixed.emplace_back(i % 3 == 0 ? nan : 0.1 * u(rng), i % 5 == 0 ? inf : 0.1 * u(rng),
                       0.001 * u(rng));
    tiny.emplace_back(1e-7 * u(rng), 1e-7 * u(rng), 1e-9 * u(rng));
    huge.emplace_back(1e150 * u(rng), 1e150 * u(rng), 1e148 * u(rng));
  }
  sets.push_back({"collinear", line});
  sets.push_back({"coincident", same});
  sets.push_back({"coordinates of 1e9 m", far});
  sets.push_back({"NaN and infinite points mixed in", mixed});
  sets.push_back({"spread of 1e-7 m", tiny});
  sets.push_back({"spread of 1e150 m", huge});
  for (const auto& [name, points] : sets) {
    for (int choice = 0; choice < 5; ++choice) {
      FitOptions options;
      options.surface = static_cast<SurfaceChoice>(choice);
      options.min_points = 1;
      Fit(points, options, name + ", surface " + std::string(ToString(options.surface)));
      if (HasFatalFailure()) return;
    }
  }
}

}  // namespace
}  // namespace foothold
