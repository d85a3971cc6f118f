// The pipeline with its defaults (no up given: EstimateUp; ground seeds; the sensor-aware
// validation and footprint checks) on several noise seeds of the built-in scene, judged against
// the scene's truth (scene/truth_evaluation.h): the stable footholds are truly safe and cover the
// seen up-facing ground. Measured at 300 seeds on noise seeds 1-12 (docs/pipeline.md):
// precision 1.000 on all but seed 7 (0.994; 2006 of 2007 stable footholds truly safe), coverage
// 0.936, 0.931, 0.926, 0.915, 0.936, 0.923, 0.916, 0.927, 0.934, 0.931, 0.937, 0.931 (planes
// bounded by ellipses; with circles 1134 of 1135 truly safe and coverage 0.842, 0.854, 0.831,
// 0.825, 0.843, 0.802, 0.805, 0.849, 0.838, 0.827, 0.847, 0.827, with coverage rules 7 and 8,
// the ball's; with circles and rule 7 alone 0.809, 0.844, 0.786, 0.790, 0.829, 0.777, 0.781,
// 0.813, 0.789, 0.801, 0.826, 0.820; with neither 0.809, 0.819, 0.769, 0.760, 0.803, 0.760,
// 0.781, 0.813, 0.789, 0.781, 0.813, 0.820). Seeds
// 5 and 6 each had a sole corner over the hidden far flank of a rock before the footprint's
// shadow rule.
#include <initializer_list>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/scene/truth_evaluation.h"
#include "pipeline/scene_cloud.h"

namespace foothold {
namespace {

// The truth test on `seeds` with the defaults, but for the neighborhood sample; returns each
// seed's coverage.
std::vector<double> ExpectSafeAndCovering(std::initializer_list<std::uint64_t> seeds,
                                          NeighborhoodSample sample, double min_coverage) {
  std::vector<double> coverages;
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  std::size_t stable = 0, safe = 0;
  for (const std::uint64_t seed : seeds) {
    SCOPED_TRACE(seed);
    const SimulatedScan& scan = test::SceneScan(640, 480, seed);
    PipelineOptions options;
    options.threads = 0;
    options.neighborhood_sample = sample;
    const PipelineResult result = RunPipeline(scan.cloud, *foot, options);
    EXPECT_EQ(result.up.source, UpSource::kViewpoint);
    std::vector<SoleClaim> claims;
    for (const SeedResult& s : result.seeds) {
      if (!s.map_index.has_value()) continue;
      claims.push_back(
          {s.contact->contact->X_WS, Eigen::Vector2d(0.10, 0.05), s.contact->contact->stable});
    }
    const TruthEvaluation e = EvaluateFootholds(DefaultTerrain(), DepthCamera{}, scan, claims);
    std::cout << "seed " << seed << ": " << claims.size() << " footholds, " << e.stable
              << " stable, " << e.stable_safe << " truly safe, coverage " << e.coverage << "\n";
    EXPECT_GE(e.coverage, min_coverage);
    coverages.push_back(e.coverage);
    EXPECT_GE(e.stable, 120u);
    EXPECT_GE(e.precision, 0.99);
    stable += e.stable;
    safe += e.stable_safe;
  }
  EXPECT_GE(static_cast<double>(safe) / static_cast<double>(stable), 0.99);
  return coverages;
}

TEST(PipelineTruth, StableFootholdsAreSafeAndCoverTheSeenGround) {
  ExpectSafeAndCovering({1u, 2u, 4u, 5u, 6u}, NeighborhoodSample::kIndexOrder, 0.90);
}

// The image-lattice sample (measured on seeds 1-12 with the defaults' ellipses and coverage
// rules 7 and 8: coverage 0.923-0.944, precision 1.000 but seed 7's 0.994, 166-175 stable
// footholds a seed) covers more of the ground than the default sample on average (seeds 1, 4,
// 6: 0.934, 0.923, 0.941 against 0.936, 0.915, 0.923; with circles and before rule 8 it covered
// more on each).
TEST(PipelineTruth, TheImageLatticeSampleIsSafeAndCoversMore) {
  const std::vector<double> lattice =
      ExpectSafeAndCovering({1u, 4u, 6u}, NeighborhoodSample::kImageLattice, 0.90);
  const std::vector<double> index_order =
      ExpectSafeAndCovering({1u, 4u, 6u}, NeighborhoodSample::kIndexOrder, 0.90);
  ASSERT_EQ(lattice.size(), index_order.size());
  double lattice_sum = 0.0, index_order_sum = 0.0;
  for (std::size_t i = 0; i < lattice.size(); ++i) {
    lattice_sum += lattice[i];
    index_order_sum += index_order[i];
  }
  EXPECT_GT(lattice_sum, index_order_sum + 0.02);
}

}  // namespace
}  // namespace foothold
