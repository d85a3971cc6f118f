// foothold plan (MAP.json | CLOUD) --start X,Y,YAW [--start-z Z] --goal X,Y[,YAW] [--goal-z Z]
//               [--robot ROBOT.yaml] [--foot rect:LxW|sphere:R] [--out PLAN.json]
//               [--view PLAN.html] [--png PLAN.png] ...
// Footsteps from the start to the goal (plan/footstep_planner.h): over a ready map (a map file of
// `foothold run`), or over a cloud fitted on demand where the planner wants to step. Exit 1 with
// the reason when there is no plan (the plan file then holds the path to the closest stance).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cloud_input.h"
#include "commands.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/config.h"
#include "foothold/pipeline/foothold_finder.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/plan/footstep_planner.h"
#include "foothold/plan/plan_json.h"
#include "foothold/plan/robot_model.h"
#include "foothold/view/html_view.h"
#include "foothold/view/png_view.h"

namespace foothold::cli {
namespace {

struct PlanArgs {
  CloudInput input;  ///< the map file or the cloud, with the depth-image options
  std::vector<double> start;
  std::optional<double> start_z;
  std::vector<double> goal;
  double goal_z = 0.0;
  std::string robot;
  std::string foot;
  std::string config;
  std::string up;
  double goal_tolerance = 0.0;
  double weight = 0.0;
  std::size_t max_expansions = 0;
  std::string out;
  std::string view;
  std::string png;
  std::vector<int> png_size = {1280, 960};
  bool quiet = false;
  CLI::Option* goal_tolerance_option = nullptr;
  CLI::Option* weight_option = nullptr;
  CLI::Option* max_expansions_option = nullptr;
};

bool IsMapFile(const std::string& path) {
  return std::filesystem::path(path).extension() == ".json";
}

PlannerOptions Options(const PlanArgs& args) {
  PlannerOptions o;
  if (args.goal_tolerance_option->count() > 0) o.goal_tolerance_m = args.goal_tolerance;
  if (args.weight_option->count() > 0) o.heuristic_weight = args.weight;
  if (args.max_expansions_option->count() > 0) o.max_expansions = args.max_expansions;
  o.Validate();
  return o;
}

void Report(const PlanResult& result, const PlanArgs& args) {
  if (args.quiet) return;
  const PlanStats& s = result.stats;
  std::fprintf(stderr,
               "plan: %s: %zu steps after the start stance, cost %.3f; %zu expansions, %zu steps "
               "tried, %.1f ms (%.1f ms finding footholds)\n",
               std::string(ToString(result.status)).c_str(),
               result.steps.size() >= 2 ? result.steps.size() - 2 : 0, result.cost, s.expansions,
               s.steps_tried, 1e3 * s.time_s, 1e3 * s.source_s);
  if (result.status != PlanStatus::kFound) {
    std::fprintf(stderr, "plan: no plan: %s\n", result.reason.c_str());
    std::fprintf(stderr, "plan: closest stance: (%.3f, %.3f, %.3f), %.3f m from the goal\n",
                 result.closest_W.x(), result.closest_W.y(), result.closest_W.z(),
                 result.closest_distance_m);
  }
}

bool RunPlan(const PlanArgs& args) {
  RobotModel robot = args.robot.empty() ? RobotModel{} : ReadRobotModel(args.robot);
  PlanRequest request;
  request.start_W = Eigen::Vector3d(args.start[0], args.start[1], args.start_z.value_or(0.0));
  request.start_yaw_rad = args.start[2];
  request.start_height_given = args.start_z.has_value();
  request.goal_W = Eigen::Vector3d(args.goal[0], args.goal[1], args.goal_z);
  if (args.goal.size() == 3) request.goal_yaw_rad = args.goal[2];
  const PlannerOptions options = Options(args);

  PlanResult result;
  nlohmann::json plan;
  PointCloud cloud;  // empty over a map
  nlohmann::json map_patches = nlohmann::json::array();
  if (IsMapFile(args.input.path)) {
    const MapFile file = ReadMapFile(args.input.path);
    map_patches = file.map.ToJson()["patches"];
    if (!args.foot.empty()) {
      robot.foot = args.foot;
    } else if (args.robot.empty() && !file.foot.empty()) {
      robot.foot = file.foot;
    }
    robot.Validate();
    const std::unique_ptr<Foot> foot = ParseFoot(robot.foot);
    if (!file.foot.empty() && ParseFoot(file.foot)->Description() != foot->Description()) {
      throw std::invalid_argument("the map " + args.input.path + " was made for the foot " +
                                  file.foot + ", not " + foot->Description() +
                                  ": plan with that foot or run the map again");
    }
    const std::unique_ptr<FootholdSource> source = MakeMapFootholdSource(file.map, *foot);
    result = PlanFootsteps(*source, robot, request, options);
    plan = PlanToJson(result, *source, request);
  } else {
    if (!args.foot.empty()) robot.foot = args.foot;
    robot.Validate();
    PipelineConfig config;
    if (!args.config.empty()) config = ReadPipelineConfig(args.config);
    if (!args.up.empty() && args.up != "auto") config.options.up_W = ParseVector3(args.up, "--up");
    cloud = ReadCloudInput(args.input);
    const std::unique_ptr<Foot> foot = ParseFoot(robot.foot);
    const FootholdFinder finder(cloud, *foot, config.options);
    if (!args.quiet) {
      std::fprintf(stderr, "plan: %s\n", finder.up().explanation.c_str());
    }
    const std::unique_ptr<FootholdSource> source = MakeCloudFootholdSource(finder);
    result = PlanFootsteps(*source, robot, request, options);
    plan = PlanToJson(result, *source, request);
  }
  Report(result, args);
  if (!args.view.empty() || !args.png.empty()) {
    const nlohmann::json view = PlanViewJson(plan, map_patches);
    if (!args.view.empty()) WriteHtmlView(args.view, cloud, view);
    if (!args.png.empty()) WritePngView(args.png, cloud, view, args.png_size[0], args.png_size[1]);
  }
  const std::string text = plan.dump(2) + "\n";
  if (args.out.empty()) {
    std::cout << text;
  } else {
    WriteTextFile(args.out, text);
  }
  return result.status == PlanStatus::kFound;
}

}  // namespace

void RegisterPlan(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Footsteps from a start stance to a goal (docs/planner.md): over a map file of `foothold "
      "run` (MAP.json), or over a cloud, fitting patches where the planner wants to step. The "
      "plan is JSON; exit code 1 when there is none (the reason is printed)");
  AddCloudInput(cmd, &args->input);
  cmd->add_option("--start", args->start,
                  "The robot's start: the midpoint of its feet x,y (m, the cloud/map frame) and "
                  "its heading yaw (rad, about up from the ground frame's first axis; for a z-up "
                  "frame from +x toward +y)")
      ->delimiter(',')
      ->expected(3)
      ->required();
  cmd->add_option("--start-z", args->start_z,
                  "The start's z (m): the start footholds are then taken near its height (the "
                  "start is the point x,y,z; only its ground projection counts otherwise)");
  cmd->add_option("--goal", args->goal, "The goal x,y (m) and optionally its heading yaw (rad)")
      ->delimiter(',')
      ->expected(2, 3)
      ->required();
  cmd->add_option("--goal-z", args->goal_z,
                  "The goal's z (m, default 0): with --goal, a point of the cloud/map frame whose "
                  "ground projection is the goal (for a frame whose up is not z)");
  cmd->add_option("--robot", args->robot,
                  "Robot YAML (config/robot.yaml lists every key with the default robot)");
  cmd->add_option("--foot", args->foot,
                  "The foot, rect:LxW or sphere:R (m); overrides the robot's (default: the map's "
                  "foot, else the robot's)");
  cmd->add_option("--config", args->config,
                  "Pipeline YAML config for the on-demand fits of a cloud (config/default.yaml)");
  cmd->add_option("--up", args->up, "Up in a cloud's frame: x,y,z or auto (the default)");
  args->goal_tolerance_option =
      cmd->add_option("--goal-tolerance", args->goal_tolerance,
                      "How near the feet's midpoint must come to the goal (m; default 0.15)");
  args->weight_option =
      cmd->add_option("--weight", args->weight,
                      "The search's heuristic weight w >= 1: the plan costs at most w times the "
                      "cheapest (default 1.5)");
  args->max_expansions_option = cmd->add_option("--max-expansions", args->max_expansions,
                                                "The search's budget (default 20000)");
  cmd->add_option("--out", args->out, "Plan file to write (default: stdout)");
  cmd->add_option("--view", args->view,
                  "Also write a self-contained HTML view: the cloud (or the map's patches) with "
                  "the steps numbered, left soles blue, right soles orange");
  cmd->add_option("--png", args->png, "Also write a PNG picture of the same");
  AddPngSizeOption(cmd, &args->png_size);
  cmd->add_flag("--quiet", args->quiet, "No summary on stderr");
  cmd->callback([args] {
    if (!RunPlan(*args)) SetExitCode(kNoFoothold);
  });
}

}  // namespace foothold::cli
