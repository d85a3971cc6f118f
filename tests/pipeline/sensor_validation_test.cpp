// The validation that follows the sensor (docs/pipeline.md: the noise model sigma(rho) sets the
// residual test, the flat-curvature tolerance, the coverage cells and the footprint checks),
// on simulated Kinect-like scans of terrains whose truth is known: far floor, where the depth
// noise and the quantization stripes grow with range, gives stable footholds, while a real
// hole, a step edge and a second surface under the sole are never claimed as stable ground.
#include <memory>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/scene/truth_evaluation.h"

namespace foothold {
namespace {

struct Judged {
  std::size_t stable = 0;
  std::size_t stable_far = 0;  // sole centre more than 2.5 m from the camera
  TruthEvaluation truth;
};

Judged RunAndJudge(const Terrain& terrain, const PipelineOptions& options) {
  const DepthCamera camera;  // 640 x 480, 1 m up, 45 degrees down, Kinect-like noise
  const SimulatedScan scan = SimulateScan(terrain, camera, 3);
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  const PipelineResult result = RunPipeline(scan.cloud, *foot, options);
  Judged j;
  std::vector<SoleClaim> claims;
  for (const SeedResult& s : result.seeds) {
    if (!s.map_index.has_value()) continue;
    const Contact& c = *s.contact->contact;
    claims.push_back({c.X_WS, Eigen::Vector2d(0.10, 0.05), c.stable});
    j.stable += c.stable;
    j.stable_far += c.stable && (c.X_WS.t() - camera.X_WC.t()).norm() > 2.5;
  }
  j.truth = EvaluateFootholds(terrain, camera, scan, claims);
  return j;
}

PipelineOptions Defaults() {
  PipelineOptions options;
  options.threads = 0;
  return options;
}

// The fixed thresholds of before: a 1 cm residual, 0.1 1/m flat curvature, 50 coverage cells,
// the paper's 3.17 mm risk (sigma's terms tiny so that max() keeps the fixed values).
PipelineOptions FixedThresholds() {
  PipelineOptions options = Defaults();
  options.noise_floor_m = 1e-6;
  options.noise_quadratic_per_m = 0.0;
  return options;
}

Terrain Floor() {
  Terrain terrain;
  terrain.Add("ground", GroundPlane(0.0));
  return terrain;
}

TEST(SensorValidation, FarFloorGivesStableFootholds) {
  const Judged sensor = RunAndJudge(Floor(), Defaults());
  const Judged fixed = RunAndJudge(Floor(), FixedThresholds());
  std::cout << "floor: " << sensor.stable << " stable (" << sensor.stable_far
            << " beyond 2.5 m), coverage " << sensor.truth.coverage
            << "; fixed thresholds: " << fixed.stable << " (" << fixed.stable_far << "), coverage "
            << fixed.truth.coverage << "\n";
  EXPECT_DOUBLE_EQ(sensor.truth.precision, 1.0);
  EXPECT_GT(sensor.stable_far, 2 * fixed.stable_far + 5);
  EXPECT_GT(sensor.truth.coverage, fixed.truth.coverage + 0.1);
  EXPECT_GE(sensor.truth.coverage, 0.8);
}

TEST(SensorValidation, AHoleIsNotClaimed) {
  // Holes 8 cm across in the floor, a row of them across the view at 1.2 m and 2 m.
  std::vector<Disc> holes;
  for (double y = -0.6; y <= 0.6; y += 0.3) {
    holes.push_back({Eigen::Vector2d(1.2, y), 0.04});
    holes.push_back({Eigen::Vector2d(2.0, y), 0.04});
  }
  Terrain terrain;
  terrain.Add("ground", GroundPlane(0.0, holes));
  const Judged j = RunAndJudge(terrain, Defaults());
  EXPECT_GT(j.stable, 30u);
  EXPECT_DOUBLE_EQ(j.truth.precision, 1.0);
}

TEST(SensorValidation, StepEdgesAndBoardsAreNotClaimed) {
  Terrain terrain;
  terrain.Add("ground", GroundPlane(0.0));
  // A step 12 cm high, and a board 3 cm thick lying on the floor.
  terrain.Add("step", Box(Pose(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.6, -0.4, 0.06)),
                          Eigen::Vector3d(0.3, 0.3, 0.06)));
  terrain.Add("board", Box(Pose(Eigen::Vector3d(0.0, 0.0, 0.3), Eigen::Vector3d(1.2, 0.4, 0.015)),
                           Eigen::Vector3d(0.25, 0.06, 0.015)));
  const Judged j = RunAndJudge(terrain, Defaults());
  EXPECT_GT(j.stable, 30u);
  EXPECT_DOUBLE_EQ(j.truth.precision, 1.0);
}

}  // namespace
}  // namespace foothold
