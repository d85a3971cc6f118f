// Plans over the built-in scene (docs/scene.md), judged against its truth: every planned step is
// a truly safe foothold (scene/truth_evaluation.h), within the robot's limits, feet alternating.
#include <cmath>
#include <iostream>
#include <memory>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/foothold_finder.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/plan/footstep_planner.h"
#include "foothold/scene/truth_evaluation.h"
#include "pipeline/scene_cloud.h"

namespace foothold {
namespace {

PlanRequest Walk(double sx, double sy, double gx, double gy) {
  PlanRequest r;
  r.start_W = Eigen::Vector3d(sx, sy, 0.0);
  r.start_height_given = true;
  r.goal_W = Eigen::Vector3d(gx, gy, 0.0);
  return r;
}

// Each step's sole judged against the scene's primitives.
void ExpectTrulySafe(const PlanResult& plan, const SimulatedScan& scan, const char* what) {
  std::vector<SoleClaim> claims;
  for (const Footstep& s : plan.steps) {
    claims.push_back({s.foothold.X_WS, Eigen::Vector2d(0.10, 0.05), true});
  }
  const TruthEvaluation e = EvaluateFootholds(DefaultTerrain(), DepthCamera{}, scan, claims);
  for (std::size_t i = 0; i < e.footholds.size(); ++i) {
    EXPECT_EQ(e.footholds[i].verdict, FootholdVerdict::kSafe)
        << what << ": step " << i << " at " << plan.steps[i].foothold.X_WS.t().transpose() << " is "
        << ToString(e.footholds[i].verdict);
  }
}

struct Case {
  const char* what;
  PlanRequest request;
  double min_top_m;  // the highest step's sole reaches at least this height
};

TEST(PlanScene, PlansOnTheSceneAreTrulySafe) {
  const SimulatedScan& scan = test::SceneScan(640, 480, 1);
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  // The on-demand source: patches fitted where the planner wants to step.
  const FootholdFinder finder(scan.cloud, *foot, PipelineOptions{});
  const auto cloud_source = MakeCloudFootholdSource(finder);
  // A ready map: the pipeline's footholds in cells of 5 cm (a planner wants a dense map).
  PipelineOptions dense;
  dense.seed_count = 3000;
  dense.cell_size_m = 0.05;
  const PipelineResult mapped = RunPipeline(scan.cloud, *foot, dense);
  const auto map_source = MakeMapFootholdSource(mapped.map, *foot);
  // The start stance sits between the ridge and rock 2; the walks go around the rocks and the
  // bowl (the staircase is climbed in footstep_planner_test's stairs).
  const Case cases[] = {
      {"across the scene", Walk(0.55, -0.25, 2.2, -0.1), -0.05},
      {"past the bowl", Walk(0.55, -0.25, 1.5, 0.35), -0.05},
      {"beyond the steps", Walk(0.55, -0.25, 2.4, -0.5), -0.05},
  };
  for (const Case& c : cases) {
    for (const FootholdSource* source : {cloud_source.get(), map_source.get()}) {
      const char* kind = source == cloud_source.get() ? "cloud" : "map";
      const PlanResult plan = PlanFootsteps(*source, RobotModel{}, c.request);
      std::cout << c.what << " (" << kind << "): " << ToString(plan.status) << ", "
                << plan.steps.size() << " placements, cost " << plan.cost << ", "
                << plan.stats.expansions << " expansions, " << 1e3 * plan.stats.time_s << " ms\n";
      ASSERT_EQ(plan.status, PlanStatus::kFound) << c.what << " (" << kind << "): " << plan.reason;
      ExpectTrulySafe(plan, scan, c.what);
      double top = -1.0;
      for (const Footstep& s : plan.steps) top = std::max(top, s.foothold.X_WS.t().z());
      EXPECT_GE(top, c.min_top_m) << c.what << " (" << kind << ")";
    }
  }
}

}  // namespace
}  // namespace foothold
