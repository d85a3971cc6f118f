// foothold evaluate MAP.json --truth TRUTH.json [--json OUT.json] [--max-slope DEG]
// The stable footholds of a map of the simulated scene judged against its truth
// (scene/truth_evaluation.h): whether each is truly safe, the precision, and the coverage of the
// seen up-facing ground; a short table on stdout, all of it as JSON with --json. A walk's truth
// (foothold scene --walk) judges a map of the walk (foothold map): the coverage is that of the
// ground any frame saw (scene/walk.h), with each frame's own coverage.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cloud_input.h"
#include "commands.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/scene/scene_json.h"
#include "foothold/scene/truth_evaluation.h"
#include "foothold/scene/walk.h"

namespace foothold::cli {
namespace {

struct EvaluateArgs {
  std::string map;
  std::string truth;
  std::string json;
  double max_slope = 35.0;
  double coverage_distance = 0.10;
};

// The sole claims of a map file: each foothold's contact pose and stable flag.
std::vector<SoleClaim> Claims(const MapFile& file, const std::string& path) {
  const std::unique_ptr<Foot> foot = ParseFoot(file.foot);
  if (foot->Kind() != "rect") {
    throw std::invalid_argument(path + ": foot = " + file.foot +
                                ": evaluate judges rectangular soles only (rect:LxW)");
  }
  // The sole's half length and half width: the extents of its own outline (its corners).
  Eigen::Vector2d half_size_S = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& c : foot->FootprintOutline()) {
    half_size_S = half_size_S.cwiseMax(c.cwiseAbs());
  }
  std::vector<SoleClaim> claims;
  for (std::size_t i = 0; i < file.map.patches().size(); ++i) {
    const std::optional<ContactAnalysis>& analysis = file.map.patches()[i].contact;
    if (!analysis || !analysis->contact) {
      throw std::invalid_argument(path + ": patches[" + std::to_string(i) +
                                  "].contact: must be a contact object with pose and stable");
    }
    const Contact& contact = *analysis->contact;
    claims.push_back({contact.X_WS, half_size_S, contact.stable});
  }
  return claims;
}

// Whether the truth file is a walk's (it has "frames"); a file that does not parse is left to
// the readers, whose messages name it.
bool IsWalkTruth(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() && j.contains("frames");
}

void RunEvaluate(const EvaluateArgs& args) {
  const MapFile file = ReadMapFile(args.map);
  const std::vector<SoleClaim> claims = Claims(file, args.map);
  TruthEvaluationOptions options;
  options.max_slope_deg = args.max_slope;
  options.coverage_distance_m = args.coverage_distance;
  TruthEvaluation e;
  nlohmann::json frame_coverage = nullptr;
  if (IsWalkTruth(args.truth)) {
    const WalkTruth truth = ReadWalkTruth(args.truth);
    const WalkEvaluation w = EvaluateWalk(truth, SimulateWalk(truth), claims, options);
    e.footholds = w.footholds;
    e.stable = w.stable;
    e.stable_safe = w.stable_safe;
    e.precision = w.precision;
    e.seen_ground_m2 = w.seen_ground_m2;
    e.covered_ground_m2 = w.covered_ground_m2;
    e.coverage = w.coverage;
    frame_coverage = w.frame_coverage;
  } else {
    const ScanTruth truth = ReadScanTruth(args.truth);
    const SimulatedScan scan = SimulateScan(truth.terrain, truth.camera, truth.seed);
    e = EvaluateFootholds(truth.terrain, truth.camera, scan, claims, options);
  }
  nlohmann::json out = {{"map", args.map},
                        {"truth", args.truth},
                        {"footholds", claims.size()},
                        {"stable", e.stable},
                        {"stable_safe", e.stable_safe},
                        {"precision", e.precision},
                        {"seen_ground_m2", e.seen_ground_m2},
                        {"covered_ground_m2", e.covered_ground_m2},
                        {"coverage", e.coverage},
                        {"seen_ground_pixels", e.seen_ground_pixels},
                        {"covered_ground_pixels", e.covered_ground_pixels},
                        {"options",
                         {{"max_penetration", options.max_penetration_m},
                          {"support_tolerance", options.support_tolerance_m},
                          {"max_slope_deg", options.max_slope_deg},
                          {"coverage_distance", options.coverage_distance_m}}},
                        {"patches", nlohmann::json::array()}};
  if (!frame_coverage.is_null()) out["frame_coverage"] = frame_coverage;
  std::size_t verdicts[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < e.footholds.size(); ++i) {
    const FootholdTruth& t = e.footholds[i];
    if (claims[i].stable) ++verdicts[static_cast<int>(t.verdict)];
    out["patches"].push_back({{"index", i},
                              {"stable", claims[i].stable},
                              {"verdict", ToString(t.verdict)},
                              {"max_penetration", t.max_penetration_m},
                              {"support_share", t.support_share},
                              {"centre_supported", t.centre_supported},
                              {"true_slope", t.true_slope_rad}});
  }
  if (!args.json.empty()) WriteTextFile(args.json, out.dump(2) + "\n");
  std::printf(
      "evaluate: %zu footholds, %zu stable: %zu safe, %zu penetrate, %zu unsupported, "
      "%zu too steep\n",
      claims.size(), e.stable, verdicts[0], verdicts[1], verdicts[2], verdicts[3]);
  std::printf("  precision (truly safe / stable)   %.3f\n", e.precision);
  std::printf(
      "  coverage of the seen ground       %.3f (%.2f of %.2f m^2 within %.2f m of a safe "
      "stable sole",
      e.coverage, e.covered_ground_m2, e.seen_ground_m2, options.coverage_distance_m);
  // A walk's seen ground is a union over frames, counted in ground squares, not pixels.
  if (frame_coverage.is_null()) {
    std::printf("; %.3f of its pixels",
                e.seen_ground_pixels == 0
                    ? 0.0
                    : static_cast<double>(e.covered_ground_pixels) / e.seen_ground_pixels);
  }
  std::printf(")\n");
  if (!frame_coverage.is_null()) {
    std::printf("  (a walk: the ground any of its %zu frames saw; each frame's own ground:",
                frame_coverage.size());
    for (const nlohmann::json& c : frame_coverage) {
      std::printf(" %.2f", c.is_number() ? c.get<double>() : 0.0);
    }
    std::printf(")\n");
  }
}

}  // namespace

void RegisterEvaluate(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Judge a map of the simulated scene against its truth (foothold scene --truth): whether "
      "each stable foothold is truly safe (no terrain poking into the sole, its centre over "
      "true support, a true slope within the limit), the precision, and the share of the seen "
      "up-facing ground within --coverage-distance of a truly safe stable foothold");
  cmd->add_option("map", args->map, "The map file (foothold run --out)")->required();
  cmd->add_option("--truth", args->truth, "The scene's truth (foothold scene --truth)")->required();
  cmd->add_option("--json", args->json, "Write the whole evaluation as JSON to this file");
  cmd->add_option("--max-slope", args->max_slope,
                  "Steepest true ground a foot may stand on, and that counts as ground (deg)")
      ->check(CLI::Range(0.001, 90.0))
      ->capture_default_str();
  cmd->add_option("--coverage-distance", args->coverage_distance,
                  "Seen ground this close to a safe stable sole is covered (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->callback([args] { RunEvaluate(*args); });
}

}  // namespace foothold::cli
