// foothold scene: renders the built-in rough terrain through the simulated Kinect-like depth
// camera and writes the organized cloud (world frame, z up) and, optionally, the ground truth.
#include <cstdint>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "cloud_input.h"
#include "commands.h"
#include "foothold/io/cloud_io.h"
#include "foothold/scene/scene_json.h"
#include "foothold/scene/simulate_scan.h"

namespace foothold::cli {
namespace {

struct SceneOptions {
  std::string out;
  std::string truth;
  std::uint64_t seed = 1;
  int width = 640;
  int height = 480;
  bool exact = false;
};

void RunScene(const SceneOptions& options) {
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
  command->add_option("--out", options->out, "Cloud file to write (.pcd or .ply)")->required();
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
  command->callback([options] { RunScene(*options); });
}

}  // namespace foothold::cli
