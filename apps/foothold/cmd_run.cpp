// foothold run CLOUD... --foot rect:LxW|sphere:R [--seeds N | --seed X,Y,Z ...] [--radius R]
//                       [--up auto|X,Y,Z] [--heading X,Y,Z] [--max-slope DEG] [--config FILE]
//                       [--out map.json] [--view map.html] [--png map.png] ...
// The whole pipeline (pipeline/pipeline.h) on each cloud: the patch map as JSON (map_file.h),
// and optionally the HTML view and the PNG picture of it. Several clouds make a batch, whose
// output names hold {stem} (the cloud's file name without its extension). A ROS 1 bag gives the
// clouds of --topic (--frames, --every), named by {stamp} (the header stamp) or {index} (the
// message's index on the topic); with --world-frame, up is that frame's +z at each stamp.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bag_input.h"
#include "cloud_input.h"
#include "commands.h"
#include "foothold/common/error.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/config.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/pipeline/summary.h"
#include "foothold/view/html_view.h"
#include "foothold/view/png_view.h"

namespace foothold::cli {
namespace {

struct RunArgs {
  std::vector<std::string> clouds;
  CloudInput cloud;  ///< the depth-image options; `path` is set per cloud
  BagInput bag;
  std::string foot;
  std::vector<std::string> seeds;  ///< "x,y,z" each
  std::size_t seed_count = 0;
  std::string seed_method;
  std::uint64_t random_seed = 0;
  double radius = 0.0;
  std::string up;
  std::vector<double> heading;
  std::vector<double> viewpoint;
  double max_slope = 0.0;
  double cell_size = 0.0;
  std::string config;
  std::string out;
  std::string view;
  std::string png;
  std::vector<int> png_size = {1280, 960};
  int threads = 0;
  bool quiet = false;
  // The options that were given (flags override the config).
  CLI::Option* seed_count_option = nullptr;
  CLI::Option* seed_method_option = nullptr;
  CLI::Option* random_seed_option = nullptr;
  CLI::Option* radius_option = nullptr;
  CLI::Option* max_slope_option = nullptr;
  CLI::Option* cell_size_option = nullptr;
  CLI::Option* threads_option = nullptr;
};

// A one-line progress bar on stderr, redrawn when its percentage changes.
class ProgressBar {
 public:
  void Update(std::string_view stage, std::size_t done, std::size_t total) {
    const int percent = total == 0 ? 100 : static_cast<int>(100 * done / total);
    if (stage == stage_ && percent == percent_) return;
    stage_ = std::string(stage);
    percent_ = percent;
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::fprintf(stderr, "\r%-8s [%s%s] %3d%% (%zu/%zu)", stage_.c_str(),
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), ' ').c_str(), percent, done,
                 total);
    std::fflush(stderr);
  }
  void Finish() {
    if (percent_ >= 0) std::fprintf(stderr, "\r\033[K");
  }

 private:
  std::string stage_;
  int percent_ = -1;
};

// The options: the defaults, then the config file, then the flags that were given.
PipelineConfig Options(const RunArgs& args) {
  PipelineConfig config;
  config.options.threads = 0;  // the CLI uses every core unless told otherwise
  if (!args.config.empty()) config = ReadPipelineConfig(args.config, config.options);
  PipelineOptions& o = config.options;
  if (!args.foot.empty()) config.foot = args.foot;
  if (!config.foot.has_value()) {
    throw CLI::RequiredError("--foot (or \"foot\" in the --config file)");
  }
  if (!args.seeds.empty()) {
    o.seed_points_W.clear();
    for (const std::string& text : args.seeds)
      o.seed_points_W.push_back(ParseVector3(text, "--seed"));
  }
  if (args.seed_count_option->count() > 0) {
    o.seed_count = args.seed_count;
    o.seed_points_W.clear();
  }
  if (args.seed_method_option->count() > 0) {
    o.seed_method = SeedMethodFromString(args.seed_method, "--seed-method");
  }
  if (args.random_seed_option->count() > 0) o.random_seed = args.random_seed;
  if (args.radius_option->count() > 0) o.radius_m = args.radius;
  if (!args.up.empty()) {
    if (args.up == "auto") {
      o.up_W.reset();
    } else {
      o.up_W = ParseVector3(args.up, "--up");
    }
  }
  if (!args.heading.empty()) o.heading_W = ToVector3(args.heading);
  if (!args.viewpoint.empty()) o.viewpoint_W = ToVector3(args.viewpoint);
  if (args.max_slope_option->count() > 0) o.max_slope_deg = args.max_slope;
  if (args.cell_size_option->count() > 0) o.cell_size_m = args.cell_size;
  if (args.threads_option->count() > 0) o.threads = args.threads;
  o.Validate();
  return config;
}

// The names of one frame's outputs: {stem}, and a bag message's {stamp} and {index}.
struct FrameNames {
  std::string stem;
  std::string stamp;
  std::string index;
};

// `pattern` with every {stem}, {stamp} and {index} replaced.
std::string Expand(const std::string& pattern, const FrameNames& names) {
  std::string out = pattern;
  for (const auto& [key, value] :
       {std::pair<std::string_view, const std::string&>{"{stem}", names.stem},
        {"{stamp}", names.stamp},
        {"{index}", names.index}}) {
    for (std::size_t at = out.find(key); at != std::string::npos;
         at = out.find(key, at + value.size())) {
      out.replace(at, key.size(), value);
    }
  }
  return out;
}

bool Has(const std::string& pattern, std::string_view key) {
  return pattern.find(key) != std::string::npos;
}

// A batch must name each output per frame: --out is required, and every output holds {stem}
// (several files) and {stamp} or {index} (a bag of several frames); two clouds with one stem
// would write the same files.
void CheckBatch(const RunArgs& args) {
  std::size_t frames = 0;
  bool bag_batch = false;
  for (const std::string& path : args.clouds) {
    const std::size_t n = IsBagPath(path) ? CountBagFrames(path, args.bag) : 1;
    frames += n;
    bag_batch = bag_batch || n > 1;
  }
  const bool files = args.clouds.size() > 1;
  if (frames < 2 && !files) return;
  const std::string need = std::string(files ? "{stem}" : "") +
                           (files && bag_batch ? " and " : "") +
                           (bag_batch ? "{stamp} or {index}" : "");
  if (args.out.empty()) {
    throw CLI::ValidationError("--out", "a batch of " + std::to_string(frames) +
                                            " clouds needs --out with " + need +
                                            ", e.g. maps/{stem}-{index}.json");
  }
  for (const auto& [name, value] : {std::pair<std::string, const std::string&>{"--out", args.out},
                                    {"--view", args.view},
                                    {"--png", args.png}}) {
    if (value.empty()) continue;
    if ((files && !Has(value, "{stem}")) ||
        (bag_batch && !Has(value, "{stamp}") && !Has(value, "{index}"))) {
      throw CLI::ValidationError(
          name, "\"" + value + "\" has no " + need + ": every cloud of the batch would write it");
    }
  }
  std::set<std::string> stems;
  for (const std::string& path : args.clouds) {
    const std::string stem = std::filesystem::path(path).stem().string();
    if (!stems.insert(stem).second) {
      throw CLI::ValidationError(
          "clouds", "two clouds have the stem \"" + stem + "\" and would write the same files");
    }
  }
}

// What became of the seeds, by outcome and by rejection test, and the hints (summary.h).
void PrintSeedSummary(const PipelineResult& result, const PipelineOptions& options) {
  const SeedSummary summary = SummarizeSeeds(result);
  std::string line = "run: seeds:";
  for (std::size_t o = 0; o < kSeedOutcomeCount; ++o) {
    if (summary.outcomes[o] == 0) continue;
    line += " " + std::to_string(summary.outcomes[o]) + " " +
            std::string(ToString(static_cast<SeedOutcome>(o)));
    if (static_cast<SeedOutcome>(o) == SeedOutcome::kRejected) {
      std::string by;
      for (std::size_t r = 1; r < kPatchRejectionCount; ++r) {
        if (summary.rejections[r] == 0) continue;
        by += (by.empty() ? "" : ", ") + std::string(ToString(static_cast<PatchRejection>(r))) +
              " " + std::to_string(summary.rejections[r]);
      }
      line += " (" + by + ")";
    }
    line += ",";
  }
  line.back() = '\n';
  std::fputs(line.c_str(), stderr);
  for (const std::string& hint : SeedHints(summary, result, options)) {
    std::fprintf(stderr, "run: hint: %s\n", hint.c_str());
  }
}

// Runs the pipeline on one cloud and writes its outputs; returns whether its map holds any
// foothold. `label` names the cloud in a batch ("2/5 path: "); `X_WS`, when given, sets up (the
// world's +z) unless the options fix it.
bool RunCloud(const RunArgs& args, PipelineConfig config, const Foot& foot, const PointCloud& cloud,
              const FrameNames& names, const std::string& label, const std::optional<Pose>& X_WS) {
  if (X_WS.has_value() && !config.options.up_W.has_value()) {
    config.options.up_W = X_WS->R().transpose() * Eigen::Vector3d::UnitZ();
  }
  ProgressBar bar;
  PipelineProgress progress;
  if (!args.quiet && isatty(STDERR_FILENO) == 1) {
    progress = [&bar, &label](std::string_view stage, std::size_t done, std::size_t total) {
      bar.Update(label + std::string(stage), done, total);
    };
  }
  const PipelineResult result = RunPipeline(cloud, foot, config.options, progress);
  bar.Finish();

  const nlohmann::json map = MapFileToJson(result, foot);
  if (args.out.empty()) {
    std::cout << MapFileText(map);
  } else {
    WriteMapFile(Expand(args.out, names), map);
  }
  if (!args.view.empty()) WriteHtmlView(Expand(args.view, names), cloud, map);
  if (!args.png.empty()) {
    WritePngView(Expand(args.png, names), cloud, map, args.png_size[0], args.png_size[1]);
  }

  if (!args.quiet) {
    const PipelineTimings& t = result.timings;
    std::fprintf(stderr,
                 "run: %s%zu seeds, %zu footholds in the map (%d found); %.1f ms (up %.1f, index "
                 "%.1f, seeds %.1f, fit %.1f, contact %.1f, map %.1f)\n",
                 label.c_str(), result.seeds.size(), result.map.patches().size(),
                 map["outcomes"]["foothold"].get<int>(), 1e3 * t.total_s, 1e3 * t.up_s,
                 1e3 * t.index_s, 1e3 * t.seeds_s, 1e3 * t.fit_s, 1e3 * t.contact_s, 1e3 * t.map_s);
    std::fprintf(stderr, "run: %s\n", result.up.explanation.c_str());
    PrintSeedSummary(result, config.options);
  }
  return !result.map.patches().empty();
}

// Runs every cloud in turn (each frame of a bag); returns whether every map holds a foothold.
bool RunRun(const RunArgs& args) {
  CheckBatch(args);
  const PipelineConfig config = Options(args);
  const std::unique_ptr<Foot> foot = ParseFoot(*config.foot);
  const bool batch = args.clouds.size() > 1;
  bool all = true;
  for (std::size_t k = 0; k < args.clouds.size(); ++k) {
    const std::string& path = args.clouds[k];
    const std::string stem = std::filesystem::path(path).stem().string();
    // In a batch the bar's stage and the summary name the cloud's place in it, e.g. "2/5 fit".
    const std::string place =
        batch ? std::to_string(k + 1) + "/" + std::to_string(args.clouds.size()) + " " : "";
    if (!IsBagPath(path)) {
      CloudInput input = args.cloud;
      input.path = path;
      all = RunCloud(args, config, *foot, ReadCloudInput(input), {stem, "", ""},
                     batch ? place + path + ": " : "", std::nullopt) &&
            all;
      continue;
    }
    const BagCounts counts = ForEachBagFrame(path, args.bag, [&](BagFrame& frame) {
      const std::string label = place + path + " #" + std::to_string(frame.index) + ": ";
      all = RunCloud(args, config, *foot, frame.cloud_S,
                     {stem, frame.stamp, std::to_string(frame.index)}, label, frame.X_WS) &&
            all;
    });
    if (!args.quiet) {
      std::fprintf(stderr, "run: %s: %s\n", path.c_str(),
                   DescribeBagCounts(args.bag, counts).c_str());
    }
    if (counts.used == 0) all = false;
  }
  return all;
}

}  // namespace

void RegisterRun(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "The whole pipeline on a cloud: seeds, neighborhoods, fitted and validated patches, the "
      "foot's contact on each with its positive residual, scores, and the patch map as JSON "
      "(docs/pipeline.md); optionally an HTML view and a PNG picture of it. Several clouds make "
      "a batch: the output names hold {stem}, e.g. --out maps/{stem}.json");
  AddCloudInputs(cmd, &args->clouds, &args->cloud);
  AddBagOptions(cmd, &args->bag,
                "For a bag: up is this frame's +z (REP 103: odom, map) at each message's stamp, "
                "from the bag's /tf and /tf_static; a message without that pose is skipped");
  cmd->add_option("--foot", args->foot, "The foot: rect:LxW or sphere:R (m)");
  CLI::Option* seed = cmd->add_option(
      "--seed", args->seeds,
      "A seed point x,y,z (m, cloud frame), snapped to the nearest cloud point; repeat for more");
  args->seed_count_option =
      cmd->add_option("--seeds", args->seed_count, "How many seeds to pick (default 300)")
          ->excludes(seed);
  args->seed_method_option =
      cmd->add_option("--seed-method", args->seed_method,
                      "How to pick them: ground (the default: on up-facing ground, even over its "
                      "area), dense (every ground cell), spread (even over the points) or salient")
          ->check(CLI::IsMember({"ground", "dense", "spread", "salient"}));
  args->random_seed_option = cmd->add_option(
      "--random-seed", args->random_seed, "Seed of the random choices (default 0; deterministic)");
  args->radius_option = cmd->add_option("--radius", args->radius,
                                        "Neighborhood radius (m); default 1.1x the foot's "
                                        "footprint radius (0.123 m for rect:0.20x0.10)")
                            ->check(CLI::PositiveNumber);
  cmd->add_option("--up", args->up,
                  "Up (gravity's opposite) in the cloud frame: x,y,z, or auto (the default: +z "
                  "for a cloud registered in a world frame, else the normal of the dominant "
                  "surfaces the sensor looks down on; the run says which up it used and why)");
  AddVector3Option(cmd, "--heading", &args->heading,
                   "Preferred heading of the foot's x axis (cloud frame); default each patch's x");
  AddVector3Option(cmd, "--viewpoint", &args->viewpoint,
                   "Sensor position x,y,z (m): patch normals point to its side; default the "
                   "cloud's VIEWPOINT (the origin when it has none)");
  args->max_slope_option =
      cmd->add_option("--max-slope", args->max_slope,
                      "Steepest patch to stand on (degrees from up; default 35)")
          ->check(CLI::Range(0.0, 90.0));
  args->cell_size_option = cmd->add_option("--cell-size", args->cell_size,
                                           "Map cell side (m); default the neighborhood radius");
  cmd->add_option("--config", args->config,
                  "YAML config with any pipeline option (config/default.yaml lists them); the "
                  "flags override it");
  cmd->add_option("--out", args->out,
                  "Map file to write (default: stdout); {stem} is the cloud's file name without "
                  "its extension, {stamp} and {index} a bag message's header stamp and index "
                  "(required in a batch)");
  cmd->add_option("--view", args->view,
                  "Also write a self-contained HTML view of the map ({stem} as for --out)");
  cmd->add_option("--png", args->png, "Also write a PNG picture of the map ({stem} as for --out)");
  AddPngSizeOption(cmd, &args->png_size);
  args->threads_option =
      cmd->add_option("--threads", args->threads,
                      "Worker threads (default 0: all cores); the output does not depend on it")
          ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", args->quiet, "No progress bar and no summary on stderr");
  // No foothold in the map (of any cloud of a batch): exit code kNoFoothold (every map is
  // still written).
  cmd->callback([args] {
    if (!RunRun(*args)) SetExitCode(kNoFoothold);
  });
}

}  // namespace foothold::cli
