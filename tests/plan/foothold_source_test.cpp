// The foothold sources (plan/foothold_source.h) on the built-in scene: a sole pose filter gives
// the same footholds as no filter where it accepts, none where it rejects, and a foothold first
// turned down by a filter is the same foothold when asked again without one.
#include "foothold/plan/foothold_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/map/patch_map.h"
#include "foothold/pipeline/pipeline.h"
#include "pipeline/scene_cloud.h"
#include "plan/height_grid.h"
#include "support/map_entry.h"
#include "support/thrown_message.h"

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

// Wishes on a lattice over the scene's ground at several headings and height windows, asked of
// `plain` without a filter and of `filtered` with a sequence of filters: one that rejects every
// pose, one that accepts every pose, one that depends on the pose, none, and a rejecting one
// again (after the foothold was checked). Each answer must be `plain`'s where the filter
// accepts its pose and none where it rejects it.
void ExpectFiltersKeepTheFootholds(const FootholdSource& plain, const FootholdSource& filtered,
                                   const char* kind) {
  const double inf = std::numeric_limits<double>::infinity();
  const GroundFrame& G = plain.ground();
  // Accepts a sole whose centre lies on one side of a line across the scene.
  const auto half = [&](const Pose& X_WS) { return X_WS.t().x() + 0.5 * X_WS.t().y() < 1.5; };
  int found = 0, seen_by_filter = 0, half_accepted = 0, half_rejected = 0;
  for (double x = 0.5; x <= 2.6; x += 0.15) {
    for (double y = -0.9; y <= 0.9; y += 0.15) {
      for (const double yaw : {0.0, 0.6, -1.9}) {
        // Open, and a window about the scene's ground (the steps and rocks rise above it).
        for (const auto& [lo, hi] : {std::pair{-inf, inf}, std::pair{-0.1, 0.12}}) {
          const std::string what = std::string(kind) + " at " + std::to_string(x) + ", " +
                                   std::to_string(y) + " yaw " + std::to_string(yaw) + " window " +
                                   std::to_string(lo) + ".." + std::to_string(hi);
          const Eigen::Vector2d g_G = G.Ground(Eigen::Vector3d(x, y, 0.0));
          const Eigen::Vector3d heading_W = G.Heading(yaw);
          const std::optional<StepFoothold> want = plain.Find(g_G, lo, hi, heading_W);
          found += want.has_value() ? 1 : 0;
          std::vector<Pose> shown;
          EXPECT_FALSE(filtered
                           .Find(g_G, lo, hi, heading_W,
                                 [&](const Pose& X_WS) {
                                   shown.push_back(X_WS);
                                   return false;
                                 })
                           .has_value())
              << what;
          if (want.has_value()) {
            // The filter saw the foothold's pose (a cloud source may also show it the pose of
            // another seed's contact).
            EXPECT_TRUE(std::any_of(shown.begin(), shown.end(), [&](const Pose& X_WS) {
              return X_WS.t() == want->X_WS.t() && X_WS.R() == want->X_WS.R();
            })) << what;
            ++seen_by_filter;
          }
          ExpectSameFoothold(
              filtered.Find(g_G, lo, hi, heading_W, [](const Pose&) { return true; }), want,
              what + " (accepted)");
          const bool in_half = want.has_value() && half(want->X_WS);
          half_accepted += in_half ? 1 : 0;
          half_rejected += want.has_value() && !in_half ? 1 : 0;
          ExpectSameFoothold(filtered.Find(g_G, lo, hi, heading_W, half),
                             in_half ? want : std::nullopt, what + " (by the pose)");
          ExpectSameFoothold(filtered.Find(g_G, lo, hi, heading_W), want, what + " (no filter)");
          EXPECT_FALSE(
              filtered.Find(g_G, lo, hi, heading_W, [](const Pose&) { return false; }).has_value())
              << what << " (rejected once checked)";
        }
      }
    }
  }
  EXPECT_GT(found, 80) << kind;
  EXPECT_EQ(seen_by_filter, found) << kind;
  EXPECT_GT(half_accepted, 20) << kind;  // the pose-dependent filter went both ways
  EXPECT_GT(half_rejected, 20) << kind;
  // A NaN bound is refused by name.
  try {
    plain.Find(G.Ground(Eigen::Vector3d(1, 0, 0)), std::nan(""), 1.0, G.Heading(0.0));
    ADD_FAILURE() << kind << ": a NaN height bound was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("height window"), std::string::npos) << e.what();
  }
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

// The cloud source's answer, written out: the stable foothold of FootholdFinder::At at the
// highest cloud point near the snapped wish, else at the point nearest it.
TEST(FootholdSource, TheCloudSourceTriesTheNearestPointWhenTheHighestFails) {
  const SimulatedScan& scan = test::SceneScan(640, 480, 1);
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const FootholdFinder finder(scan.cloud, *foot, PipelineOptions{});
  const FootholdSourceOptions options;
  const std::unique_ptr<FootholdSource> source = MakeCloudFootholdSource(finder, options);
  const GroundFrame& G = source->ground();
  const internal::HeightGrid grid(G, scan.cloud.points, options.terrain_cell_m);
  const double inf = std::numeric_limits<double>::infinity();
  const double s = 0.05;  // the default snap_radius_m
  const auto stable_at = [&](std::size_t i) -> std::optional<Pose> {
    const SeedResult r = finder.At(scan.cloud.points[i].cast<double>(), G.Heading(0.0));
    if (r.outcome != SeedOutcome::kFoothold || !r.contact->contact->stable) return std::nullopt;
    return r.contact->contact->X_WS;
  };
  int wishes = 0, found = 0, by_the_nearest = 0;
  for (double x = 0.5; x <= 2.6; x += 0.1) {
    for (double y = -0.9; y <= 0.9; y += 0.1) {
      ++wishes;
      const Eigen::Vector2d g_G = G.Ground(Eigen::Vector3d(x, y, 0.0));
      const Eigen::Vector2d snapped = (g_G / s).array().round().matrix() * s;
      const std::optional<std::size_t> highest = grid.HighestIn(snapped, s, -inf, inf);
      const std::optional<std::size_t> nearest = grid.NearestIn(snapped, s, -inf, inf);
      std::optional<Pose> want = highest ? stable_at(*highest) : std::nullopt;
      if (!want && nearest && nearest != highest) {
        want = stable_at(*nearest);
        by_the_nearest += want.has_value() ? 1 : 0;
      }
      const std::optional<StepFoothold> got = source->Find(g_G, -inf, inf, G.Heading(0.0));
      ASSERT_EQ(got.has_value(), want.has_value()) << x << ", " << y;
      if (got) {
        EXPECT_EQ(got->X_WS.t(), want->t()) << x << ", " << y;
        ++found;
      }
    }
  }
  std::printf("[ source ] %d footholds of %d wishes, %d by the nearest point\n", found, wishes,
              by_the_nearest);
  EXPECT_GT(found, 60);
  EXPECT_GT(by_the_nearest, 10);  // the second seed is tried, and it matters
}

// A map source turns a sole down when another map surface rises over its footprint by more than
// the bump height at the entry's noise, max(1 cm, bump_sigmas sigma), and not when it rises less.
TEST(FootholdSource, AMapSourcesBumpHeightFollowsTheEntrysNoise) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [sigma_m, rise_m, clear] :
       {std::tuple{std::optional<double>{}, 0.015, false},
        std::tuple{std::optional<double>{0.001}, 0.015, false},
        std::tuple{std::optional<double>{0.005}, 0.015, true},
        std::tuple{std::optional<double>{0.005}, 0.025, false},
        std::tuple{std::optional<double>{0.005}, 0.005, true}}) {
    PatchMap map(Eigen::Vector3d::UnitZ(), 0.05);
    map.Insert(test::StableLevelDisc(Eigen::Vector3d::Zero(), 0.14, 0.9, sigma_m));
    // A small disc (no room for the sole itself) under the sole's front half.
    map.Insert(test::StableLevelDisc(Eigen::Vector3d(0.06, 0.0, rise_m), 0.03, 0.9, sigma_m));
    const std::unique_ptr<FootholdSource> source = MakeMapFootholdSource(map, *foot);
    const std::optional<StepFoothold> f =
        source->Find(Eigen::Vector2d::Zero(), -inf, inf, Eigen::Vector3d::UnitX());
    EXPECT_EQ(f.has_value(), clear) << sigma_m.value_or(-1.0) << " " << rise_m;
    if (f) {
      EXPECT_EQ(f->map_index, std::optional<std::size_t>(0));
    }
  }
  FootholdSourceOptions bad;
  for (const double v : {-1.0, std::nan("")}) {
    bad.bump_sigmas = v;
    const PatchMap map(Eigen::Vector3d::UnitZ(), 0.05);
    EXPECT_NE(test::ThrownMessage<std::invalid_argument>([&] {
                MakeMapFootholdSource(map, *foot, bad);
              }).find("bump_sigmas"),
              std::string::npos)
        << v;
  }
}

}  // namespace
}  // namespace foothold
