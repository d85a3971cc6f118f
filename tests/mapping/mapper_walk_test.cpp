// The mapper on the simulated walk (scene/walk.h), judged against the truth: the fused map covers
// clearly more of the seen ground than any one frame's map, its stable footholds stay truly safe,
// no surface is held twice; small pose errors change none of that, large ones are reported.
#include <algorithm>
#include <iostream>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/geometry/so3.h"
#include "foothold/mapping/mapper.h"
#include "mapping/mapping_test_util.h"

namespace foothold {
namespace {

const Foot& Sole() {
  static const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  return *foot;
}

const test::WalkFrames& Walk() {
  static const test::WalkFrames walk = test::MakeWalk(WalkOptions{.frames = 10}, 320, 240);
  return walk;
}

// The walk's frames analysed once at their true poses (AnalyzeFrame, with the first frame's up).
const std::vector<FrameAnalysis>& TrueAnalyses() {
  static const std::vector<FrameAnalysis> analyses = [] {
    const test::WalkFrames& walk = Walk();
    const Pose& X0 = walk.truth.cameras[0].X_WC;
    const UpEstimate up = MapperWorldUp(test::SensorCloud(walk.scans[0], X0), X0, {});
    std::vector<FrameAnalysis> out;
    for (std::size_t i = 0; i < walk.scans.size(); ++i) {
      const Pose& X_WC = walk.truth.cameras[i].X_WC;
      out.push_back(AnalyzeFrame(test::SensorCloud(walk.scans[i], X_WC), X_WC, Sole(),
                                 MapperOptions{}, up.up_W));
    }
    return out;
  }();
  return analyses;
}

// The map of the analysed frames `first`..`last` (true poses).
PatchMap FusedMap(std::size_t first, std::size_t last) {
  Mapper mapper(Sole(), MapperOptions{});
  for (std::size_t i = first; i <= last; ++i) mapper.Fuse(TrueAnalyses()[i]);
  return mapper.map();
}

// The map of frames 0..last, each pose after the first perturbed: by `error_m` in a random
// direction and `error_deg` about a random axis, or only the last one raised by `lift_m`.
PatchMap MapOf(std::size_t last, std::vector<MapUpdate>* updates, double error_m, double error_deg,
               double lift_m = 0.0) {
  const test::WalkFrames& walk = Walk();
  Mapper mapper(Sole(), MapperOptions{});
  std::mt19937 rng(17);
  std::normal_distribution<double> n(0.0, 1.0);
  for (std::size_t i = 0; i <= last; ++i) {
    const Pose& X_WC = walk.truth.cameras[i].X_WC;
    Pose X = X_WC;
    if (i > 0 && (error_m > 0.0 || error_deg > 0.0)) {
      const Eigen::Vector3d dt = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * error_m;
      const Eigen::Vector3d dr =
          Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * error_deg * M_PI / 180.0;
      X = Pose::FromRotation(Exp(dr) * X_WC.R(), X_WC.t() + dt);
    }
    if (i == last && lift_m > 0.0) X = Pose(X_WC.r(), X_WC.t() + Eigen::Vector3d(0, 0, lift_m));
    // A frame at its true pose needs no new analysis.
    const bool exact = X.r() == X_WC.r() && X.t() == X_WC.t();
    updates->push_back(exact ? mapper.Fuse(TrueAnalyses()[i])
                             : mapper.Add(test::SensorCloud(walk.scans[i], X_WC), X));
  }
  return mapper.map();
}

TEST(MapperWalk, TheFusedMapCoversMoreThanAnyFrameAndStaysSafe) {
  const test::WalkFrames& walk = Walk();
  const PatchMap fused = FusedMap(0, walk.scans.size() - 1);
  const WalkEvaluation all = EvaluateWalk(walk.truth, walk.scans, test::MapClaims(fused));
  double best_single = 0.0;
  std::size_t single_duplicates = 0;
  for (std::size_t i = 0; i < walk.scans.size(); ++i) {
    const PatchMap single = FusedMap(i, i);
    const WalkEvaluation one = EvaluateWalk(walk.truth, walk.scans, test::MapClaims(single));
    std::cout << "frame " << i << ": " << single.patches().size() << " footholds, precision "
              << one.precision << ", coverage of the walk's ground " << one.coverage
              << ", of its own " << one.frame_coverage[i] << "\n";
    best_single = std::max(best_single, one.coverage);
    single_duplicates += test::DuplicatePairs(single, 0.5 * fused.cell_size_m());
  }
  std::cout << "fused: " << fused.patches().size() << " footholds, " << all.stable
            << " stable, precision " << all.precision << ", coverage " << all.coverage << " of "
            << all.seen_ground_m2 << " m^2 (best single frame " << best_single
            << "); duplicate pairs " << test::DuplicatePairs(fused, 0.5 * fused.cell_size_m())
            << " (single frames " << single_duplicates << ")\n";
  EXPECT_GE(all.precision, 0.99);
  EXPECT_GE(all.coverage, best_single + 0.25);
  EXPECT_EQ(test::DuplicatePairs(fused, 0.5 * fused.cell_size_m()), 0u);
}

// Pose errors: each frame after the first is given a pose off by `error_m` in a random direction
// and turned by `error_deg` about a random axis; or only the last frame is raised by `lift_m`.
TEST(MapperWalk, SmallPoseErrorsDuplicateNothingLargeOnesAreReported) {
  const test::WalkFrames& walk = Walk();
  const std::size_t last = 5;  // six frames
  std::vector<MapUpdate> small_updates, large_updates, lifted_updates;
  const PatchMap small = MapOf(last, &small_updates, 0.01, 1.0);
  const PatchMap large = MapOf(last, &large_updates, 0.05, 4.0);
  const PatchMap lifted = MapOf(last, &lifted_updates, 0.0, 0.0, 0.10);
  const WalkEvaluation e = EvaluateWalk(walk.truth, walk.scans, test::MapClaims(small));
  const auto suspects = [](const std::vector<MapUpdate>& updates) {
    std::size_t n = 0;
    for (const MapUpdate& u : updates) n += u.pose_suspect;
    return n;
  };
  for (const MapUpdate& u : large_updates) {
    if (u.pose_suspect) std::cout << u.warning << "\n";
  }
  std::cout << "1 cm / 1 deg: precision " << e.precision << ", coverage " << e.coverage
            << ", duplicates " << test::DuplicatePairs(small, 0.5 * small.cell_size_m())
            << ", suspect frames " << suspects(small_updates) << "; 5 cm / 4 deg: duplicates "
            << test::DuplicatePairs(large, 0.5 * large.cell_size_m()) << ", suspect frames "
            << suspects(large_updates) << " of " << last << "; the last 10 cm up: suspect frames "
            << suspects(lifted_updates) << "\n";
  // (A rotation error of 1 degree moves ground 2 m away by 3.5 cm, so the truth judges many of
  // those frames' soles off the true surface: precision is not asked of wrong poses.)
  EXPECT_EQ(test::DuplicatePairs(small, 0.5 * small.cell_size_m()), 0u);
  EXPECT_EQ(suspects(small_updates), 0u);
  // A horizontal error leaves flat ground where it was, so not every large error shows; a
  // vertical one always does.
  EXPECT_GE(suspects(large_updates), 2u);
  EXPECT_EQ(suspects(lifted_updates), 1u);
  EXPECT_TRUE(lifted_updates.back().pose_suspect);
  EXPECT_NEAR(lifted_updates.back().surface_offset_m, 0.10, 0.02);
}

}  // namespace
}  // namespace foothold
