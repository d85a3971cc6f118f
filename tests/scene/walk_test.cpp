// The simulated walk (scene/walk.h): its camera path, its truth file, and the walk evaluation's
// union of the frames' seen ground.
#include "foothold/scene/walk.h"

#include <cmath>

#include <gtest/gtest.h>

#include "foothold/common/error.h"

namespace foothold {
namespace {

TEST(WalkCameraPoses, FollowThePathAtEyeHeightLookingDown) {
  const WalkOptions walk;
  const std::vector<Pose> poses = WalkCameraPoses(walk);
  ASSERT_EQ(poses.size(), walk.frames);
  EXPECT_NEAR(poses.front().t().x(), walk.start_x_m, 1e-12);
  EXPECT_NEAR(poses.back().t().x(), walk.end_x_m, 1e-12);
  for (const Pose& X_WC : poses) {
    EXPECT_NEAR(X_WC.t().z(), walk.eye_height_m, 1e-12);
    // The optical axis is pitched pitch_deg below the horizon; the image rows stay level.
    const Eigen::Vector3d z_C = X_WC.R().col(2), x_C = X_WC.R().col(0);
    EXPECT_NEAR(std::asin(-z_C.z()) * 180.0 / M_PI, walk.pitch_deg, 1e-9);
    EXPECT_NEAR(x_C.z(), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(std::atan2(z_C.y(), z_C.x())) * 180.0 / M_PI, 0.0,
                walk.yaw_sway_deg + 1e-9);
  }
  EXPECT_NEAR(std::atan2(poses[0].R()(1, 2), poses[0].R()(0, 2)) * 180.0 / M_PI, walk.yaw_sway_deg,
              1e-9);
  const std::vector<Pose> one = WalkCameraPoses(WalkOptions{.frames = 1});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].t(), poses[0].t());
  const std::vector<Pose> down = WalkCameraPoses(WalkOptions{.frames = 2, .pitch_deg = 90.0});
  EXPECT_NEAR(down[0].R().col(2).z(), -1.0, 1e-12);
}

TEST(WalkOptions, EveryRuleFailsWithItsName) {
  const auto message = [](WalkOptions o) {
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no throw)");
  };
  EXPECT_EQ(message(WalkOptions{.frames = 0}), "frames = 0: must be >= 1");
  EXPECT_EQ(message(WalkOptions{.eye_height_m = 0}),
            "eye_height_m = 0: must be finite and > 0 (m)");
  EXPECT_EQ(message(WalkOptions{.pitch_deg = 0}), "pitch_deg = 0: must be in (0, 90] (degrees)");
  EXPECT_EQ(message(WalkOptions{.start_x_m = INFINITY}), "start_x_m = inf: must be finite (m)");
  EXPECT_EQ(message(WalkOptions{.yaw_sway_deg = 90}),
            "yaw_sway_deg = 90: must be in [0, 90) (degrees)");
}

TEST(WalkTruth, RoundTripsThroughJson) {
  WalkTruth truth;
  truth.terrain = DefaultTerrain();
  for (const Pose& X : WalkCameraPoses(WalkOptions{.frames = 3})) {
    DepthCamera camera;
    camera.X_WC = X;
    truth.cameras.push_back(camera);
    truth.seeds.push_back(truth.seeds.size() + 5);
  }
  const WalkTruth back = WalkTruthFromJson(WalkTruthToJson(truth));
  ASSERT_EQ(back.cameras.size(), 3u);
  EXPECT_EQ(back.seeds, truth.seeds);
  EXPECT_EQ(back.terrain.elements().size(), truth.terrain.elements().size());
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(back.cameras[i].X_WC.t().isApprox(truth.cameras[i].X_WC.t(), 1e-12));
    EXPECT_TRUE(back.cameras[i].X_WC.R().isApprox(truth.cameras[i].X_WC.R(), 1e-12));
  }
  nlohmann::json bad = WalkTruthToJson(truth);
  bad["frames"][1]["seed"] = -1;
  EXPECT_THROW(WalkTruthFromJson(bad), std::invalid_argument);
  bad["frames"] = nlohmann::json::array();
  EXPECT_THROW(WalkTruthFromJson(bad), std::invalid_argument);
  EXPECT_THROW(ReadWalkTruth("/nonexistent/truth.json"), ParseError);
}

// The union of two identical frames is one frame's ground; of two disjoint views, about the sum.
TEST(EvaluateWalk, SeenGroundIsTheUnionOfTheFrames) {
  WalkTruth truth;
  truth.terrain = DefaultTerrain();
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(160, 120);
  truth.cameras = {camera, camera};
  truth.seeds = {1, 1};
  const std::vector<SimulatedScan> scans = SimulateWalk(truth);
  const WalkEvaluation twice = EvaluateWalk(truth, scans, {});
  WalkTruth once = truth;
  once.cameras.resize(1);
  once.seeds.resize(1);
  const WalkEvaluation single = EvaluateWalk(once, {scans[0]}, {});
  EXPECT_GT(single.seen_ground_m2, 1.0);
  EXPECT_DOUBLE_EQ(twice.seen_ground_m2, single.seen_ground_m2);
  EXPECT_EQ(twice.covered_ground_m2, 0.0);
  // A view turned away (looking along -x from x = 5 m) sees other ground.
  truth.cameras[1].X_WC = DepthCamera::LookAt({5.0, 0.0, 1.0}, {6.0, 0.0, 0.0});
  const WalkEvaluation apart = EvaluateWalk(truth, SimulateWalk(truth), {});
  EXPECT_GT(apart.seen_ground_m2, 1.9 * single.seen_ground_m2);
  // A claim covering ground is judged once and covers the ground near it.
  const SoleClaim sole{Pose(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.7, 0.7, 0.0)),
                       Eigen::Vector2d(0.1, 0.05), true};
  const WalkEvaluation claimed = EvaluateWalk(once, {scans[0]}, {sole});
  ASSERT_EQ(claimed.footholds.size(), 1u);
  EXPECT_EQ(claimed.stable_safe, 1u);
  EXPECT_GT(claimed.covered_ground_m2, 0.05);
  EXPECT_THROW(EvaluateWalk(truth, {scans[0]}, {}), std::invalid_argument);
  EXPECT_THROW(EvaluateWalk(once, {scans[0]}, {}, {}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
