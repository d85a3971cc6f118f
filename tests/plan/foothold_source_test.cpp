// The foothold sources (plan/foothold_source.h) on the built-in scene: a sole pose filter gives
// the same footholds as no filter where it accepts, none where it rejects, and a foothold first
// turned down by a filter is the same foothold when asked again without one.
#include "foothold/plan/foothold_source.h"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/pipeline.h"
#include "pipeline/scene_cloud.h"

namespace foothold {
namespace {

void ExpectSameFoothold(const std::optional<StepFoothold>& a, const std::optional<StepFoothold>& b,
                        const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (!a.has_value()) return;
  EXPECT_EQ(a->X_WS.t(), b->X_WS.t()) << what;
  EXPECT_EQ(a->X_WS.R(), b->X_WS.R()) << what;
  EXPECT_EQ(a->points_W, b->points_W) << what;
  EXPECT_EQ(a->type, b->type) << what;
  EXPECT_EQ(a->positive_residual_m, b->positive_residual_m) << what;
  EXPECT_EQ(a->risky, b->risky) << what;
  EXPECT_EQ(a->score, b->score) << what;
  EXPECT_EQ(a->map_index, b->map_index) << what;
}

// Wishes on a lattice over the scene's ground at several headings, asked of `plain` without a
// filter and of `filtered` with a rejecting filter, an accepting one and none, in that order.
void ExpectFiltersKeepTheFootholds(const FootholdSource& plain, const FootholdSource& filtered,
                                   const char* kind) {
  const double inf = std::numeric_limits<double>::infinity();
  const GroundFrame& G = plain.ground();
  int found = 0, seen_by_filter = 0;
  for (double x = 0.5; x <= 2.6; x += 0.15) {
    for (double y = -0.9; y <= 0.9; y += 0.15) {
      for (const double yaw : {0.0, 0.6, -1.9}) {
        const std::string what = std::string(kind) + " at " + std::to_string(x) + ", " +
                                 std::to_string(y) + " yaw " + std::to_string(yaw);
        const Eigen::Vector2d g_G = G.Ground(Eigen::Vector3d(x, y, 0.0));
        const Eigen::Vector3d heading_W = G.Heading(yaw);
        const std::optional<StepFoothold> want = plain.Find(g_G, -inf, inf, heading_W);
        found += want.has_value() ? 1 : 0;
        std::optional<Pose> shown;
        const std::optional<StepFoothold> rejected =
            filtered.Find(g_G, -inf, inf, heading_W, [&](const Pose& X_WS) {
              shown = X_WS;
              return false;
            });
        EXPECT_FALSE(rejected.has_value()) << what;
        if (want.has_value()) {
          // The filter saw the foothold's pose.
          ASSERT_TRUE(shown.has_value()) << what;
          EXPECT_EQ(shown->t(), want->X_WS.t()) << what;
          EXPECT_EQ(shown->R(), want->X_WS.R()) << what;
          ++seen_by_filter;
        }
        ExpectSameFoothold(
            filtered.Find(g_G, -inf, inf, heading_W, [](const Pose&) { return true; }), want,
            what + " (accepted)");
        ExpectSameFoothold(filtered.Find(g_G, -inf, inf, heading_W), want, what + " (no filter)");
      }
    }
  }
  EXPECT_GT(found, 40) << kind;
  EXPECT_EQ(seen_by_filter, found) << kind;
}

TEST(FootholdSource, AFilterTurnsFootholdsDownAndKeepsTheRestTheSame) {
  const SimulatedScan& scan = test::SceneScan(640, 480, 1);
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const FootholdFinder finder(scan.cloud, *foot, PipelineOptions{});
  ExpectFiltersKeepTheFootholds(*MakeCloudFootholdSource(finder), *MakeCloudFootholdSource(finder),
                                "cloud");
  PipelineOptions dense;
  dense.seed_count = 1500;
  dense.cell_size_m = 0.05;
  const PipelineResult mapped = RunPipeline(scan.cloud, *foot, dense);
  ExpectFiltersKeepTheFootholds(*MakeMapFootholdSource(mapped.map, *foot),
                                *MakeMapFootholdSource(mapped.map, *foot), "map");
}

}  // namespace
}  // namespace foothold
