// The simulated depth camera: noise statistics against the model, quantization lattice, missing
// returns (grazing, range, shadows, dropouts), determinism and the default scene.
#include "foothold/scene/simulate_scan.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "foothold/scene/scene_json.h"

namespace foothold {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

Terrain FlatGround() {
  Terrain terrain;
  terrain.Add("ground", GroundPlane(0.0));
  return terrain;
}

/// A camera `height` m above the ground looking straight down: every pixel has depth = height.
DepthCamera LookingDown(double height, DepthNoiseModel noise) {
  DepthCamera camera;
  camera.X_WC = DepthCamera::LookAt(Eigen::Vector3d(0, 0, height), Eigen::Vector3d::Zero(),
                                    Eigen::Vector3d::UnitX());
  camera.noise = noise;
  return camera;
}

/// The measured depths (m) of the valid pixels of a downward scan from `height`.
std::vector<double> Depths(const SimulatedScan& scan, double height) {
  std::vector<double> depths;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    if (scan.status[i] == ReturnStatus::kValid) depths.push_back(height - scan.cloud.points[i].z());
  }
  return depths;
}

void MeanAndStd(const std::vector<double>& values, double& mean, double& std_dev) {
  double sum = 0.0;
  for (double v : values) sum += v;
  mean = sum / values.size();
  double squares = 0.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  std_dev = std::sqrt(squares / (values.size() - 1));
}

class DepthNoiseAtRange : public ::testing::TestWithParam<double> {};

TEST_P(DepthNoiseAtRange, GaussianNoiseHasTheModelSigma) {
  const double range = GetParam();
  DepthNoiseModel noise = DepthNoiseModel::Exact();
  noise.sigma_coefficient_per_m = 1.5e-3;
  const SimulatedScan scan = SimulateScan(FlatGround(), LookingDown(range, noise), 11);
  const std::vector<double> depths = Depths(scan, range);
  ASSERT_EQ(depths.size(), scan.cloud.size());
  double mean = 0.0, std_dev = 0.0;
  MeanAndStd(depths, mean, std_dev);
  const double sigma = 1.5e-3 * range * range;
  // float storage of the points adds ~1e-7 m; the standard error of the mean is sigma/554.
  EXPECT_NEAR(mean - range, 0.0, 5.0 * sigma / std::sqrt(depths.size()) + 1e-6);
  EXPECT_NEAR(std_dev / sigma, 1.0, 0.02);  // the brief asks 10%; N = 307200 gives 0.13% s.e.
}

TEST_P(DepthNoiseAtRange, QuantizedDepthsLieOnTheDisparityLattice) {
  const double range = GetParam();
  const DepthNoiseModel model;  // the default Kinect-like model: f = 580 px, b = 7.5 cm, 1/8 px
  DepthNoiseModel noise = DepthNoiseModel::Exact();
  noise.subpixel_steps = 8;
  const SimulatedScan scan = SimulateScan(FlatGround(), LookingDown(range, noise), 12);
  const double fb8 = 580.0 * 0.075 * 8;
  const double expected = fb8 / std::round(fb8 / range);
  for (double depth : Depths(scan, range)) {
    ASSERT_NEAR(depth, expected, 2e-6);
  }
  EXPECT_LE(std::abs(expected - range), 0.5 * model.DepthStep(range) * 1.01);
}

TEST_P(DepthNoiseAtRange, NoiseAndQuantizationTogether) {
  // Gaussian noise of sigma ~ 0.52 steps dithers the rounding: the error is then nearly uniform
  // on a step and independent of the noise, std = sqrt(sigma^2 + step^2/12).
  const double range = GetParam();
  DepthNoiseModel noise = DepthNoiseModel::Exact();
  noise.sigma_coefficient_per_m = 1.5e-3;
  noise.subpixel_steps = 8;
  const SimulatedScan scan = SimulateScan(FlatGround(), LookingDown(range, noise), 13);
  double mean = 0.0, std_dev = 0.0;
  MeanAndStd(Depths(scan, range), mean, std_dev);
  const double sigma = noise.Sigma(range);
  const double step = noise.DepthStep(range);
  EXPECT_NEAR(step, range * range / (8 * 580 * 0.075), 1e-15);
  EXPECT_NEAR(mean - range, 0.0, 0.02 * sigma);
  EXPECT_NEAR(std_dev / std::sqrt(sigma * sigma + step * step / 12), 1.0, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Ranges, DepthNoiseAtRange, ::testing::Values(0.8, 2.0, 3.5));

TEST(SimulateScan, DropoutsHaveTheirRate) {
  DepthNoiseModel noise = DepthNoiseModel::Exact();
  noise.dropout_rate = 0.05;
  const SimulatedScan scan = SimulateScan(FlatGround(), LookingDown(1.5, noise), 14);
  int dropouts = 0;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    const bool valid = scan.status[i] == ReturnStatus::kValid;
    ASSERT_EQ(valid, scan.cloud.points[i].allFinite()) << i;
    ASSERT_TRUE(valid || scan.status[i] == ReturnStatus::kDropout) << i;
    dropouts += !valid;
  }
  const double n = static_cast<double>(scan.cloud.size());
  const double standard_error = std::sqrt(0.05 * 0.95 / n);
  EXPECT_NEAR(dropouts / n, 0.05, 5 * standard_error);
  // Neighbouring pixels drop independently: P(both of a horizontal pair) = p^2.
  int pairs = 0;
  for (std::size_t i = 0; i + 1 < scan.cloud.size(); i += 2) {
    pairs +=
        scan.status[i] == ReturnStatus::kDropout && scan.status[i + 1] == ReturnStatus::kDropout;
  }
  EXPECT_NEAR(pairs / (n / 2), 0.05 * 0.05, 5 * std::sqrt(0.0025 / (n / 2)));
}

TEST(SimulateScan, SameSeedSameScanOtherSeedOtherScan) {
  const DepthCamera camera{CameraIntrinsics::Scaled(160, 120), DepthCamera::DefaultCameraPose(),
                           DepthNoiseModel()};
  const Terrain terrain = DefaultTerrain();
  const SimulatedScan a = SimulateScan(terrain, camera, 7);
  const SimulatedScan b = SimulateScan(terrain, camera, 7);
  const SimulatedScan c = SimulateScan(terrain, camera, 8);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  EXPECT_EQ(std::memcmp(a.cloud.points.data(), b.cloud.points.data(),
                        a.cloud.size() * sizeof(Eigen::Vector3f)),
            0);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.element, c.element);  // the truth does not depend on the seed
  int different = 0;
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    different += a.status[i] != c.status[i] ||
                 (a.status[i] == ReturnStatus::kValid && a.cloud.points[i] != c.cloud.points[i]);
  }
  EXPECT_GT(different, static_cast<int>(a.cloud.size()) / 4);
}

TEST(SimulateScan, GrazingReturnsAreMissing) {
  // The default camera sees the ground at incidence angles from 20 to 70 degrees.
  DepthCamera camera{CameraIntrinsics::Scaled(320, 240), DepthCamera::DefaultCameraPose(),
                     DepthNoiseModel::Exact()};
  camera.noise.max_incidence_rad = 50.0 * kDegree;
  const SimulatedScan scan = SimulateScan(FlatGround(), camera, 1);
  int grazing = 0, valid = 0;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    const Eigen::Vector3d p = scan.true_point_W[i].cast<double>();
    const Eigen::Vector3d to_camera = (camera.X_WC.t() - p).normalized();
    const double incidence = std::acos(to_camera.z());
    if (std::abs(incidence - 50.0 * kDegree) < 1e-5) continue;
    const ReturnStatus expected =
        incidence > 50.0 * kDegree ? ReturnStatus::kGrazing : ReturnStatus::kValid;
    ASSERT_EQ(scan.status[i], expected) << i << " incidence " << incidence / kDegree;
    grazing += expected == ReturnStatus::kGrazing;
    valid += expected == ReturnStatus::kValid;
  }
  EXPECT_GT(grazing, 10000);
  EXPECT_GT(valid, 10000);
}

TEST(SimulateScan, ReturnsBeyondTheRangeAndAboveTheHorizonAreMissing) {
  // Looking 10 degrees down from 1 m: the top of the image sees the sky, the middle the ground
  // beyond 4 m.
  DepthCamera camera{CameraIntrinsics::Scaled(320, 240),
                     DepthCamera::LookAt(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(10, 0, -0.76)),
                     DepthNoiseModel::Exact()};
  camera.noise.max_incidence_rad = 0.5 * std::numbers::pi;
  camera.noise.min_depth_m = 0.5;
  camera.noise.max_depth_m = 4.0;
  const SimulatedScan scan = SimulateScan(FlatGround(), camera, 2);
  int counts[6] = {};
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    const int row = static_cast<int>(i / 320), col = static_cast<int>(i % 320);
    const Eigen::Vector3d d_W = camera.X_WC.DirectionToWorld(camera.intrinsics.PixelRay(col, row));
    ReturnStatus expected = ReturnStatus::kNoHit;
    if (d_W.z() < 0) {
      const double depth = 1.0 / -d_W.z();  // t of the ground hit, = depth since d_C.z = 1
      if (std::abs(depth - 4.0) < 1e-9) continue;
      expected = depth > 4.0 ? ReturnStatus::kOutOfRange : ReturnStatus::kValid;
    }
    ASSERT_EQ(scan.status[i], expected) << "row " << row << " col " << col;
    ++counts[static_cast<int>(expected)];
  }
  EXPECT_GT(counts[static_cast<int>(ReturnStatus::kNoHit)], 1000);
  EXPECT_GT(counts[static_cast<int>(ReturnStatus::kOutOfRange)], 1000);
  EXPECT_GT(counts[static_cast<int>(ReturnStatus::kValid)], 1000);
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    if (scan.status[i] != ReturnStatus::kValid) continue;
    const double depth = camera.X_WC.ToLocal(scan.cloud.points[i].cast<double>()).z();
    EXPECT_LE(depth, 4.0 + 1e-5);
  }
}

TEST(SimulateScan, ProjectorShadowsFallBesideObstacles) {
  // A tall box seen from above: the projector, 7.5 cm to the camera's right, cannot light a strip
  // of ground beside the box.
  Terrain terrain = FlatGround();
  const Box box(Pose(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 0.3)),
                Eigen::Vector3d(0.1, 0.1, 0.3));
  terrain.Add("box", box);
  DepthNoiseModel noise = DepthNoiseModel::Exact();
  noise.projector_shadows = true;
  const DepthCamera camera = LookingDown(1.5, noise);
  const SimulatedScan scan = SimulateScan(terrain, camera, 3);
  const Eigen::Vector3d projector = camera.X_WC.ToWorld(Eigen::Vector3d(0.075, 0, 0));
  int shadows = 0;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    const Eigen::Vector3d p = scan.true_point_W[i].cast<double>();
    const std::optional<RayHit> blocker = Intersect(box, Ray{projector, p - projector});
    const bool blocked = scan.element[i] == 0 && blocker && blocker->t < 1.0 - 1e-6;
    if (blocker && std::abs(blocker->t - 1.0) < 1e-6) continue;  // on the shadow's edge
    ASSERT_EQ(scan.status[i] == ReturnStatus::kShadow, blocked) << i;
    shadows += blocked;
  }
  EXPECT_GT(shadows, 1000);
  noise.projector_shadows = false;
  const SimulatedScan lit = SimulateScan(terrain, LookingDown(1.5, noise), 3);
  for (ReturnStatus s : lit.status) ASSERT_NE(s, ReturnStatus::kShadow);
}

TEST(SimulateScan, DefaultSceneSeesEveryFeature) {
  const DepthCamera camera;
  const Terrain terrain = DefaultTerrain();
  const SimulatedScan scan = SimulateScan(terrain, camera, 1);
  ASSERT_EQ(scan.cloud.width, 640u);
  ASSERT_EQ(scan.cloud.height, 480u);
  ASSERT_EQ(scan.cloud.size(), 640u * 480u);
  EXPECT_TRUE(scan.cloud.IsOrganized());
  EXPECT_TRUE(scan.cloud.has_viewpoint);
  EXPECT_TRUE(scan.cloud.sensor_origin.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(scan.cloud.sensor_orientation.toRotationMatrix().isApprox(camera.X_WC.R()));
  std::vector<int> hits(terrain.elements().size(), 0);
  int valid = 0;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    ASSERT_NE(scan.status[i], ReturnStatus::kNoHit) << "every ray looks down at the ground";
    ASSERT_GE(scan.element[i], 0);
    ++hits[scan.element[i]];
    const Eigen::Vector3d n = scan.normal_W[i].cast<double>();
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);
    const Eigen::Vector3d p = scan.true_point_W[i].cast<double>();
    EXPECT_GT(n.dot(camera.X_WC.t() - p), 0.0) << "the seen side faces the camera";
    if (scan.status[i] != ReturnStatus::kValid) continue;
    ++valid;
    // The measured point lies on the pixel's ray, near the true point.
    const Eigen::Vector3d q = scan.cloud.points[i].cast<double>();
    const Eigen::Vector3d ray = (p - camera.X_WC.t()).normalized();
    EXPECT_LT(((q - camera.X_WC.t()) - (q - camera.X_WC.t()).dot(ray) * ray).norm(), 1e-5);
    EXPECT_LT((q - p).norm(), 0.08);
  }
  for (std::size_t e = 0; e < hits.size(); ++e) {
    EXPECT_GT(hits[e], 200) << terrain.elements()[e].label << " is not in view";
  }
  EXPECT_GT(valid, static_cast<int>(0.85 * scan.cloud.size()));
}

TEST(SimulateScan, TruthJsonDescribesEveryPixel) {
  const DepthCamera camera{CameraIntrinsics::Scaled(64, 48), DepthCamera::DefaultCameraPose(),
                           DepthNoiseModel()};
  const Terrain terrain = DefaultTerrain();
  const SimulatedScan scan = SimulateScan(terrain, camera, 5);
  const nlohmann::json truth = ScanTruthToJson(terrain, camera, 5, scan);
  EXPECT_EQ(truth["frame"], "world");
  EXPECT_EQ(truth["seed"], 5);
  EXPECT_EQ(truth["pixels"]["primitive_id"].size(), 64u * 48u);
  EXPECT_EQ(truth["pixels"]["normal"].size(), 3u * 64u * 48u);
  int total = 0;
  for (const auto& [name, count] : truth["status_counts"].items()) total += count.get<int>();
  EXPECT_EQ(total, 64 * 48);
  ASSERT_EQ(truth["primitives"].size(), terrain.elements().size());
  std::set<std::string> types;
  for (const nlohmann::json& p : truth["primitives"]) types.insert(p["type"]);
  EXPECT_EQ(types, (std::set<std::string>{"ground_plane", "ellipsoid", "box", "cylinder",
                                          "paraboloid_bowl"}));
  EXPECT_EQ(truth["primitives"][1]["label"], "bowl");
  EXPECT_NEAR(truth["primitives"][1]["curvature"].get<double>(), 1.92, 1e-12);
  EXPECT_EQ(truth["camera"]["fx"].get<double>(), 525.0 * 64 / 640);
  EXPECT_EQ(truth["camera"]["noise"]["subpixel_steps"], 8);
}

TEST(DepthCamera, ScaledIntrinsicsKeepTheFieldOfView) {
  const CameraIntrinsics k = CameraIntrinsics::Scaled(320, 240);
  EXPECT_EQ(k.fx, 262.5);
  EXPECT_EQ(k.fy, 262.5);
  EXPECT_EQ(k.cx, 159.5);
  EXPECT_EQ(k.cy, 119.5);
  const CameraIntrinsics full = CameraIntrinsics::Scaled(640, 480);
  const CameraIntrinsics standard;
  EXPECT_EQ(full.fx, standard.fx);
  EXPECT_EQ(full.cx, standard.cx);
  EXPECT_EQ(full.cy, standard.cy);
}

TEST(DepthCamera, DefaultPoseLooksDownAtTheTerrain) {
  const Pose X_WC = DepthCamera::DefaultCameraPose();
  EXPECT_TRUE((X_WC.R().transpose() * X_WC.R()).isIdentity(1e-12));
  EXPECT_NEAR(X_WC.R().determinant(), 1.0, 1e-12);
  const Eigen::Vector3d axis = X_WC.R().col(2);
  EXPECT_TRUE(axis.isApprox(Eigen::Vector3d(1, 0, -1).normalized()));
  EXPECT_TRUE(X_WC.R().col(0).isApprox(-Eigen::Vector3d::UnitY()));  // image right = world -y
  EXPECT_GT(X_WC.R().col(1).dot(-Eigen::Vector3d::UnitZ()), 0.0);    // image down points down
  // The optical axis meets the ground at (1, 0, 0).
  const double t = -X_WC.t().z() / axis.z();
  EXPECT_TRUE((X_WC.t() + t * axis).isApprox(Eigen::Vector3d(1, 0, 0)));
}

TEST(DepthCamera, BadValuesThrow) {
  EXPECT_THROW(CameraIntrinsics::Scaled(0, 480), std::invalid_argument);
  EXPECT_THROW(CameraIntrinsics::Scaled(640, 20000), std::invalid_argument);
  const Terrain terrain = FlatGround();
  auto throws = [&terrain](auto mutate) {
    DepthCamera camera;
    mutate(camera);
    EXPECT_THROW(SimulateScan(terrain, camera, 1), std::invalid_argument);
  };
  throws([](DepthCamera& c) { c.intrinsics.fx = 0.0; });
  throws([](DepthCamera& c) { c.intrinsics.cy = std::numeric_limits<double>::quiet_NaN(); });
  throws([](DepthCamera& c) { c.intrinsics.width = -1; });
  throws([](DepthCamera& c) { c.noise.sigma_coefficient_per_m = -1.0; });
  throws([](DepthCamera& c) { c.noise.baseline_m = 0.0; });
  throws([](DepthCamera& c) { c.noise.disparity_focal_px = -580.0; });
  throws([](DepthCamera& c) { c.noise.subpixel_steps = -8; });
  throws([](DepthCamera& c) { c.noise.max_depth_m = 0.2; });
  throws([](DepthCamera& c) { c.noise.max_incidence_rad = 2.0; });
  throws([](DepthCamera& c) { c.noise.dropout_rate = 1.5; });
  EXPECT_THROW(DepthCamera::LookAt(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(DepthCamera::LookAt(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -1)),
               std::invalid_argument);
  try {
    DepthCamera camera;
    camera.noise.dropout_rate = 1.5;
    SimulateScan(terrain, camera, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DepthNoiseModel.dropout_rate = 1.5"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace foothold
