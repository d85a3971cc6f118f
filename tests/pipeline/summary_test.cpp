// SummarizeSeeds and SeedHints: the counts add up to the seeds, and a run that loses most seeds to
// one cause gets the hint that names what to change.
#include "foothold/pipeline/summary.h"

#include <memory>
#include <numeric>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "pipeline/scene_cloud.h"

namespace foothold {
namespace {

bool AnyHintHas(const std::vector<std::string>& hints, const std::string& text) {
  for (const std::string& h : hints) {
    if (h.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(SeedSummary, CountsAddUpAndAGoodRunHasNoHint) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineOptions options;
  const PipelineResult result = RunPipeline(test::SceneScan(640, 480).cloud, *foot, options);
  const SeedSummary s = SummarizeSeeds(result);
  EXPECT_EQ(s.seeds, result.seeds.size());
  EXPECT_EQ(std::accumulate(s.outcomes.begin(), s.outcomes.end(), std::size_t{0}), s.seeds);
  EXPECT_EQ(std::accumulate(s.rejections.begin(), s.rejections.end(), std::size_t{0}),
            s.count(SeedOutcome::kRejected) + s.count(SeedOutcome::kNoPatch));
  EXPECT_EQ(s.count(PatchRejection::kNone), 0u);
  EXPECT_EQ(s.count(SeedOutcome::kFoothold), s.outranked + result.map.patches().size());
  EXPECT_GE(3 * s.count(SeedOutcome::kFoothold), s.seeds);
  EXPECT_TRUE(SeedHints(s, result, options).empty());
}

TEST(SeedSummary, AWrongUpGetsTheUpHint) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineOptions options;
  options.seed_count = 60;
  options.seed_method = SeedMethod::kSpread;  // seeds on the ground whatever up says
  options.up_W = Eigen::Vector3d::UnitX();
  const PipelineResult result = RunPipeline(test::SceneScan(320, 240).cloud, *foot, options);
  const SeedSummary s = SummarizeSeeds(result);
  // Every patch that passes validation is too steep: a third or more of the lost seeds.
  EXPECT_EQ(s.count(SeedOutcome::kFoothold), 0u);
  EXPECT_GE(3 * s.count(SeedOutcome::kTooSteep), s.seeds);
  const std::vector<std::string> hints = SeedHints(s, result, options);
  EXPECT_TRUE(AnyHintHas(hints, "check that up (1.000, 0.000, 0.000)")) << hints.size();
}

TEST(SeedSummary, ATinyRadiusGetsTheSparseHint) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineOptions options;
  options.seed_count = 60;
  options.seed_method = SeedMethod::kSpread;
  options.radius_m = 0.004;  // a few points in each neighborhood of a 160 x 120 scan
  const PipelineResult result = RunPipeline(test::SceneScan(160, 120).cloud, *foot, options);
  const std::vector<std::string> hints = SeedHints(SummarizeSeeds(result), result, options);
  EXPECT_TRUE(AnyHintHas(hints, "too few points")) << hints.size();
}

}  // namespace
}  // namespace foothold
