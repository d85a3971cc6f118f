// foothold fit CLOUD [--seed X,Y,Z]... [--seeds N] [--radius R | --foot SPEC] [--whole]
//                    [--surface ...] [--boundary ...] [--viewpoint X,Y,Z] [--out FILE] ...
// Fits and validates a patch at each seed of a cloud, as JSON (fitting/fit_json.h).

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cloud_input.h"
#include "commands.h"
#include "foothold/common/error.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/fitting/fit_json.h"
#include "foothold/fitting/seed_fit.h"
#include "foothold/fitting/seeds.h"

namespace foothold::cli {
namespace {

constexpr std::size_t kDefaultSeedCount = 100;

struct FitArgs {
  CloudInput cloud;
  std::vector<std::string> seeds;  ///< "x,y,z" each
  std::optional<std::size_t> seed_count;
  std::uint64_t random_seed = 0;
  std::optional<double> radius;
  std::string foot;
  bool whole = false;
  std::string surface = "auto";
  std::string boundary = "circle";
  std::vector<double> viewpoint;
  double max_residual = FitOptions{}.max_residual_m;
  double min_coverage = FitOptions{}.min_coverage;
  int min_points = FitOptions{}.min_points;
  int threads = 0;
  std::string out;
};

double NeighborhoodRadius(const FitArgs& args) {
  if (args.radius.has_value()) return *args.radius;
  if (!args.foot.empty())
    return NeighborhoodRadiusForFootprint(ParseFoot(args.foot)->FootprintRadius());
  return NeighborhoodRadiusForFoot(0.20, 0.10);
}

// The seeds: the given points snapped to the cloud, or spread seeds.
std::vector<Eigen::Vector3d> Seeds(const FitArgs& args, const PointCloud& cloud) {
  if (!args.seeds.empty()) {
    std::vector<Eigen::Vector3d> given_W;
    for (const std::string& text : args.seeds) given_W.push_back(ParseVector3(text, "--seed"));
    return SnappedSeedPoints(cloud, given_W);
  }
  return SeedPoints(
      cloud, SpreadSeeds(cloud, args.seed_count.value_or(kDefaultSeedCount), args.random_seed));
}

void RunFit(const FitArgs& args) {
  const PointCloud cloud = ReadCloudInput(args.cloud);
  SeedFitOptions options;
  options.radius_m = NeighborhoodRadius(args);
  options.threads = args.threads;
  FitOptions& fit = options.fit;
  fit.surface = SurfaceChoiceFromString(args.surface, "--surface");
  fit.plane_boundary = BoundaryTypeFromString(args.boundary, "--boundary");
  fit.viewpoint_W = args.viewpoint.empty() ? cloud.sensor_origin : ToVector3(args.viewpoint);
  fit.max_residual_m = args.max_residual;
  fit.min_coverage = args.min_coverage;
  fit.min_points = args.min_points;

  std::vector<SeedFit> fits;
  if (args.whole) {
    fits.push_back(FitWholeCloud(cloud, fit));
  } else {
    const NeighborhoodIndex index(cloud);
    const std::vector<Eigen::Vector3d> seeds_W = Seeds(args, cloud);
    fits = FitAtSeeds(cloud, index, seeds_W, options);
  }

  const nlohmann::json out = FitDocumentToJson(
      args.cloud.path, args.whole ? std::nullopt : std::optional<double>(options.radius_m),
      fit.viewpoint_W, fits);
  const std::string text = out.dump(2) + "\n";
  if (args.out.empty()) {
    std::cout << text;
    return;
  }
  WriteTextFile(args.out, text);
}

}  // namespace

void RegisterFit(CLI::App& app) {
  auto args = std::make_shared<FitArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fit",
      "Fit and validate a bounded curved patch at each seed of a cloud (or to the whole cloud), "
      "as JSON: patches that a foot can be placed on with `foothold contact`");
  AddCloudInput(cmd, &args->cloud);
  CLI::Option* seed =
      cmd->add_option("--seed", args->seeds,
                      "A seed point x,y,z (m, cloud frame), snapped to the nearest cloud point; "
                      "repeat for more");
  CLI::Option* seeds =
      cmd->add_option("--seeds", args->seed_count,
                      "Fit at N seeds spread evenly over the cloud (default 100 without --seed)");
  cmd->add_option("--random-seed", args->random_seed,
                  "Random seed of the spread seeds' first pick (deterministic)")
      ->default_val(0);
  CLI::Option* radius =
      cmd->add_option("--radius", args->radius,
                      "Neighborhood radius (m); default 1.1x the footprint radius of --foot, or "
                      "0.123 m (a 0.20x0.10 m sole)")
          ->check(CLI::PositiveNumber);
  cmd->add_option("--foot", args->foot,
                  "The foot the patches are for (rect:LxW or sphere:R, m): sets the radius")
      ->excludes(radius);
  cmd->add_flag("--whole", args->whole, "Fit one patch to all the cloud's valid points")
      ->excludes(seed)
      ->excludes(seeds);
  seed->excludes(seeds);
  cmd->add_option("--surface", args->surface, "Surface to fit")
      ->check(CLI::IsMember({"auto", "plane", "paraboloid", "sphere", "cylinder"}))
      ->default_val("auto");
  cmd->add_option("--boundary", args->boundary, "Boundary of plane patches")
      ->check(CLI::IsMember({"circle", "ellipse", "rectangle", "quad"}))
      ->default_val("circle");
  AddVector3Option(cmd, "--viewpoint", &args->viewpoint,
                   "Sensor position x,y,z (m): patch normals point to its side; default the "
                   "cloud's VIEWPOINT (the origin when it has none)");
  cmd->add_option("--max-residual", args->max_residual,
                  "Validation: largest RMS point-to-surface distance (m)")
      ->default_val(FitOptions{}.max_residual_m);
  cmd->add_option("--min-coverage", args->min_coverage,
                  "Validation: smallest fraction of the patch's cells holding points")
      ->default_val(FitOptions{}.min_coverage);
  cmd->add_option("--min-points", args->min_points, "Validation: fewest neighborhood points")
      ->default_val(FitOptions{}.min_points);
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")
      ->default_val(0)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", args->out, "Output file (default: stdout)");
  cmd->callback([args] { RunFit(*args); });
}

}  // namespace foothold::cli
