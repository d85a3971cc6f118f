// foothold scene: renders the built-in rough terrain through the simulated Kinect-like depth
// camera and writes the organized cloud (world frame, z up) and, optionally, the ground truth.
// With --walk N: N frames of a camera carried through the scene (scene/walk.h), each cloud in
// its sensor frame (x right, y down, z forward) as DIR/frame-NNNNNN.pcd, their poses as the TUM
// trajectory DIR/trajectory.txt and the truth of the walk as DIR/truth.json.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "cloud_input.h"
#include "commands.h"
#include "foothold/cloud/transform_cloud.h"
#include "foothold/io/cloud_io.h"
#include "foothold/io/pose_file.h"
#include "foothold/scene/scene_json.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/walk.h"

namespace foothold::cli {
namespace {

struct SceneOptions {
  std::string out;
  std::string truth;
  std::uint64_t seed = 1;
  int width = 640;
  int height = 480;
  bool exact = false;
  std::size_t walk = 0;
  double eye_height = WalkOptions{}.eye_height_m;
};

void RunWalk(const SceneOptions& options) {
  WalkOptions walk;
  walk.frames = options.walk;
  walk.eye_height_m = options.eye_height;
  const std::vector<Pose> poses = WalkCameraPoses(walk);
  const std::filesystem::path dir = options.out;
  std::filesystem::create_directories(dir);
  WalkTruth truth;
  truth.terrain = DefaultTerrain();
  std::string trajectory = "# foothold scene --walk: timestamp tx ty tz qx qy qz qw (X_WC)\n";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    DepthCamera camera;
    camera.intrinsics = CameraIntrinsics::Scaled(options.width, options.height);
    if (options.exact) camera.noise = DepthNoiseModel::Exact();
    camera.X_WC = poses[i];
    const std::uint64_t seed = options.seed + i;
    const SimulatedScan scan = SimulateScan(truth.terrain, camera, seed);
    PointCloud cloud_C = TransformCloud(scan.cloud, poses[i].Inverse());
    cloud_C.has_viewpoint = false;  // the sensor is at the origin of its own frame
    char name[32];
    std::snprintf(name, sizeof(name), "frame-%06zu.pcd", i);
    WriteCloud(cloud_C, dir / name);
    trajectory += TumTrajectoryLine({0.1 * static_cast<double>(i), poses[i]});
    truth.cameras.push_back(camera);
    truth.seeds.push_back(seed);
  }
  WriteTextFile((dir / "trajectory.txt").string(), trajectory);
  const std::string truth_path =
      options.truth.empty() ? (dir / "truth.json").string() : options.truth;
  WriteTextFile(truth_path, WalkTruthToJson(truth).dump() + "\n");
  std::cout << "scene: a walk of " << poses.size() << " frames in " << dir.string()
            << " (frame-NNNNNN.pcd in the sensor frame, trajectory.txt), truth in " << truth_path
            << "\n";
}

void RunScene(const SceneOptions& options) {
  if (options.walk > 0) {
    RunWalk(options);
    return;
  }
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(options.width, options.height);
  if (options.exact) camera.noise = DepthNoiseModel::Exact();
  const Terrain terrain = DefaultTerrain();
  const SimulatedScan scan = SimulateScan(terrain, camera, options.seed);
  WriteCloud(scan.cloud, options.out);
  std::size_t valid = 0;
  for (ReturnStatus status : scan.status) valid += status == ReturnStatus::kValid;
  std::cout << "scene: " << scan.cloud.width << "x" << scan.cloud.height << " cloud, " << valid
            << " valid points, written to " << options.out << "\n";
  if (!options.truth.empty()) {
    WriteTextFile(options.truth,
                  ScanTruthToJson(terrain, camera, options.seed, scan).dump() + "\n");
    std::cout << "scene: ground truth written to " << options.truth << "\n";
  }
}

}  // namespace

void RegisterScene(CLI::App& app) {
  auto options = std::make_shared<SceneOptions>();
  CLI::App* command = app.add_subcommand(
      "scene",
      "Render the built-in rough terrain (ground, rocks, steps, slope, ridge, bowl) through a "
      "simulated Kinect-like depth camera: an organized cloud in the world frame (z up, m) "
      "with the camera as its viewpoint, NaN where the sensor has no return");
  command
      ->add_option("--out", options->out,
                   "Cloud file to write (.pcd or .ply); with --walk, the folder of the frames")
      ->required();
  command->add_option("--truth", options->truth,
                      "Ground-truth JSON to write: the primitives, the camera and, per pixel, "
                      "the primitive hit and its true normal");
  command->add_option("--seed", options->seed, "Seed of the sensor noise and dropouts")
      ->capture_default_str();
  command->add_option("--width", options->width, "Image width (px; intrinsics scale with it)")
      ->check(CLI::Range(1, 16384))
      ->capture_default_str();
  command->add_option("--height", options->height, "Image height (px; intrinsics scale with it)")
      ->check(CLI::Range(1, 16384))
      ->capture_default_str();
  command->add_flag("--exact", options->exact,
                    "No noise, quantization, shadows or dropouts (range and grazing limits kept)");
  command
      ->add_option("--walk", options->walk,
                   "Render a walk of N frames instead: a camera carried across the scene, "
                   "each frame in its sensor frame, with trajectory.txt and truth.json")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--eye-height", options->eye_height,
                   "The walk's camera height above the ground (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->callback([options] { RunScene(*options); });
}

}  // namespace foothold::cli
