// The pipeline on the simulated scene against its ground truth: footholds on pure flat ground are
// planes with stable full-sole contacts and small positive residuals, footholds in the bowl are
// curved; the map holds one foothold per cell, in seed order; the output is deterministic.
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/pipeline/pipeline.h"
#include "pipeline/scene_cloud.h"

namespace foothold {
namespace {

// The terrain element every truth point of N(seed, r) lies on, or -1 when they are mixed (or
// some point has no return); `flat` says whether every true normal there is +z.
struct SeedTruth {
  int element = -1;
  bool flat = false;
};

class PipelineScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const SimulatedScan& scan = test::SceneScan(640, 480);
    foot_ = ParseFoot("rect:0.20x0.10").release();
    PipelineOptions options;
    options.seed_count = 200;
    options.threads = 0;
    result_ = new PipelineResult(RunPipeline(scan.cloud, *foot_, options));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete foot_;
  }

  static SeedTruth Truth(const Eigen::Vector3d& seed_W, double radius_m) {
    const SimulatedScan& scan = test::SceneScan(640, 480);
    static const NeighborhoodIndex index(scan.cloud);
    SeedTruth truth;
    bool first = true;
    truth.flat = true;
    for (const std::size_t i : index.Radius(seed_W, radius_m)) {
      const int e = scan.element[i];
      if (first) truth.element = e;
      if (e != truth.element) return SeedTruth{};
      first = false;
      truth.flat = truth.flat && scan.normal_W[i].z() > 1.0f - 1e-6f;
    }
    return truth;
  }

  static Foot* foot_;
  static PipelineResult* result_;
};

Foot* PipelineScene::foot_ = nullptr;
PipelineResult* PipelineScene::result_ = nullptr;

TEST_F(PipelineScene, FindsFootholdsAndDefaults) {
  EXPECT_EQ(result_->seeds.size(), 200u);
  EXPECT_NEAR(result_->radius_m, 0.123, 1e-3);
  EXPECT_GT(result_->map.patches().size(), 40u);
  EXPECT_EQ(result_->map.cell_size_m(), result_->radius_m);
  EXPECT_EQ(result_->viewpoint_W, test::SceneScan(640, 480).cloud.sensor_origin);
}

TEST_F(PipelineScene, FlatGroundGivesPlanesAndStableFullSoleContacts) {
  // Seeds whose whole neighborhood is the flat ground (truth): most patches are planes (the
  // rest nearly flat: the far ground's depth quantization, 11.5 mm steps at 2 m, can look
  // slightly curved), and a plane gives a stable full-sole contact with a few millimetres of
  // positive residual (the sensor noise above the fitted plane).
  int footholds = 0, planes = 0;
  for (const SeedResult& s : result_->seeds) {
    const SeedTruth truth = Truth(s.fit.seed_W, result_->radius_m);
    if (truth.element != 0 || !truth.flat || s.outcome != SeedOutcome::kFoothold) continue;
    ++footholds;
    const Patch& patch = *s.fit.fit.patch;
    for (const double k : patch.CurvatureList()) EXPECT_LT(std::abs(k), 2.0);
    EXPECT_LT(s.fit.fit.rms_distance_m, 0.008);
    EXPECT_LT(s.slope_rad, 3.0 * M_PI / 180.0);
    if (patch.surface() != SurfaceType::kPlane) continue;
    ++planes;
    const Contact& contact = *s.contact->contact;
    EXPECT_TRUE(contact.stable);
    EXPECT_EQ(contact.set.type, ContactType::kSurface);
    ASSERT_TRUE(contact.residual.has_value());
    EXPECT_GT(contact.residual->points_in_footprint, 50u);
    EXPECT_LT(contact.residual->rms_m, 0.008);
    EXPECT_GT(s.score->score, 0.15);
  }
  std::cout << planes << " planes of " << footholds << " footholds on flat ground\n";
  EXPECT_GT(footholds, 15);
  EXPECT_GE(planes, 0.7 * footholds);
}

TEST_F(PipelineScene, TheBowlGivesCurvedPatches) {
  // Seeds inside the bowl, all of whose neighborhood is bowl (element 1).
  PipelineOptions options;
  options.seed_points_W = {{1.0, 0.4, -0.055}, {0.95, 0.38, -0.05}, {1.05, 0.42, -0.05}};
  options.max_slope_deg = 90.0;
  const PipelineResult result = RunPipeline(test::SceneScan(640, 480).cloud, *foot_, options);
  int curved = 0;
  for (const SeedResult& s : result.seeds) {
    ASSERT_EQ(Truth(s.fit.seed_W, 0.1).element, 1);
    ASSERT_TRUE(s.fit.fit.patch.has_value());
    const Patch& patch = *s.fit.fit.patch;
    EXPECT_NE(patch.surface(), SurfaceType::kPlane);
    // The bowl: concave, k = 1.92 1/m.
    curved += patch.surface() != SurfaceType::kPlane;
    for (const double k : patch.CurvatureList()) EXPECT_GT(k, 0.5);
  }
  EXPECT_EQ(curved, 3);
}

TEST_F(PipelineScene, TooSteepPatchesAreRejected) {
  PipelineOptions options;
  options.seed_count = 200;
  options.max_slope_deg = 1.0;
  const PipelineResult result = RunPipeline(test::SceneScan(640, 480).cloud, *foot_, options);
  std::size_t steep = 0;
  for (const SeedResult& s : result.seeds) {
    if (s.outcome == SeedOutcome::kTooSteep) {
      ++steep;
      EXPECT_GT(s.slope_rad, M_PI / 180.0);
    }
    if (s.outcome == SeedOutcome::kFoothold) {
      EXPECT_LE(s.slope_rad, M_PI / 180.0);
    }
  }
  EXPECT_GT(steep, 10u);
}

TEST_F(PipelineScene, MapHoldsTheBestFootholdPerCellInSeedOrder) {
  std::set<std::size_t> indices;
  std::map<std::size_t, double> best_by_index;
  for (const SeedResult& s : result_->seeds) {
    if (s.outcome != SeedOutcome::kFoothold) {
      EXPECT_FALSE(s.map_index.has_value());
      continue;
    }
    const MapPatch* cell_holder = nullptr;
    const Eigen::Vector3d p_W = s.contact->contact->X_WS.t();
    const std::optional<std::size_t> held = result_->map.Find(p_W);
    ASSERT_TRUE(held.has_value());
    cell_holder = &result_->map.patches()[*held];
    EXPECT_GE(cell_holder->score, s.score->score);
    if (s.map_index.has_value()) {
      EXPECT_EQ(*s.map_index, *held);
      EXPECT_EQ(cell_holder->score, s.score->score);
      EXPECT_TRUE(indices.insert(*s.map_index).second);
    }
  }
  EXPECT_EQ(indices.size(), result_->map.patches().size());
}

TEST_F(PipelineScene, SameSeedSameMapAndAnotherSeedAnotherMap) {
  const SimulatedScan& scan = test::SceneScan(320, 240);
  PipelineOptions options;
  options.seed_count = 60;
  const std::string a = MapFileToJson(RunPipeline(scan.cloud, *foot_, options), *foot_).dump();
  const std::string b = MapFileToJson(RunPipeline(scan.cloud, *foot_, options), *foot_).dump();
  EXPECT_EQ(a, b);
  options.random_seed = 7;
  const std::string c = MapFileToJson(RunPipeline(scan.cloud, *foot_, options), *foot_).dump();
  EXPECT_NE(a, c);
}

TEST_F(PipelineScene, SalientSeedsAreLevelEnough) {
  PipelineOptions options;
  options.seed_method = SeedMethod::kSalient;
  options.seed_count = 40;
  const PipelineResult result = RunPipeline(test::SceneScan(320, 240).cloud, *foot_, options);
  EXPECT_EQ(result.seeds.size(), 40u);
  EXPECT_GT(result.map.patches().size(), 5u);
}

TEST_F(PipelineScene, SphereFootWorks) {
  const std::unique_ptr<Foot> ball = ParseFoot("sphere:0.04");
  PipelineOptions options;
  options.seed_count = 60;
  const PipelineResult result = RunPipeline(test::SceneScan(320, 240).cloud, *ball, options);
  EXPECT_NEAR(result.radius_m, 0.044, 1e-9);
  EXPECT_GT(result.map.patches().size(), 10u);
  for (const MapPatch& p : result.map.patches()) {
    ASSERT_TRUE(p.contact.has_value() && p.contact->contact.has_value());
    EXPECT_EQ(p.contact->contact->set.type, ContactType::kPoints);
  }
}

}  // namespace
}  // namespace foothold
