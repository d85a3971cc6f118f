// foothold map CLOUD... --foot SPEC [--poses TRAJ.txt [--match auto|order|time] [--max-gap S]]
//                       [--up X,Y,Z] [--region R] [--seeds N] [--config FILE] [--out MAP.json]
//                       [--view MAP.html] [--png MAP.png] ...
// The multi-frame mapper (mapping/mapper.h) over a sequence of clouds, each with its sensor
// pose: one world patch map. Poses, for each frame, from the first source that has one:
//  1. --poses: a TUM RGB-D trajectory (timestamp tx ty tz qx qy qz qw, the sensor in the world),
//     matched to the frames by order or by the timestamp in their file names (--match);
//  2. a 4x4 camera-to-world matrix file beside the frame (the 7-Scenes / 3DMatch layout:
//     frame-000150.pose.txt beside frame-000150.depth.png);
//  3. the cloud's VIEWPOINT, when it is not the identity (which every PCD writer puts by
//     default): a cloud registered in the world, its points in W and the sensor's pose in W as
//     its viewpoint (as `foothold scene` writes), taken as it is.
// A ROS 1 bag gives the clouds of --topic (--frames, --every), each with its sensor's pose in
// --world-frame at its header stamp from the bag's /tf and /tf_static (up: that frame's +z,
// REP 103); a bag without transforms holds clouds already in one world frame (identity poses).

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "bag_input.h"
#include "cloud_input.h"
#include "commands.h"
#include "foothold/cloud/transform_cloud.h"
#include "foothold/common/error.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/io/pose_file.h"
#include "foothold/mapping/mapper.h"
#include "foothold/mapping/mapper_json.h"
#include "foothold/pipeline/config.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/view/html_view.h"
#include "foothold/view/png_view.h"

namespace foothold::cli {
namespace {

struct MapArgs {
  std::vector<std::string> clouds;
  CloudInput cloud;
  BagInput bag;
  std::string foot;
  std::string poses;
  std::string match = "auto";
  double max_gap = 0.02;
  std::vector<double> up;
  double region = 5.0;
  std::size_t seed_count = 0;
  std::string config;
  std::string out;
  std::string view;
  std::string png;
  std::vector<int> png_size = {1280, 960};
  int threads = 0;
  bool quiet = false;
  CLI::Option* seed_count_option = nullptr;
  CLI::Option* threads_option = nullptr;
};

MapperOptions Options(const MapArgs& args, std::string* foot) {
  PipelineConfig config;
  config.options.threads = 0;
  if (!args.config.empty()) config = ReadPipelineConfig(args.config, config.options);
  if (!args.foot.empty()) config.foot = args.foot;
  if (!config.foot.has_value())
    throw CLI::RequiredError("--foot (or \"foot\" in the --config file)");
  *foot = *config.foot;
  MapperOptions options;
  options.pipeline = config.options;
  if (!args.up.empty()) {
    options.pipeline.up_W = ToVector3(args.up);
  } else if (!args.bag.world_frame.empty()) {
    options.pipeline.up_W = Eigen::Vector3d::UnitZ();  // REP 103: a world frame's z is up
  }
  if (args.seed_count_option->count() > 0) options.pipeline.seed_count = args.seed_count;
  if (args.threads_option->count() > 0) options.pipeline.threads = args.threads;
  options.region_radius_m = args.region;
  options.Validate();
  return options;
}

// The pose of each frame, by the rule in the file comment; clouds registered in W come with the
// identity (their points are already in W).
std::vector<std::optional<Pose>> FramePoses(const MapArgs& args) {
  std::vector<std::optional<Pose>> poses(args.clouds.size());
  const bool bags = std::any_of(args.clouds.begin(), args.clouds.end(), IsBagPath);
  if (bags && !args.poses.empty()) {
    throw CLI::ValidationError("--poses", "a bag's poses come from its /tf (--world-frame)");
  }
  if (!args.poses.empty()) {
    const std::vector<StampedPose> trajectory = ReadTumTrajectory(args.poses);
    std::vector<std::filesystem::path> frames(args.clouds.begin(), args.clouds.end());
    const std::vector<Pose> matched = PosesForFrames(
        trajectory, frames, PoseMatchFromString(args.match, "--match"), args.max_gap, args.poses);
    for (std::size_t i = 0; i < matched.size(); ++i) poses[i] = matched[i];
    return poses;
  }
  for (std::size_t i = 0; i < args.clouds.size(); ++i) {
    const std::filesystem::path matrix = PoseMatrixPathFor(args.clouds[i]);
    if (std::filesystem::is_regular_file(matrix)) poses[i] = ReadPoseMatrix(matrix);
  }
  return poses;
}

// Adds a bag's frames: each in --world-frame by the bag's tf, or, without --world-frame, as it
// is (a bag without transforms holds clouds in one world frame; one with transforms needs
// --world-frame).
template <typename Add>
void AddBag(const MapArgs& args, const std::string& path, Add& add) {
  RequireWorldFrameForPosedBag(path, args.bag);
  const BagCounts counts = ForEachBagFrame(path, args.bag, [&](BagFrame& frame) {
    const std::string name = path + " #" + std::to_string(frame.index);
    add(frame.cloud_S, frame.X_WS.value_or(Pose()), name, name);
  });
  if (!args.quiet) {
    std::fprintf(stderr, "map: %s: %s\n", path.c_str(),
                 DescribeBagCounts(args.bag, counts).c_str());
  }
}

// At most kHtmlViewMaxPoints points of all the frames in W, for the views: every s-th valid
// point of each frame.
void AppendViewPoints(const PointCloud& cloud_W, std::size_t stride, PointCloud* view) {
  std::size_t seen = 0;
  for (const Eigen::Vector3f& p : cloud_W.points) {
    if (!IsValidPoint(p)) continue;
    if (seen++ % stride == 0) view->points.push_back(p);
  }
}

void RunMap(const MapArgs& args) {
  std::string foot_text;
  const MapperOptions options = Options(args, &foot_text);
  const std::unique_ptr<Foot> foot = ParseFoot(foot_text);
  const std::vector<std::optional<Pose>> poses = FramePoses(args);
  Mapper mapper(*foot, options);
  const bool views = !args.view.empty() || !args.png.empty();
  // The views hold at most about kHtmlViewMaxPoints points of all the frames: a bag counts its
  // selected messages.
  std::size_t view_frames = 0;
  if (views) {
    for (const std::string& path : args.clouds) {
      view_frames += IsBagPath(path) ? CountBagFrames(path, args.bag) : 1;
    }
  }
  PointCloud view_cloud;
  nlohmann::json updates = nlohmann::json::array();
  double seconds = 0.0;
  // `label` names the frame on stderr: "2/5 path" for a file, "path #3" for a bag's message.
  auto add = [&](const PointCloud& cloud, const Pose& X_WS, const std::string& name,
                 const std::string& label) {
    const MapUpdate u = mapper.Add(cloud, X_WS);
    const double frame_s = u.transform_s + u.pipeline_timings.total_s + u.fusion_s;
    seconds += frame_s;
    if (views) {
      const std::size_t stride =
          std::max<std::size_t>(1, view_frames * CountValidPoints(cloud) / kHtmlViewMaxPoints + 1);
      AppendViewPoints(TransformCloud(cloud, X_WS), stride, &view_cloud);
    }
    nlohmann::json update = MapUpdateToJson(u);
    update["cloud"] = name;
    updates.push_back(update);
    if (!args.quiet) {
      std::fprintf(stderr,
                   "map: %s: %zu footholds: %zu added, %zu merged, %zu replaced, %zu "
                   "outranked; %zu changed, %zu evicted; map %zu; %.1f ms (fusion %.2f)\n",
                   label.c_str(), u.footholds, u.added, u.merged, u.replaced, u.outranked,
                   u.changed, u.evicted, u.map_size, 1e3 * frame_s, 1e3 * u.fusion_s);
    }
    if (u.pose_suspect) std::fprintf(stderr, "map: warning: %s\n", u.warning.c_str());
  };
  for (std::size_t i = 0; i < args.clouds.size(); ++i) {
    if (IsBagPath(args.clouds[i])) {
      AddBag(args, args.clouds[i], add);
      continue;
    }
    CloudInput input = args.cloud;
    input.path = args.clouds[i];
    PointCloud cloud = ReadCloudInput(input);
    Pose X_WS;
    if (poses[i].has_value()) {
      X_WS = *poses[i];
    } else if (!cloud.has_viewpoint ||
               (cloud.sensor_origin.isZero() &&
                cloud.sensor_orientation.angularDistance(Eigen::Quaterniond::Identity()) == 0.0)) {
      throw ParseError(args.clouds[i] +
                       ": no pose for this frame: give --poses TRAJ.txt, put a 4x4 pose matrix "
                       "file " +
                       PoseMatrixPathFor(args.clouds[i]).string() +
                       " beside it, or a VIEWPOINT (not the identity) in it");
    }
    add(cloud, X_WS, args.clouds[i],
        std::to_string(i + 1) + "/" + std::to_string(args.clouds.size()) + " " + args.clouds[i]);
  }
  if (mapper.frames() == 0)
    throw ParseError("no frame to map: every message of the bags was skipped");
  const PatchMap& map = mapper.map();
  nlohmann::json file = MapperMapFileJson(mapper);
  file["updates"] = updates;
  if (args.out.empty()) {
    std::cout << MapFileText(file);
  } else {
    WriteMapFile(args.out, file);
  }
  if (!args.view.empty()) WriteHtmlView(args.view, view_cloud, file);
  if (!args.png.empty())
    WritePngView(args.png, view_cloud, file, args.png_size[0], args.png_size[1]);
  if (!args.quiet) {
    std::fprintf(stderr, "map: %zu frames, %zu footholds; %.1f ms a frame; %s\n", mapper.frames(),
                 map.patches().size(), 1e3 * seconds / static_cast<double>(mapper.frames()),
                 mapper.up().explanation.c_str());
  }
  if (map.patches().empty()) SetExitCode(kNoFoothold);
}

}  // namespace

void RegisterMap(CLI::App& app) {
  auto args = std::make_shared<MapArgs>();
  CLI::App* cmd = app.add_subcommand(
      "map",
      "One world patch map from a sequence of clouds with their sensor poses (docs/mapping.md): "
      "each frame's footholds fused into the map, a surface seen again kept once, what a frame "
      "shows changed replaced, and only the region around the latest sensor pose kept");
  AddCloudInputs(cmd, &args->clouds, &args->cloud);
  AddBagOptions(
      cmd, &args->bag,
      "For a bag: the world frame (e.g. odom, map): each cloud's pose in it at its "
      "stamp from the bag's /tf and /tf_static, up its +z; a message without that pose "
      "is skipped. A bag without transforms may leave it out: its clouds are then taken as "
      "already in one world frame");
  cmd->add_option("--foot", args->foot, "The foot: rect:LxW or sphere:R (m)");
  cmd->add_option("--poses", args->poses,
                  "TUM RGB-D trajectory (timestamp tx ty tz qx qy qz qw: the sensor in the "
                  "world); default: a 4x4 pose matrix file beside each frame "
                  "(frame-N.pose.txt), else the cloud's VIEWPOINT");
  cmd->add_option("--match", args->match,
                  "How trajectory poses go to frames: auto (the default: by time when every file "
                  "name is a timestamp, else by order), order, time")
      ->check(CLI::IsMember({"auto", "order", "time"}));
  cmd->add_option("--max-gap", args->max_gap,
                  "Matched by time, the largest gap (s) between a frame and its pose (default "
                  "0.02, as TUM's associate.py)")
      ->check(CLI::NonNegativeNumber);
  AddVector3Option(cmd, "--up", &args->up,
                   "Up in the world frame; default: found on the first frame and carried into "
                   "the world by its pose");
  cmd->add_option("--region", args->region,
                  "Keep the footholds within this ground distance (m) of the latest sensor "
                  "position (default 5; inf keeps all)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            double value = 0.0;
            return CLI::detail::lexical_cast(text, value) && value > 0.0
                       ? std::string()
                       : "must be a length > 0 (m) or inf, not " + text;
          },
          "POSITIVE OR INF"));
  args->seed_count_option =
      cmd->add_option("--seeds", args->seed_count, "Seeds a frame (default 300)");
  cmd->add_option("--config", args->config,
                  "YAML config with any pipeline option (config/default.yaml); flags override it");
  cmd->add_option("--out", args->out, "Map file to write (default: stdout)");
  cmd->add_option("--view", args->view, "Also write an HTML view of the map over every frame");
  cmd->add_option("--png", args->png, "Also write a PNG picture of the map over every frame");
  AddPngSizeOption(cmd, &args->png_size);
  args->threads_option =
      cmd->add_option("--threads", args->threads,
                      "Worker threads (default 0: all cores); the output does not depend on it")
          ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", args->quiet, "One line a frame on stderr is left out");
  cmd->callback([args] { RunMap(*args); });
}

}  // namespace foothold::cli
