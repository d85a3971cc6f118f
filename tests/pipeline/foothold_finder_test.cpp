// FootholdFinder (pipeline/foothold_finder.h) on the built-in scene: RunPipeline is the finder
// applied to its seeds, and Analyze is PlaceContact then CheckContact, field for field.
#include "foothold/pipeline/foothold_finder.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/thrown_message.h"

#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/pipeline.h"
#include "pipeline/scene_cloud.h"

namespace foothold {
namespace {

// Equal or both NaN.
bool Same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void ExpectSameResult(const SeedResult& a, const SeedResult& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_TRUE(Same(a.slope_rad, b.slope_rad)) << a.slope_rad << " vs " << b.slope_rad;
  EXPECT_EQ(a.noise_sigma_m, b.noise_sigma_m);
  ASSERT_EQ(a.contact.has_value(), b.contact.has_value());
  if (a.contact.has_value()) {
    ASSERT_EQ(a.contact->contact.has_value(), b.contact->contact.has_value());
    if (a.contact->contact.has_value()) {
      const Contact& x = *a.contact->contact;
      const Contact& y = *b.contact->contact;
      EXPECT_EQ(x.X_WS.t(), y.X_WS.t());
      EXPECT_EQ(x.X_WS.R(), y.X_WS.R());
      EXPECT_EQ(x.points_W, y.points_W);
      EXPECT_EQ(x.set.type, y.set.type);
      EXPECT_EQ(x.stable, y.stable);
      ASSERT_EQ(x.residual.has_value(), y.residual.has_value());
      if (x.residual.has_value()) {
        EXPECT_EQ(x.residual->points_in_footprint, y.residual->points_in_footprint);
        EXPECT_EQ(x.residual->points_above, y.residual->points_above);
        EXPECT_EQ(x.residual->rms_m, y.residual->rms_m);
        EXPECT_EQ(x.residual->risky, y.residual->risky);
      }
    }
  }
  EXPECT_EQ(a.footprint.cells, b.footprint.cells);
  EXPECT_EQ(a.footprint.unseen, b.footprint.unseen);
  EXPECT_EQ(a.footprint.supported, b.footprint.supported);
  EXPECT_EQ(a.footprint.centre_supported, b.footprint.centre_supported);
  EXPECT_EQ(a.footprint.points_high, b.footprint.points_high);
  EXPECT_EQ(a.footprint.points_shadowing, b.footprint.points_shadowing);
  ASSERT_EQ(a.score.has_value(), b.score.has_value());
  if (a.score.has_value()) {
    EXPECT_EQ(a.score->score, b.score->score);
  }
}

class FootholdFinderOnTheScene : public ::testing::Test {
 protected:
  void SetUp() override {
    foot_ = ParseFoot("rect:0.2x0.1");
    options_.seed_count = 120;
    finder_ =
        std::make_unique<FootholdFinder>(test::SceneScan(320, 240, 1).cloud, *foot_, options_);
    result_ = std::make_unique<PipelineResult>(RunPipeline(*finder_));
  }
  std::unique_ptr<Foot> foot_;
  PipelineOptions options_;
  std::unique_ptr<FootholdFinder> finder_;
  std::unique_ptr<PipelineResult> result_;
};

TEST_F(FootholdFinderOnTheScene, RunPipelineIsTheFinderAtItsSeeds) {
  ASSERT_EQ(result_->seeds.size(), 120u);
  int footholds = 0;
  for (std::size_t i = 0; i < result_->seeds.size(); ++i) {
    const SeedResult& piped = result_->seeds[i];
    const SeedResult alone = finder_->At(piped.fit.seed_W, std::nullopt);
    ExpectSameResult(alone, piped, "seed " + std::to_string(i));
    footholds += piped.outcome == SeedOutcome::kFoothold ? 1 : 0;
  }
  EXPECT_GT(footholds, 20);  // the comparison covers the checks, not only early outcomes
}

TEST_F(FootholdFinderOnTheScene, AnalyzeIsPlaceThenCheck) {
  int placed = 0, turned_unstable = 0;
  for (std::size_t i = 0; i < result_->seeds.size(); ++i) {
    const SeedResult fitted = finder_->Fit(result_->seeds[i].fit.seed_W);
    for (const double yaw : {0.0, 0.7, 2.0, -2.6}) {
      const Eigen::Vector3d heading_W(std::cos(yaw), std::sin(yaw), 0.0);
      SeedResult whole = fitted;
      finder_->Analyze(&whole, heading_W);
      SeedResult parts = fitted;
      if (finder_->PlaceContact(&parts, heading_W)) {
        ++placed;
        ASSERT_TRUE(parts.contact.has_value() && parts.contact->contact.has_value());
        const Contact before = *parts.contact->contact;
        EXPECT_FALSE(before.residual.has_value());  // the checks have not run
        finder_->CheckContact(&parts);
        const Contact& after = *parts.contact->contact;
        // The pose is final at placing; stability can only be lost.
        EXPECT_EQ(before.X_WS.t(), after.X_WS.t());
        EXPECT_EQ(before.X_WS.R(), after.X_WS.R());
        EXPECT_TRUE(before.stable || !after.stable);
        turned_unstable += before.stable && !after.stable ? 1 : 0;
        // The checks' rules (pipeline_options.h): the risk threshold follows the seed's noise,
        // and a risky residual, unseen or unsupported ground or a bump under the sole is never
        // stable.
        ASSERT_TRUE(after.residual.has_value());
        EXPECT_EQ(
            after.residual->threshold_m,
            std::max(options_.residual_threshold_m, options_.risk_sigmas * parts.noise_sigma_m));
        const FootprintCheck& f = parts.footprint;
        if (after.residual->risky || f.unseen > 0 || !f.centre_supported ||
            f.points_high >= options_.max_bump_points ||
            f.points_shadowing >= options_.max_bump_points ||
            static_cast<double>(f.supported) < options_.min_support_share * f.cells) {
          EXPECT_FALSE(after.stable);
        }
        EXPECT_EQ(parts.outcome, SeedOutcome::kFoothold);
      } else {
        EXPECT_NE(parts.outcome, SeedOutcome::kFoothold);
      }
      ExpectSameResult(parts, whole, "seed " + std::to_string(i) + " yaw " + std::to_string(yaw));
    }
  }
  EXPECT_GT(placed, 80);
  EXPECT_GT(turned_unstable, 0);  // the checks decide some
}

TEST_F(FootholdFinderOnTheScene, BadCallsThrowNamingTheField) {
  const auto message = [](const std::function<void()>& call) {
    return test::ThrownMessage<std::invalid_argument>(call);
  };
  EXPECT_NE(message([&] { finder_->PlaceContact(nullptr, std::nullopt); }).find("seed"),
            std::string::npos);
  EXPECT_NE(message([&] { finder_->CheckContact(nullptr); }).find("seed"), std::string::npos);
  SeedResult fitted = finder_->Fit(result_->seeds[0].fit.seed_W);
  EXPECT_NE(message([&] {
              finder_->PlaceContact(&fitted, Eigen::Vector3d(std::nan(""), 0, 0));
            }).find("heading_W"),
            std::string::npos);
  // Checks without a placed contact.
  const std::string unplaced = message([&] { finder_->CheckContact(&fitted); });
  EXPECT_NE(unplaced.find("seed"), std::string::npos) << unplaced;
  EXPECT_NE(unplaced.find("PlaceContact"), std::string::npos) << unplaced;
}

}  // namespace
}  // namespace foothold
