// A plan up the real Kinect v2 stairs (0000_cloud.pcd, see ../shared/data/real/SOURCES.md): a
// mock two-step carpeted stair seen steeply from above, in an IMU-levelled frame whose +x points
// down, so up (found from the cloud, gravity_test) is about -x and a height is -x. Measured with
// `foothold run`: the floor's stable footholds lie at x = 0.97-0.98 (beside the stair, z 0.4-0.8),
// the first step's at x = 0.89 (y 0.09-0.18) and the second's at x = 0.78-0.79 (y 0.4-0.6, z
// -0.3-0.3): rises of 8 and 10 cm.
#include <cmath>
#include <iostream>
#include <memory>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/io/cloud_io.h"
#include "foothold/pipeline/foothold_finder.h"
#include "foothold/plan/footstep_planner.h"
#include "support/test_data.h"

namespace foothold {
namespace {

TEST(PlanReal, ClimbsTheKinectStairsFromTheFloorToTheSecondStep) {
  FOOTHOLD_REAL_DATA_FILE(path, "0000_cloud.pcd");
  const PointCloud cloud = ReadCloud(path);
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const FootholdFinder finder(cloud, *foot, PipelineOptions{});
  ASSERT_LT(std::acos(-finder.up().up_W.x()), 2.0 * M_PI / 180.0);
  const auto source = MakeCloudFootholdSource(finder);
  const GroundFrame& G = source->ground();
  // On the floor beside the stair, facing it (-z, the ground frame's -e1: yaw pi); the goal on
  // the second step.
  PlanRequest request;
  request.start_W = Eigen::Vector3d(0.97, 0.30, 0.55);
  request.start_height_given = true;
  request.start_yaw_rad = std::atan2(G.Heading(M_PI).dot(G.e2_W()), G.Heading(M_PI).dot(G.e1_W()));
  request.goal_W = Eigen::Vector3d(0.79, 0.45, 0.10);
  const RobotModel robot;
  const PlanResult plan = PlanFootsteps(*source, robot, request);
  ASSERT_EQ(plan.status, PlanStatus::kFound) << plan.reason;
  std::cout << plan.steps.size() - 2 << " steps, cost " << plan.cost << ", "
            << plan.stats.expansions << " expansions\n";
  for (const Footstep& s : plan.steps) {
    std::cout << "  " << ToString(s.side) << " at " << s.foothold.X_WS.t().transpose() << " height "
              << G.Height(s.foothold.X_WS.t()) << "\n";
  }
  // It starts on the floor and ends with a foot on the second step.
  EXPECT_NEAR(G.Height(plan.steps[0].foothold.X_WS.t()), -0.97, 0.03);
  EXPECT_NEAR(G.Height(plan.steps.back().foothold.X_WS.t()), -0.79, 0.03);
  // Each step within the step heights of the foot that stands.
  for (std::size_t i = 2; i < plan.steps.size(); ++i) {
    const double dz =
        G.Height(plan.steps[i].foothold.X_WS.t()) - G.Height(plan.steps[i - 1].foothold.X_WS.t());
    EXPECT_LE(dz, robot.max_step_up_m + 1e-9) << "step " << i;
    EXPECT_GE(dz, -robot.max_step_down_m - 1e-9) << "step " << i;
    EXPECT_FALSE(plan.steps[i].foothold.risky) << "step " << i;
  }
}

}  // namespace
}  // namespace foothold
