// The footprint check's shadows: a sole whose end lies on the far flank of a small rock, which
// the sensor cannot see behind the rock's top, is not stable, though no point of the cloud is
// over its footprint; the same sole in front of the rock, or away from it, is. (Found on the
// built-in scene: each of its unsafe stable claims on noise seeds 5-11 was such a sole corner.)
#include <memory>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/foothold_finder.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"

namespace foothold {
namespace {

// The default camera (1 m up at the origin, looking along +x, 45 degrees down) over a ground
// with a rock of radius 6 cm whose top is 4 cm up at x = 0.8 m, without noise.
const SimulatedScan& RockScan() {
  static const SimulatedScan scan = [] {
    Terrain terrain;
    terrain.Add("ground", GroundPlane(0.0));
    terrain.Add("rock", Ellipsoid(Pose(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.8, 0.0, -0.02)),
                                  Eigen::Vector3d::Constant(0.06)));
    DepthCamera camera;
    camera.noise = DepthNoiseModel::Exact();
    return SimulateScan(terrain, camera, 1);
  }();
  return scan;
}

SeedResult SoleAt(const Eigen::Vector3d& centre_W) {
  static const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineOptions options;
  options.up_W = Eigen::Vector3d::UnitZ();
  static const FootholdFinder finder(RockScan().cloud, *foot, options);
  return finder.At(centre_W, Eigen::Vector3d::UnitX());
}

TEST(FootprintShadow, ASoleOnTheRocksHiddenFarFlankIsNotStable) {
  // The sole's rear corner at (0.85, 0.00), 5 cm behind the rock's centre, where its flank is
  // 1.3 cm above the ground and steeper than the camera's ray (49 degrees down): the camera,
  // looking over the rock's top, sees no point there. (The sole's centre is 13 cm from the
  // rock's top, beyond the neighbourhood: the fit is the ground's plane.)
  const SeedResult behind = SoleAt({0.95, 0.05, 0.0});
  ASSERT_EQ(behind.outcome, SeedOutcome::kFoothold);
  const Contact& contact = *behind.contact->contact;
  EXPECT_LT((contact.X_WS.t() - Eigen::Vector3d(0.95, 0.05, 0.0)).norm(), 0.01);
  // Nothing of the cloud rises over the footprint, and every cell is seen: only the shadow
  // tells.
  EXPECT_EQ(behind.footprint.points_high, 0u);
  EXPECT_EQ(behind.footprint.unseen, 0u);
  EXPECT_GE(behind.footprint.points_shadowing, 5u);
  EXPECT_FALSE(contact.stable);
}

TEST(FootprintShadow, TheSameSoleInFrontOfTheRockOrAwayFromItIsStable) {
  // In front, its front edge at x = 0.725, short of the rock's base (0.743): the rock is seen
  // and its shadow falls on its own far side. Behind it, 1.5 cm beyond its base (0.857), where
  // the ground is seen again. And away from it.
  for (const Eigen::Vector3d& centre_W :
       {Eigen::Vector3d(0.625, 0.0, 0.0), Eigen::Vector3d(0.97, 0.05, 0.0),
        Eigen::Vector3d(0.94, 0.3, 0.0)}) {
    SCOPED_TRACE(centre_W.transpose());
    const SeedResult s = SoleAt(centre_W);
    ASSERT_EQ(s.outcome, SeedOutcome::kFoothold);
    EXPECT_EQ(s.footprint.points_shadowing, 0u);
    EXPECT_TRUE(s.contact->contact->stable);
  }
}

}  // namespace
}  // namespace foothold
