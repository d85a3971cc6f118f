// foothold contact --patch FILE --foot rect:LxW|sphere:R [--yaw RAD] [--heading X,Y,Z]
//                  [--offset X,Y] [--cloud CLOUD] [--tolerance M] [--residual-threshold M]
// The contact analysis of one foot on every patch of a patch file, as JSON (contact_json.h).

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cloud_input.h"
#include "commands.h"
#include "foothold/common/error.h"
#include "foothold/contact/contact_analysis.h"
#include "foothold/contact/contact_json.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/io/cloud_io.h"
#include "foothold/io/patch_json.h"

namespace foothold::cli {

void RegisterContact(CLI::App& app);

namespace {

struct ContactArgs {
  std::string patch;
  std::string foot;
  std::optional<double> yaw;
  std::vector<double> heading;  ///< x, y, z (world)
  std::vector<double> offset;   ///< x, y (patch frame, m)
  std::string cloud;
  double tolerance = kDefaultContactTolerance_m;
  double residual_threshold = kDefaultPositiveResidualThreshold_m;
};

// Prints the analyses; returns whether any patch has a contact.
bool RunContact(const ContactArgs& args) {
  const std::unique_ptr<Foot> foot = ParseFoot(args.foot);
  const PatchFile file = ReadPatches(args.patch);
  ContactQuery query;
  query.yaw_rad = args.yaw;
  if (!args.heading.empty()) {
    query.heading_W = ToVector3(args.heading);
  }
  if (!args.offset.empty()) query.offset_L = Eigen::Vector2d(args.offset[0], args.offset[1]);
  query.contact_tolerance_m = args.tolerance;
  query.residual_threshold_m = args.residual_threshold;
  PointCloud cloud;
  if (!args.cloud.empty()) {
    cloud = ReadCloud(args.cloud);
    query.cloud_W = std::span<const Eigen::Vector3f>(cloud.points);
  }
  std::vector<ContactAnalysis> analyses;
  bool any = false;
  for (const PatchRecord& record : file.patches) {
    analyses.push_back(AnalyzeContact(record.patch, *foot, query));
    any = any || analyses.back().contact.has_value();
  }
  std::cout << ContactDocumentToJson(*foot, analyses).dump(2) << "\n";
  return any;
}

}  // namespace

void RegisterContact(CLI::App& app) {
  auto args = std::make_shared<ContactArgs>();
  CLI::App* cmd = app.add_subcommand(
      "contact",
      "Place a foot on each patch of a patch file: valid yaws, lift, contact points "
      "and type, pose, stability and (with a cloud) the positive residual, as JSON");
  cmd->add_option("--patch", args->patch, "Patch file (JSON)")->required();
  cmd->add_option("--foot", args->foot, "The foot: rect:LxW (sole length x width, m) or sphere:R")
      ->required();
  cmd->add_option("--yaw", args->yaw,
                  "Yaw of the foot about the patch normal (rad); default: the valid yaw nearest "
                  "the heading");
  AddVector3Option(cmd, "--heading", &args->heading,
                   "Preferred heading, a world direction x,y,z; default: the patch's x axis");
  cmd->add_option("--offset", args->offset,
                  "Sole centre in the patch's xy plane, x,y (m); default 0,0")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--cloud", args->cloud,
                  "Cloud (.pcd, .ply) in the patches' world frame, for the positive residual");
  cmd->add_option("--tolerance", args->tolerance, "Contact tolerance (m)")
      ->default_val(kDefaultContactTolerance_m);
  cmd->add_option("--residual-threshold", args->residual_threshold,
                  "Positive residual risk threshold (m), the paper's 3.17 mm by default")
      ->default_val(kDefaultPositiveResidualThreshold_m);
  // Exit status kNoFoothold (1) when no patch has a contact (the JSON is printed either way).
  cmd->callback([args] {
    if (!RunContact(*args)) SetExitCode(kNoFoothold);
  });
}

}  // namespace foothold::cli
