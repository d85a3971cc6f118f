// EvaluateFootholds against hand-built terrains whose answers are known, and the truth file's
// reader (ScanTruthFromJson) against the writer.
#include "foothold/scene/truth_evaluation.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "foothold/scene/scene_json.h"
#include "foothold/scene/simulate_scan.h"
#include "support/test_data.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;

const Eigen::Vector2d kHalf(0.10, 0.05);  // a 0.20 x 0.10 m sole

SoleClaim Level(double x, double y, double z, double yaw = 0.0) {
  return {Pose(Eigen::Vector3d(0.0, 0.0, yaw), Eigen::Vector3d(x, y, z)), kHalf, true};
}

// Flat ground at z = 0 and one box step 0.1 m high over x in [1, 2], y in [-1, 1].
Terrain GroundAndStep() {
  Terrain terrain;
  terrain.Add("ground", GroundPlane(0.0));
  terrain.Add("step", Box(Pose(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.5, 0.0, 0.05)),
                          Eigen::Vector3d(0.5, 1.0, 0.05)));
  return terrain;
}

// A scan of `terrain` by a small exact camera, for the coverage figures.
struct SmallScan {
  DepthCamera camera;
  SimulatedScan scan;
  explicit SmallScan(const Terrain& terrain) {
    camera.intrinsics = CameraIntrinsics::Scaled(64, 48);
    camera.noise = DepthNoiseModel::Exact();
    scan = SimulateScan(terrain, camera, 1);
  }
};

TEST(TruthEvaluation, JudgesSolesOnKnownTerrain) {
  const Terrain terrain = GroundAndStep();
  const SmallScan small(terrain);
  const std::vector<SoleClaim> claims = {
      Level(0.5, 0.0, 0.0),   // on the ground
      Level(1.5, 0.0, 0.1),   // on the step's top
      Level(0.95, 0.0, 0.0),  // its front 5 cm inside the step: the step pokes 0.1 m in
      Level(2.06, 0.0, 0.1),  // on the top, centre 6 cm past the step's far edge: tips over
      Level(1.97, 0.0, 0.1),  // 3 cm of the sole past the edge: held (the hull holds the centre)
      Level(0.5, 0.0, 0.05),  // 5 cm above the ground: nothing within 2 cm supports it
  };
  const TruthEvaluation e = EvaluateFootholds(terrain, small.camera, small.scan, claims);
  ASSERT_EQ(e.footholds.size(), claims.size());
  EXPECT_EQ(e.footholds[0].verdict, FootholdVerdict::kSafe);
  EXPECT_NEAR(e.footholds[0].max_penetration_m, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.footholds[0].support_share, 1.0);
  EXPECT_NEAR(e.footholds[0].true_slope_rad, 0.0, 1e-12);
  EXPECT_EQ(e.footholds[1].verdict, FootholdVerdict::kSafe);
  EXPECT_EQ(e.footholds[2].verdict, FootholdVerdict::kPenetrates);
  EXPECT_NEAR(e.footholds[2].max_penetration_m, 0.1, 1e-12);
  EXPECT_EQ(e.footholds[3].verdict, FootholdVerdict::kUnsupported);
  EXPECT_FALSE(e.footholds[3].centre_supported);
  EXPECT_EQ(e.footholds[4].verdict, FootholdVerdict::kSafe);
  EXPECT_EQ(e.footholds[5].verdict, FootholdVerdict::kUnsupported);
  EXPECT_DOUBLE_EQ(e.footholds[5].support_share, 0.0);
  EXPECT_EQ(e.stable, claims.size());
  EXPECT_EQ(e.stable_safe, 3u);
  EXPECT_DOUBLE_EQ(e.precision, 3.0 / 6.0);
}

TEST(TruthEvaluation, TiltedTrueGroundIsTooSteep) {
  Terrain terrain;
  // A slab tilted 40 degrees about y, its top face through the origin.
  const double tilt = 40.0 * M_PI / 180.0;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
  terrain.Add("slope", Box(Pose::FromRotation(R, R * Eigen::Vector3d(0, 0, -0.05)),
                           Eigen::Vector3d(1.0, 1.0, 0.05)));
  const SmallScan small(terrain);
  const SoleClaim on_slope{Pose::FromRotation(R, Eigen::Vector3d::Zero()), kHalf, true};
  TruthEvaluationOptions options;
  const TruthEvaluation e =
      EvaluateFootholds(terrain, small.camera, small.scan, {on_slope}, options);
  EXPECT_EQ(e.footholds[0].verdict, FootholdVerdict::kTooSteep);
  EXPECT_NEAR(e.footholds[0].true_slope_rad, tilt, 1e-9);
  options.max_slope_deg = 45.0;
  EXPECT_EQ(EvaluateFootholds(terrain, small.camera, small.scan, {on_slope}, options)
                .footholds[0]
                .verdict,
            FootholdVerdict::kSafe);
}

TEST(TruthEvaluation, CoverageCountsSeenGroundNearSafeStableSoles) {
  Terrain terrain;
  terrain.Add("ground", GroundPlane(0.0));
  const SmallScan small(terrain);
  const TruthEvaluation none = EvaluateFootholds(terrain, small.camera, small.scan, {});
  EXPECT_GT(none.seen_ground_pixels, 0u);
  EXPECT_GT(none.seen_ground_m2, 0.0);
  EXPECT_EQ(none.covered_ground_m2, 0.0);
  EXPECT_DOUBLE_EQ(none.coverage, 0.0);
  EXPECT_TRUE(std::isnan(none.precision));
  // Soles every 0.2 m over the seen ground (x 0.3..3, y -2..2 holds the 64x48 view): with a
  // coverage distance of 0.1 m every seen point is within reach of one.
  std::vector<SoleClaim> grid;
  for (double x = 0.3; x <= 3.0; x += 0.2) {
    for (double y = -2.0; y <= 2.0; y += 0.1) grid.push_back(Level(x, y, 0.0));
  }
  const TruthEvaluation all = EvaluateFootholds(terrain, small.camera, small.scan, grid);
  EXPECT_DOUBLE_EQ(all.coverage, 1.0);
  EXPECT_DOUBLE_EQ(all.precision, 1.0);
  // Unstable claims cover nothing.
  for (SoleClaim& c : grid) c.stable = false;
  EXPECT_DOUBLE_EQ(EvaluateFootholds(terrain, small.camera, small.scan, grid).coverage, 0.0);
  // The ground area: the exact scan's pixel areas add up to the imaged ground's area, which for
  // the default camera (1 m up, 45 degrees down) is the trapezoid of the view's four corner rays.
  EXPECT_GT(none.seen_ground_m2, 2.0);
  EXPECT_LT(none.seen_ground_m2, 12.0);
}

// CoverGround buckets the soles; every pixel's verdict equals the test of every sole in turn.
TEST(CoverGround, MatchesEverySoleInTurnBruteForce) {
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(160, 120);
  const SimulatedScan scan = SimulateScan(DefaultTerrain(), camera, 3);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<SoleClaim> soles;
    for (int k = 0; k < 10 + 40 * trial; ++k) {
      const Eigen::Vector3d t(0.3 + 2.2 * u(rng), -1.0 + 2.0 * u(rng), 0.1 * u(rng));
      const Eigen::Vector3d r(0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5), 6.0 * u(rng));
      soles.push_back(
          {Pose(r, t), Eigen::Vector2d(0.05 + 0.1 * u(rng), 0.03 + 0.05 * u(rng)), true});
    }
    TruthEvaluationOptions options;
    options.coverage_distance_m = 0.02 + 0.1 * u(rng);
    const GroundCoverage got = CoverGround(camera, scan, soles, options);
    ASSERT_EQ(got.pixels.size(), scan.status.size());
    std::size_t covered = 0;
    for (std::size_t i = 0; i < got.pixels.size(); ++i) {
      if (got.pixels[i] == 0) continue;
      const Eigen::Vector3d p_W = scan.true_point_W[i].cast<double>();
      bool near = false;
      for (const SoleClaim& sole : soles) {
        const Eigen::Vector3d q_S = sole.X_WS.ToLocal(p_W);
        const double dx = std::max(std::abs(q_S.x()) - sole.half_extents_m.x(), 0.0);
        const double dy = std::max(std::abs(q_S.y()) - sole.half_extents_m.y(), 0.0);
        near = near || dx * dx + dy * dy + q_S.z() * q_S.z() <=
                           options.coverage_distance_m * options.coverage_distance_m;
      }
      ASSERT_EQ(got.pixels[i] == 2, near) << "trial " << trial << " pixel " << i;
      covered += near;
    }
    EXPECT_EQ(got.covered_pixels, covered);
    EXPECT_GT(covered, 0u);
  }
}

TEST(TruthEvaluation, BadInputsFailCleanly) {
  const Terrain terrain = GroundAndStep();
  const SmallScan small(terrain);
  TruthEvaluationOptions options;
  options.sample_spacing_m = 0.0;
  EXPECT_THROW(EvaluateFootholds(terrain, small.camera, small.scan, {}, options),
               std::invalid_argument);
  options = {};
  options.max_slope_deg = 91.0;
  EXPECT_THROW(EvaluateFootholds(terrain, small.camera, small.scan, {}, options),
               std::invalid_argument);
  SoleClaim flat = Level(0.5, 0.0, 0.0);
  flat.half_extents_m.y() = 0.0;
  try {
    EvaluateFootholds(terrain, small.camera, small.scan, {flat});
    FAIL() << "a sole of zero width was judged";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("claims[0].half_extents_m"), std::string::npos);
  }
  SimulatedScan short_scan = small.scan;
  short_scan.status.pop_back();
  EXPECT_THROW(EvaluateFootholds(terrain, small.camera, short_scan, {}), std::invalid_argument);
}

TEST(ScanTruthJson, ReadsBackWhatItWrites) {
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(32, 24);
  const SimulatedScan scan = SimulateScan(DefaultTerrain(), camera, 7);
  const nlohmann::json json = ScanTruthToJson(DefaultTerrain(), camera, 7, scan);
  const ScanTruth truth = ScanTruthFromJson(json);
  EXPECT_EQ(truth.seed, 7u);
  EXPECT_EQ(ToJson(truth.terrain), ToJson(DefaultTerrain()));
  EXPECT_EQ(ToJson(truth.camera), ToJson(camera));
  // The scan renders again pixel for pixel.
  const SimulatedScan again = SimulateScan(truth.terrain, truth.camera, truth.seed);
  EXPECT_EQ(again.element, scan.element);
  EXPECT_EQ(again.status, scan.status);
}

TEST(ScanTruthJson, ReadsAFileAndNamesItInErrors) {
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(8, 6);
  const fs::path dir = test::MakeTempDir("scan_truth");
  std::ofstream(dir / "truth.json")
      << ScanTruthToJson(DefaultTerrain(), camera, 5, SimulateScan(DefaultTerrain(), camera, 5));
  const ScanTruth truth = ReadScanTruth(dir / "truth.json");
  EXPECT_EQ(truth.seed, 5u);
  EXPECT_EQ(ToJson(truth.camera), ToJson(camera));
  std::ofstream(dir / "bad.json") << "{\"seed\": 1}";
  for (const char* name : {"bad.json", "missing.json"}) {
    try {
      ReadScanTruth(dir / name);
      ADD_FAILURE() << name << " was read";
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir);
}

TEST(ScanTruthJson, BadTruthNamesTheField) {
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(8, 6);
  const nlohmann::json good =
      ScanTruthToJson(DefaultTerrain(), camera, 1, SimulateScan(DefaultTerrain(), camera, 1));
  const auto error_of = [](const nlohmann::json& j) {
    try {
      ScanTruthFromJson(j);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  nlohmann::json j = good;
  j["primitives"][2]["half_extents"][1] = -1.0;
  EXPECT_NE(error_of(j), "(no error)");
  j = good;
  j["primitives"][0]["type"] = "torus";
  EXPECT_NE(error_of(j).find("primitives[0].type"), std::string::npos);
  j = good;
  j["camera"]["fx"] = "wide";
  EXPECT_NE(error_of(j).find("camera.fx"), std::string::npos);
  j = good;
  j["camera"]["noise"].erase("baseline_m");
  EXPECT_NE(error_of(j).find("camera.noise.baseline_m"), std::string::npos);
  j = good;
  j["seed"] = -3;
  EXPECT_NE(error_of(j).find("seed"), std::string::npos);
  j = good;
  j.erase("camera");
  EXPECT_NE(error_of(j).find("truth.camera"), std::string::npos);
}

}  // namespace
}  // namespace foothold
