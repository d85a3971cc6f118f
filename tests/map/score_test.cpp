// The foothold score (score.h): each factor's formula at known points, its range and its
// monotonicity, and bad inputs.
#include "foothold/map/score.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

namespace foothold {
namespace {

constexpr double kMaxSlope = 35.0 * M_PI / 180.0;

TEST(Score, PerfectFootholdScoresOne) {
  const FootholdScore s = ScoreFoothold(0.0, true, 0.05, 0.0, kMaxSlope, 0.0, 0.01);
  EXPECT_EQ(s.score, 1.0);
  EXPECT_EQ(s.positive_residual, 1.0);
  EXPECT_EQ(s.stability, 1.0);
  EXPECT_EQ(s.slope, 1.0);
  EXPECT_EQ(s.fit, 1.0);
}

TEST(Score, FactorsAtKnownPoints) {
  const ScoreOptions o;
  // A positive residual at the scale halves f_pr; twice the scale gives 1/5.
  EXPECT_DOUBLE_EQ(ScoreFoothold(3.17e-3, true, 0.05, 0, kMaxSlope, 0, 0.01).positive_residual,
                   0.5);
  EXPECT_DOUBLE_EQ(ScoreFoothold(6.34e-3, true, 0.05, 0, kMaxSlope, 0, 0.01).positive_residual,
                   0.2);
  // Stability: half the margin scale gives 0.75, none 0.5, unstable the factor.
  EXPECT_DOUBLE_EQ(ScoreFoothold(0, true, 0.025, 0, kMaxSlope, 0, 0.01).stability, 0.75);
  EXPECT_DOUBLE_EQ(ScoreFoothold(0, true, -0.01, 0, kMaxSlope, 0, 0.01).stability, 0.5);
  EXPECT_DOUBLE_EQ(ScoreFoothold(0, false, 0.05, 0, kMaxSlope, 0, 0.01).stability,
                   o.unstable_factor);
  // Slope and fit: linear from 1 to 1/2.
  EXPECT_DOUBLE_EQ(ScoreFoothold(0, true, 0.05, kMaxSlope / 2, kMaxSlope, 0, 0.01).slope, 0.75);
  EXPECT_DOUBLE_EQ(ScoreFoothold(0, true, 0.05, 2 * kMaxSlope, kMaxSlope, 0, 0.01).slope, 0.5);
  EXPECT_DOUBLE_EQ(ScoreFoothold(0, true, 0.05, 0, kMaxSlope, 0.005, 0.01).fit, 0.75);
  EXPECT_DOUBLE_EQ(ScoreFoothold(0, true, 0.05, 0, kMaxSlope, 0.02, 0.01).fit, 0.5);
}

TEST(Score, IsTheProductInRangeAndMonotone) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pr(0.0, 0.02), margin(-0.02, 0.08), slope(0, kMaxSlope),
      rms(0.0, 0.01), step(0.0, 0.005);
  for (int i = 0; i < 2000; ++i) {
    const double e = pr(rng), m = margin(rng), a = slope(rng), r = rms(rng);
    const bool stable = i % 3 != 0;
    const FootholdScore s = ScoreFoothold(e, stable, m, a, kMaxSlope, r, 0.01);
    EXPECT_DOUBLE_EQ(s.score, s.positive_residual * s.stability * s.slope * s.fit);
    EXPECT_GT(s.score, 0.0);
    EXPECT_LE(s.score, 1.0);
    // Worse in any one input: never better.
    EXPECT_LE(ScoreFoothold(e + step(rng), stable, m, a, kMaxSlope, r, 0.01).score, s.score);
    EXPECT_GE(ScoreFoothold(e, stable, m + step(rng), a, kMaxSlope, r, 0.01).score, s.score);
    EXPECT_LE(ScoreFoothold(e, stable, m, a + step(rng), kMaxSlope, r, 0.01).score, s.score);
    EXPECT_LE(ScoreFoothold(e, stable, m, a, kMaxSlope, r + step(rng), 0.01).score, s.score);
    if (stable) {
      EXPECT_LT(ScoreFoothold(e, false, m, a, kMaxSlope, r, 0.01).score, s.score);
    }
  }
}

TEST(Score, BadInputsThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ScoreFoothold(nan, true, 0, 0, kMaxSlope, 0, 0.01), std::invalid_argument);
  EXPECT_THROW(ScoreFoothold(0, true, nan, 0, kMaxSlope, 0, 0.01), std::invalid_argument);
  EXPECT_THROW(ScoreFoothold(0, true, 0, nan, kMaxSlope, 0, 0.01), std::invalid_argument);
  EXPECT_THROW(ScoreFoothold(0, true, 0, 0, 0.0, 0, 0.01), std::invalid_argument);
  EXPECT_THROW(ScoreFoothold(0, true, 0, 0, kMaxSlope, nan, 0.01), std::invalid_argument);
  EXPECT_THROW(ScoreFoothold(0, true, 0, 0, kMaxSlope, 0, 0.0), std::invalid_argument);
  ScoreOptions o;
  o.positive_residual_scale_m = 0.0;
  EXPECT_THROW(ScoreFoothold(0, true, 0, 0, kMaxSlope, 0, 0.01, o), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
