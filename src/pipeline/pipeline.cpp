#include "foothold/pipeline/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <limits>
#include <mutex>
#include <string>
#include <utility>

#include "common/parallel_for.h"
#include "foothold/common/error.h"
#include "foothold/fitting/fit_summary.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/fitting/seeds.h"
#include "geometry/hull_contains_origin.h"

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

// The spacing (m) of a triangulating sensor's quantization stripes on a surface of unit normal
// n_W seen along ray_W: about 2 sigma apart in depth, so 2 sigma / |n . d| apart along the
// surface (d the unit ray; |n . d| taken as at least 0.1, a grazing view). A lidar's rings
// spread the same way with range.
double StripeSpacing(double sigma_m, const Eigen::Vector3d& ray_W, const Eigen::Vector3d& n_W) {
  const double across = std::abs(ray_W.dot(n_W)) / std::max(ray_W.norm(), 1e-12);
  return 2.0 * sigma_m / std::max(across, 0.1);
}

// The fit options at a seed where the sensor's noise is sigma_m and its stripes stripe_m apart
// (docs/pipeline.md, "The sensor's noise"):
//  - the residual test: rms <= max(fit.max_residual_m, residual_sigmas sigma);
//  - the curvature that counts as zero: one that bends the patch by less than the noise over it
//    (k r^2 / 2 <= sigma) cannot be told from a plane, and quantization stripes would otherwise
//    curve far floor;
//  - the coverage cells: widened to the stripe spacing when it is wider than the default cells
//    (about 0.28 r: 50 cells over the bounding box of a disc of radius r), so that the gaps
//    between stripes are not holes.
SeedFitOptions AtSeed(const SeedFitOptions& base, const PipelineOptions& options, double sigma_m,
                      double stripe_m, double radius_m) {
  SeedFitOptions at = base;
  at.fit.max_residual_m = std::max(options.fit.max_residual_m, options.residual_sigmas * sigma_m);
  at.fit.curvature_tolerance =
      std::max(options.fit.curvature_tolerance, 2.0 * sigma_m / (radius_m * radius_m));
  if (options.fit.coverage.cell_size_m == 0.0 && stripe_m > 0.283 * radius_m) {
    at.fit.coverage.cell_size_m = stripe_m;
  }
  return at;
}

// The footprint's cells: a grid of about cell_m over the footprint's bounding box, a cell
// counted when its centre is in the footprint.
struct FootprintGrid {
  Eigen::Vector2d lo, size;
  int nx = 1, ny = 1;
  std::vector<std::uint8_t> inside;

  double cell_m;
  bool flat_sole;  // a rectangular sole: SoleHeight is 0 everywhere

  FootprintGrid(const Foot& foot, double cell) : cell_m(cell), flat_sole(foot.Kind() == "rect") {
    lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const Eigen::Vector2d& p : foot.FootprintOutline()) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    size = hi - lo;
    // At most 64 cells a side: a large sole gets larger cells, not a huge grid.
    nx = static_cast<int>(std::clamp(std::round(size.x() / cell_m), 1.0, 64.0));
    ny = static_cast<int>(std::clamp(std::round(size.y() / cell_m), 1.0, 64.0));
    inside.resize(static_cast<std::size_t>(nx * ny));
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) inside[Cell(i, j)] = foot.InFootprint(Centre(i, j));
    }
  }
  std::size_t Cell(int i, int j) const { return static_cast<std::size_t>(i * ny + j); }
  Eigen::Vector2d Centre(int i, int j) const {
    return {lo.x() + (i + 0.5) * size.x() / nx, lo.y() + (j + 0.5) * size.y() / ny};
  }
};

// The footprint at X_WS against the points cloud[i], i in `near` (FootprintCheck): a point within
// reach_m of the sole marks its cell seen, within support_m supported.
FootprintCheck CheckFootprint(const Foot& foot, const FootprintGrid& grid, const Pose& X_WS,
                              const PointCloud& cloud, const std::vector<std::size_t>& near,
                              double reach_m, double support_m, double bump_m) {
  FootprintCheck check;
  // 0: outside the footprint, 1: unseen, 2: seen, 3: supported.
  std::vector<std::uint8_t> state(grid.inside);
  // In float, the points' own precision, one row of R_SW at a time: most points of the reach
  // ball fall outside the footprint's box on x or y and need no third row.
  const Eigen::Matrix3f R_SW = X_WS.R().transpose().cast<float>();
  const Eigen::Vector3f t_W = X_WS.t().cast<float>();
  const float sx = static_cast<float>(grid.nx / grid.size.x());
  const float sy = static_cast<float>(grid.ny / grid.size.y());
  const float lox = static_cast<float>(grid.lo.x()), loy = static_cast<float>(grid.lo.y());
  // At most about 1500 of the ball's points, every s-th: a 2.5 cm cell of a depth image holds
  // dozens, so the check keeps its cells' verdicts at a fraction of the cost; a bump's points
  // are counted s times.
  const std::size_t stride = (near.size() + 1499) / 1500;
  for (std::size_t n = 0; n < near.size(); n += stride) {
    const Eigen::Vector3f d = cloud.points[near[n]] - t_W;
    const float fi = (R_SW.row(0).dot(d) - lox) * sx;
    if (!(fi >= 0.0f && fi < static_cast<float>(grid.nx))) continue;
    const float fj = (R_SW.row(1).dot(d) - loy) * sy;
    if (!(fj >= 0.0f && fj < static_cast<float>(grid.ny))) continue;
    std::uint8_t& s = state[grid.Cell(static_cast<int>(fi), static_cast<int>(fj))];
    if (s == 0) continue;
    double above = R_SW.row(2).dot(d);
    if (!grid.flat_sole) {
      above -= foot.SoleHeight(Eigen::Vector2d(fi / sx + lox, fj / sy + loy));
    }
    if (above > bump_m && above <= reach_m) check.points_high += stride;
    if (s == 3) continue;
    const double h = std::abs(above);
    if (h <= support_m) {
      s = 3;
    } else if (h <= reach_m) {
      s = 2;
    }
  }
  std::vector<Eigen::Vector2d> supported_S;
  for (int i = 0; i < grid.nx; ++i) {
    for (int j = 0; j < grid.ny; ++j) {
      const std::uint8_t s = state[grid.Cell(i, j)];
      if (s == 0) continue;
      ++check.cells;
      check.unseen += s == 1;
      if (s == 3) {
        ++check.supported;
        supported_S.push_back(grid.Centre(i, j));
      }
    }
  }
  check.centre_supported = internal::HullContainsOrigin(supported_S);
  return check;
}

// Stage 4 for one seed: slope, contact, positive residual, footprint and score.
void AnalyzeSeed(const PointCloud& cloud, const NeighborhoodIndex& index, const Foot& foot,
                 const std::vector<FootprintGrid>& grids, const PipelineOptions& options,
                 const Eigen::Vector3d& up_W, const Eigen::Vector3d& viewpoint_W,
                 double reach_ball_m, SeedResult* out) {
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
  query.residual_threshold_m =
      std::max(options.residual_threshold_m, options.risk_sigmas * out->noise_sigma_m);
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
      ComputePositiveResidual(foot, contact.X_WS, cloud.points, near, query.residual_threshold_m);
  // The footprint cells follow the sampling as the coverage cells do: the finest grid whose
  // cells are at least the stripe spacing on the sole, so that the stripes of a far depth image
  // are not unseen ground.
  const double stripe_m =
      StripeSpacing(out->noise_sigma_m, contact.X_WS.t() - viewpoint_W, contact.X_WS.R().col(2));
  std::size_t g = 0;
  while (g + 1 < grids.size() && grids[g].cell_m < stripe_m) ++g;
  out->footprint =
      CheckFootprint(foot, grids[g], contact.X_WS, cloud, near, options.residual_reach_m,
                     std::max(0.01, options.support_sigmas * out->noise_sigma_m),
                     std::max(0.01, options.bump_sigmas * out->noise_sigma_m));
  const FootprintCheck& f = out->footprint;
  // Something under the sole (a risky positive residual), ground the sensor did not see or that
  // does not hold the sole, or a patch that fits its points worse than their noise explains (a
  // rock's flank, an edge a single surface does not hold): not a foothold to trust.
  const bool fits_to_noise =
      fit.rms_distance_m <=
      std::max(options.fit.max_residual_m, options.stable_residual_sigmas * out->noise_sigma_m);
  contact.stable = contact.stable && fits_to_noise && !contact.residual->risky &&
                   f.points_high < options.max_bump_points && f.unseen == 0 && f.centre_supported &&
                   static_cast<double>(f.supported) >= options.min_support_share * f.cells;
  out->score = ScoreFoothold(contact.residual->rms_m, contact.stable, contact.support.margin_m,
                             out->slope_rad, options.max_slope_deg * M_PI / 180.0,
                             fit.rms_distance_m, options.fit.max_residual_m, options.score);
  out->outcome = SeedOutcome::kFoothold;
  out->contact = std::move(analysis);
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
  options.Validate();
  StageClock total;
  const double radius_m = options.radius_m > 0.0
                              ? options.radius_m
                              : NeighborhoodRadiusForFootprint(foot.FootprintRadius());
  const Eigen::Vector3d viewpoint_W = options.viewpoint_W.value_or(cloud.sensor_origin);
  StageClock stage;
  UpEstimate up;
  if (options.up_W.has_value()) {
    up.up_W = options.up_W->normalized();
    up.source = UpSource::kGiven;
    up.explanation = "up given";
  } else {
    up = EstimateUp(cloud, viewpoint_W);
  }
  const Eigen::Vector3d up_W = up.up_W;
  PipelineResult result{PatchMap(up_W, options.cell_size_m > 0.0 ? options.cell_size_m : radius_m),
                        {},
                        radius_m,
                        std::move(up),
                        viewpoint_W,
                        {}};
  stage.Stop(&result.timings.up_s, &result.cpu_timings.up_s);
  const NeighborhoodIndex index(cloud);
  stage.Stop(&result.timings.index_s, &result.cpu_timings.index_s);
  const bool depth_camera = index.method() == NeighborhoodSearch::kImageWindow;
  const double noise_floor = options.noise_floor_m.value_or(depth_camera ? 0.002 : 0.01);
  const double noise_quadratic =
      options.noise_quadratic_per_m.value_or(depth_camera ? 1.5e-3 : 0.0);

  const std::vector<Eigen::Vector3d> seeds_W =
      PickSeeds(cloud, index, options, up_W, viewpoint_W, radius_m);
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
      SeedResult& seed = result.seeds[s];
      const Eigen::Vector3d ray_W = seeds_W[s] - viewpoint_W;
      seed.noise_sigma_m = noise_floor + noise_quadratic * ray_W.squaredNorm();
      seed.fit = FitAtSeed(cloud, index, seeds_W[s],
                           AtSeed(fit_options, options, seed.noise_sigma_m,
                                  StripeSpacing(seed.noise_sigma_m, ray_W, up_W), radius_m));
      report.Step();
    });
  }
  stage.Stop(&result.timings.fit_s, &result.cpu_timings.fit_s);

  const double reach_ball_m = std::hypot(foot.FootprintRadius(), options.residual_reach_m);
  // Grids of footprint_cell_m doubled up to 4 times (AnalyzeSeed picks one per seed).
  std::vector<FootprintGrid> grids;
  for (int k = 0; k < 5; ++k) grids.emplace_back(foot, options.footprint_cell_m * (1 << k));
  {
    ProgressReporter report(progress, "contact", seeds_W.size());
    internal::ParallelFor(seeds_W.size(), options.threads, [&](std::size_t s) {
      AnalyzeSeed(cloud, index, foot, grids, options, up_W, viewpoint_W, reach_ball_m,
                  &result.seeds[s]);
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
