#include "foothold/pipeline/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <mutex>
#include <string>
#include <utility>

#include "common/parallel_for.h"
#include "foothold/common/error.h"
#include "foothold/contact/contact_json.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/fitting/seeds.h"
#include "foothold/io/fit_json.h"
#include "foothold/io/patch_json.h"

namespace foothold {
namespace {

using Clock = std::chrono::steady_clock;

// Wall-clock and processor time of a stage.
class StageClock {
 public:
  StageClock() : wall_(Clock::now()), cpu_(std::clock()) {}
  // Sets *wall_s and *cpu_s to the time since construction (or the last Stop), and restarts.
  void Stop(double* wall_s, double* cpu_s) {
    const Clock::time_point wall = Clock::now();
    const std::clock_t cpu = std::clock();
    *wall_s = std::chrono::duration<double>(wall - wall_).count();
    *cpu_s = static_cast<double>(cpu - cpu_) / CLOCKS_PER_SEC;
    wall_ = wall;
    cpu_ = cpu;
  }

 private:
  Clock::time_point wall_;
  std::clock_t cpu_;
};

// Serializes progress reports from the worker threads.
class ProgressReporter {
 public:
  ProgressReporter(const PipelineProgress& progress, std::string_view stage, std::size_t total)
      : progress_(progress), stage_(stage), total_(total) {}
  void Step() {
    if (!progress_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    progress_(stage_, ++done_, total_);
  }

 private:
  const PipelineProgress& progress_;
  std::string_view stage_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::mutex mutex_;
};

// Spread seeds over at most `candidates` valid points taken at a regular stride.
std::vector<Eigen::Vector3d> SpreadSeedPoints(const PointCloud& cloud, std::size_t valid,
                                              const PipelineOptions& options) {
  const std::size_t stride =
      std::max<std::size_t>(1, (valid + options.spread_candidates - 1) / options.spread_candidates);
  PointCloud subset;
  subset.points.reserve(valid / stride + 1);
  std::size_t k = 0;
  for (const Eigen::Vector3f& p : cloud.points) {
    if (!IsValidPoint(p)) continue;
    if (k++ % stride == 0) subset.points.push_back(p);
  }
  subset.width = static_cast<std::uint32_t>(subset.points.size());
  subset.height = 1;
  std::vector<Eigen::Vector3d> seeds_W;
  for (const std::size_t i : SpreadSeeds(subset, options.seed_count, options.random_seed)) {
    seeds_W.push_back(subset.points[i].cast<double>());
  }
  return seeds_W;
}

std::vector<Eigen::Vector3d> PickSeeds(const PointCloud& cloud, const NeighborhoodIndex& index,
                                       const PipelineOptions& options) {
  std::vector<Eigen::Vector3d> seeds_W;
  if (index.valid_count() == 0) return seeds_W;
  if (!options.seed_points_W.empty()) {
    for (const SnappedPoint& s : SnapToCloud(cloud, options.seed_points_W)) {
      seeds_W.push_back(cloud.points[s.index].cast<double>());
    }
    return seeds_W;
  }
  if (options.seed_count == 0) return seeds_W;
  if (options.seed_method == SeedMethod::kSpread) {
    return SpreadSeedPoints(cloud, index.valid_count(), options);
  }
  SalientSeedOptions salient;
  salient.normal_radius_m = options.salient_normal_radius_m;
  salient.gravity = -options.up_W;
  salient.max_seeds = options.seed_count;
  salient.max_candidates = std::max<std::size_t>(salient.max_candidates, 50 * options.seed_count);
  salient.random_seed = options.random_seed;
  for (const std::size_t i : SalientSeeds(cloud, index, salient)) {
    seeds_W.push_back(cloud.points[i].cast<double>());
  }
  return seeds_W;
}

// Stage 4 for one seed: slope, contact, positive residual and score.
void AnalyzeSeed(const PointCloud& cloud, const NeighborhoodIndex& index, const Foot& foot,
                 const PipelineOptions& options, const Eigen::Vector3d& up_W, double reach_ball_m,
                 SeedResult* out) {
  const PatchFit& fit = out->fit.fit;
  if (!fit.patch.has_value()) {
    out->outcome = SeedOutcome::kNoPatch;
    return;
  }
  if (!fit.accepted()) {
    out->outcome = SeedOutcome::kRejected;
    return;
  }
  const Patch& patch = *fit.patch;
  const Eigen::Vector3d normal_W = patch.pose().R() * Eigen::Vector3d::UnitZ();
  out->slope_rad = std::acos(std::clamp(normal_W.dot(up_W), -1.0, 1.0));
  if (out->slope_rad > options.max_slope_deg * M_PI / 180.0) {
    out->outcome = SeedOutcome::kTooSteep;
    return;
  }
  ContactQuery query;
  query.heading_W = options.heading_W;
  query.contact_tolerance_m = options.contact_tolerance_m;
  query.residual_threshold_m = options.residual_threshold_m;
  ContactAnalysis analysis = AnalyzeContact(patch, foot, query);
  if (!analysis.contact.has_value()) {
    out->outcome = SeedOutcome::kNoContact;
    out->contact = std::move(analysis);
    return;
  }
  Contact& contact = *analysis.contact;
  // The positive residual against the cloud points near the sole (pipeline_options.h).
  std::vector<std::size_t> near;
  index.Radius(contact.X_WS.t(), reach_ball_m, &near);
  contact.residual =
      ComputePositiveResidual(foot, contact.X_WS, cloud.points, near, options.residual_threshold_m);
  out->score = ScoreFoothold(contact.residual->rms_m, contact.stable, contact.support.margin_m,
                             out->slope_rad, options.max_slope_deg * M_PI / 180.0,
                             fit.rms_distance_m, options.fit.max_residual_m, options.score);
  out->outcome = SeedOutcome::kFoothold;
  out->contact = std::move(analysis);
}

nlohmann::json ScoreTermsToJson(const FootholdScore& s) {
  return {{"positive_residual", s.positive_residual},
          {"stability", s.stability},
          {"slope", s.slope},
          {"fit", s.fit}};
}

// The map entry of a foothold (map_file.h).
MapPatch MakeMapPatch(const SeedResult& seed) {
  MapPatch p{PatchRecordFromJson(SeedFitToJson(seed.fit))};
  const nlohmann::json contact = ContactToJson(*seed.contact);
  nlohmann::json& extra = p.record.extra;
  extra["contained"] = contact["contained"];
  extra["yaw_intervals"] = contact["yaw_intervals"];
  extra["contact"] = contact["contact"];
  extra["slope"] = seed.slope_rad;
  extra["score_terms"] = ScoreTermsToJson(*seed.score);
  const Pose& X_WS = seed.contact->contact->X_WS;
  p.p_W = X_WS.t();
  p.heading_W = X_WS.R().col(0);
  p.score = seed.score->score;
  return p;
}

}  // namespace

std::string_view ToString(SeedOutcome outcome) {
  switch (outcome) {
    case SeedOutcome::kFoothold:
      return "foothold";
    case SeedOutcome::kNoPatch:
      return "no_patch";
    case SeedOutcome::kRejected:
      return "rejected";
    case SeedOutcome::kTooSteep:
      return "too_steep";
    case SeedOutcome::kNoContact:
      return "no_contact";
  }
  return "unknown";
}

PipelineResult RunPipeline(const PointCloud& cloud, const Foot& foot,
                           const PipelineOptions& options, const PipelineProgress& progress) {
  options.Validate();
  StageClock total;
  const double radius_m = options.radius_m > 0.0
                              ? options.radius_m
                              : NeighborhoodRadiusForFootprint(foot.FootprintRadius());
  const Eigen::Vector3d up_W = options.up_W.normalized();
  PipelineResult result{PatchMap(up_W, options.cell_size_m > 0.0 ? options.cell_size_m : radius_m),
                        {},
                        radius_m,
                        options.viewpoint_W.value_or(cloud.sensor_origin),
                        {}};

  StageClock stage;
  const NeighborhoodIndex index(cloud);
  stage.Stop(&result.timings.index_s, &result.cpu_timings.index_s);

  const std::vector<Eigen::Vector3d> seeds_W = PickSeeds(cloud, index, options);
  stage.Stop(&result.timings.seeds_s, &result.cpu_timings.seeds_s);

  // Stage 3: the whole FitPatch sees each neighborhood subsampled to fit.max_points points
  // (SeedFitOptions::neighborhood_max_points), not only the surface fit: the exact residual and
  // the coverage are linear in the points and dominate the cost of a dense neighborhood.
  SeedFitOptions fit_options;
  fit_options.radius_m = radius_m;
  fit_options.fit = options.fit;
  fit_options.fit.viewpoint_W = result.viewpoint_W;
  fit_options.neighborhood_max_points = options.fit.max_points;
  result.seeds.resize(seeds_W.size());
  {
    ProgressReporter report(progress, "fit", seeds_W.size());
    internal::ParallelFor(seeds_W.size(), options.threads, [&](std::size_t s) {
      result.seeds[s].fit = FitAtSeed(cloud, index, seeds_W[s], fit_options);
      report.Step();
    });
  }
  stage.Stop(&result.timings.fit_s, &result.cpu_timings.fit_s);

  const double reach_ball_m = std::hypot(foot.FootprintRadius(), options.residual_reach_m);
  {
    ProgressReporter report(progress, "contact", seeds_W.size());
    internal::ParallelFor(seeds_W.size(), options.threads, [&](std::size_t s) {
      AnalyzeSeed(cloud, index, foot, options, up_W, reach_ball_m, &result.seeds[s]);
      report.Step();
    });
  }
  stage.Stop(&result.timings.contact_s, &result.cpu_timings.contact_s);

  std::vector<std::size_t> seed_of_map_patch;  // the seed of each map entry
  for (std::size_t s = 0; s < result.seeds.size(); ++s) {
    if (result.seeds[s].outcome != SeedOutcome::kFoothold) continue;
    MapPatch patch = MakeMapPatch(result.seeds[s]);
    const std::optional<std::size_t> held = result.map.Find(patch.p_W);
    if (!result.map.Insert(std::move(patch))) continue;
    if (held.has_value()) {
      // It took the cell of an earlier foothold, at the same index.
      result.seeds[seed_of_map_patch[*held]].map_index.reset();
      seed_of_map_patch[*held] = s;
      result.seeds[s].map_index = *held;
    } else {
      result.seeds[s].map_index = seed_of_map_patch.size();
      seed_of_map_patch.push_back(s);
    }
  }
  stage.Stop(&result.timings.map_s, &result.cpu_timings.map_s);
  total.Stop(&result.timings.total_s, &result.cpu_timings.total_s);
  return result;
}

}  // namespace foothold
