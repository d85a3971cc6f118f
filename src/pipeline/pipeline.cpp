#include "foothold/pipeline/pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>
#include <utility>

#include "common/parallel_for.h"
#include "common/stage_clock.h"
#include "foothold/common/error.h"
#include "foothold/fitting/fit_summary.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/fitting/seeds.h"
#include "foothold/pipeline/foothold_finder.h"

namespace foothold {
namespace {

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
  return SeedPoints(subset, SpreadSeeds(subset, options.seed_count, options.random_seed));
}

std::vector<Eigen::Vector3d> PickSeeds(const PointCloud& cloud, const NeighborhoodIndex& index,
                                       const PipelineOptions& options, const Eigen::Vector3d& up_W,
                                       const Eigen::Vector3d& viewpoint_W, double radius_m) {
  std::vector<Eigen::Vector3d> seeds_W;
  if (index.valid_count() == 0) return seeds_W;
  if (!options.seed_points_W.empty()) return SnappedSeedPoints(cloud, options.seed_points_W);
  const bool dense = options.seed_method == SeedMethod::kDense;
  if (options.seed_count == 0 && !dense) return seeds_W;
  switch (options.seed_method) {
    case SeedMethod::kGround:
    case SeedMethod::kDense: {
      GroundSeedOptions ground;
      ground.cell_size_m = radius_m;
      ground.dense_spacing_m = 0.9 * radius_m;
      ground.up_W = up_W;
      ground.max_slope_deg = options.max_slope_deg;
      ground.min_points = static_cast<std::size_t>(options.fit.min_points);
      ground.viewpoint_W = viewpoint_W;
      ground.count = dense ? 0 : options.seed_count;
      ground.random_seed = options.random_seed;
      return GroundSeeds(cloud, ground);
    }
    case SeedMethod::kSpread:
      return SpreadSeedPoints(cloud, index.valid_count(), options);
    case SeedMethod::kSalient:
      break;
  }
  SalientSeedOptions salient;
  salient.normal_radius_m = options.salient_normal_radius_m;
  salient.gravity = -up_W;
  salient.max_seeds = options.seed_count;
  salient.random_seed = options.random_seed;
  return SalientCellSeeds(cloud, salient, viewpoint_W);
}

// The map entry of a foothold.
MapPatch MakeMapPatch(const SeedResult& seed) {
  const Pose& X_WS = seed.contact->contact->X_WS;
  MapPatch p{*seed.fit.fit.patch, X_WS.t(), X_WS.R().col(0), seed.score->score};
  p.fit = SummarizeFit(seed.fit);
  p.contact = *seed.contact;
  p.slope_rad = seed.slope_rad;
  p.noise_sigma_m = seed.noise_sigma_m;
  p.footprint = seed.footprint;
  p.score_terms = *seed.score;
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
  internal::StageClock total;
  // Stages 1 (up and index) in the finder's constructor, which validates the options.
  const FootholdFinder finder(cloud, foot, options);
  PipelineResult result = RunPipeline(finder, progress);
  total.Stop(&result.timings.total_s, &result.cpu_timings.total_s);
  return result;
}

PipelineResult RunPipeline(const FootholdFinder& finder, const PipelineProgress& progress) {
  internal::StageClock total;
  const PointCloud& cloud = finder.cloud();
  const PipelineOptions& options = finder.options();
  PipelineResult result{PatchMap(finder.up().up_W, options.cell_size_m > 0.0 ? options.cell_size_m
                                                                             : finder.radius_m()),
                        {},
                        finder.radius_m(),
                        finder.up(),
                        finder.viewpoint_W(),
                        {}};
  result.timings.up_s = finder.up_s();
  result.cpu_timings.up_s = finder.up_cpu_s();
  result.timings.index_s = finder.index_s();
  result.cpu_timings.index_s = finder.index_cpu_s();
  internal::StageClock stage;
  const std::vector<Eigen::Vector3d> seeds_W = PickSeeds(
      cloud, finder.index(), options, finder.up().up_W, finder.viewpoint_W(), finder.radius_m());
  stage.Stop(&result.timings.seeds_s, &result.cpu_timings.seeds_s);

  result.seeds.resize(seeds_W.size());
  {
    ProgressReporter report(progress, "fit", seeds_W.size());
    internal::ParallelFor(seeds_W.size(), options.threads, [&](std::size_t s) {
      result.seeds[s] = finder.Fit(seeds_W[s]);
      report.Step();
    });
  }
  stage.Stop(&result.timings.fit_s, &result.cpu_timings.fit_s);
  {
    ProgressReporter report(progress, "contact", seeds_W.size());
    internal::ParallelFor(seeds_W.size(), options.threads, [&](std::size_t s) {
      finder.Analyze(&result.seeds[s], options.heading_W);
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
  // The finder's preparation (stage 1) counts in the total.
  total.Stop(&result.timings.total_s, &result.cpu_timings.total_s);
  result.timings.total_s += finder.up_s() + finder.index_s();
  result.cpu_timings.total_s += finder.up_cpu_s() + finder.index_cpu_s();
  return result;
}

}  // namespace foothold
