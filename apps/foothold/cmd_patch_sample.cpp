// foothold patch sample PATCH.json --out CLOUD [--points N] [--noise SIGMA] [--seed S]
//
// Writes a synthetic cloud: N points on each patch of the file, uniform in the patch's local
// parameter u over its boundary, each moved along the surface normal by Gaussian noise of standard
// deviation SIGMA (m). The cloud is in the patches' world frame.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "foothold/cloud/point_cloud.h"
#include "foothold/io/cloud_io.h"
#include "foothold/io/patch_json.h"
#include "foothold/patch/sampling.h"

namespace foothold::cli {
namespace {

struct PatchSampleOptions {
  std::string patch_path;
  std::string out_path;
  int points = 1000;
  double noise_m = 0.0;
  std::uint64_t seed = 1;
};

std::string LowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The "patch" command group, shared by the patch subcommands: found if another Register function
// made it already, else created.
CLI::App* PatchGroup(CLI::App& app) {
  const std::vector<CLI::App*> found =
      app.get_subcommands([](CLI::App* sub) { return sub->get_name() == "patch"; });
  if (!found.empty()) return found.front();
  CLI::App* group = app.add_subcommand("patch", "Work with patch files (docs/patch-json.md)");
  group->require_subcommand(1);
  return group;
}

void RunPatchSample(const PatchSampleOptions& options) {
  const PatchFile file = ReadPatches(options.patch_path);
  std::vector<Patch> patches;
  patches.reserve(file.patches.size());
  for (const PatchRecord& record : file.patches) patches.push_back(record.patch);
  std::mt19937_64 rng(options.seed);
  const PointCloud cloud = SamplePatchCloud(patches, options.points, options.noise_m, rng);
  WriteCloud(cloud, options.out_path);
  std::cout << "wrote " << cloud.size() << " points from " << patches.size() << " patch"
            << (patches.size() == 1 ? "" : "es") << " to " << options.out_path << "\n";
}

}  // namespace

void RegisterPatchSample(CLI::App& app) {
  auto options = std::make_shared<PatchSampleOptions>();
  CLI::App* cmd = PatchGroup(app)->add_subcommand(
      "sample", "Sample points on the patches of a patch file into a synthetic cloud");
  cmd->add_option("PATCH", options->patch_path, "Patch file (JSON, docs/patch-json.md)")
      ->required();
  cmd->add_option("--out", options->out_path, "Output cloud: .pcd or .ply (binary)")
      ->required()
      ->check(
          [](const std::string& value) -> std::string {
            const std::string ext = LowerExtension(value);
            if (ext == ".pcd" || ext == ".ply") return {};
            return "the output must end in .pcd or .ply, not '" + ext + "'";
          },
          "CLOUD");
  cmd->add_option("--points", options->points, "Points per patch")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000000));
  cmd->add_option("--noise", options->noise_m,
                  "Standard deviation (m) of the Gaussian noise along the surface normal")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", options->seed, "Seed of the random generator (mt19937_64)")
      ->capture_default_str();
  cmd->callback([options] { RunPatchSample(*options); });
}

}  // namespace foothold::cli
