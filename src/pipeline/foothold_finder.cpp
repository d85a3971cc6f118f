#include "foothold/pipeline/foothold_finder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "common/stage_clock.h"
#include "foothold/common/error.h"
#include "foothold/contact/positive_residual.h"
#include "foothold/fitting/seeds.h"
#include "geometry/hull_contains_origin.h"

namespace foothold {
namespace {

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

// Whether the shadow that a point q_S (sole frame, q_S.z() > 0 above the sole plane) casts from
// the sensor at e_S falls on a footprint cell within q's height behind it: the ray e -> q goes on
// down to the sole plane, and an obstacle whose visible top is h above the ground hides at most
// about h of ground behind it (a flank no flatter than 45 degrees), so the shadow is sampled at
// half and all of min(its length, h) from q.
bool ShadowsFootprint(const FootprintGrid& grid, const Eigen::Vector3f& q_S,
                      const Eigen::Vector3f& e_S, float sx, float sy, float lox, float loy) {
  const Eigen::Vector3f v = q_S - e_S;
  if (!(v.z() < 0.0f)) return false;  // the ray rises: its shadow is not on the sole plane
  const float to_plane = -q_S.z() / v.z();
  const float length = to_plane * v.head<2>().norm();
  const float s_max = length > q_S.z() ? to_plane * q_S.z() / length : to_plane;
  for (const float f : {0.5f, 1.0f}) {
    const Eigen::Vector2f p = q_S.head<2>() + f * s_max * v.head<2>();
    const float fi = (p.x() - lox) * sx, fj = (p.y() - loy) * sy;
    if (fi >= 0.0f && fi < static_cast<float>(grid.nx) && fj >= 0.0f &&
        fj < static_cast<float>(grid.ny) &&
        grid.inside[grid.Cell(static_cast<int>(fi), static_cast<int>(fj))] != 0) {
      return true;
    }
  }
  return false;
}

// The footprint at X_WS against the points cloud[i], i in `near` (FootprintCheck): a point within
// reach_m of the sole marks its cell seen, within support_m supported; one more than bump_m above
// the sole is a bump over the footprint, and beside it a possible shadow on it from the sensor at
// viewpoint_W.
FootprintCheck CheckFootprint(const Foot& foot, const FootprintGrid& grid, const Pose& X_WS,
                              const PointCloud& cloud, const std::vector<std::size_t>& near,
                              const Eigen::Vector3d& viewpoint_W, double reach_m, double support_m,
                              double bump_m) {
  FootprintCheck check;
  // 0: outside the footprint, 1: unseen, 2: seen, 3: supported.
  std::vector<std::uint8_t> state(grid.inside);
  // In float, the points' own precision, one row of R_SW at a time: the third row only for the
  // points over the footprint and those beside it that may shadow it.
  const Eigen::Matrix3f R_SW = X_WS.R().transpose().cast<float>();
  const Eigen::Vector3f t_W = X_WS.t().cast<float>();
  const float sx = static_cast<float>(grid.nx / grid.size.x());
  const float sy = static_cast<float>(grid.ny / grid.size.y());
  const float lox = static_cast<float>(grid.lo.x()), loy = static_cast<float>(grid.lo.y());
  const Eigen::Vector3f e_S = R_SW * (viewpoint_W.cast<float>() - t_W);
  const float bump = static_cast<float>(bump_m), reach = static_cast<float>(reach_m);
  // A point beside the footprint, at (fi, fj) in grid units: a shadow on it when it stands above
  // the bump height.
  const auto beside = [&](const Eigen::Vector3f& d, float fi, float fj) {
    const float z = R_SW.row(2).dot(d);
    return z > bump && z <= reach &&
           ShadowsFootprint(grid, Eigen::Vector3f(fi / sx + lox, fj / sy + loy, z), e_S, sx, sy,
                            lox, loy);
  };
  // At most about 1500 of the ball's points, every s-th: a 2.5 cm cell of a depth image holds
  // dozens, so the check keeps its cells' verdicts at a fraction of the cost; a bump's points
  // are counted s times.
  const std::size_t stride = (near.size() + 1499) / 1500;
  for (std::size_t n = 0; n < near.size(); n += stride) {
    const Eigen::Vector3f d = cloud.points[near[n]] - t_W;
    const float fi = (R_SW.row(0).dot(d) - lox) * sx;
    const float fj = (R_SW.row(1).dot(d) - loy) * sy;
    if (!(fi >= 0.0f && fi < static_cast<float>(grid.nx) && fj >= 0.0f &&
          fj < static_cast<float>(grid.ny))) {
      if (beside(d, fi, fj)) check.points_shadowing += stride;
      continue;
    }
    std::uint8_t& s = state[grid.Cell(static_cast<int>(fi), static_cast<int>(fj))];
    if (s == 0) {
      if (beside(d, fi, fj)) check.points_shadowing += stride;
      continue;
    }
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

}  // namespace

// The footprint grids of footprint_cell_m doubled up to 4 times (Analyze picks one per seed).
struct FootholdFinder::FootprintGrids {
  std::vector<FootprintGrid> grids;
};

namespace {

UpEstimate FindUp(const PointCloud& cloud, const PipelineOptions& options,
                  const Eigen::Vector3d& viewpoint_W) {
  options.Validate();
  if (!options.up_W.has_value()) return EstimateUp(cloud, viewpoint_W);
  UpEstimate up;
  up.up_W = options.up_W->normalized();
  up.source = UpSource::kGiven;
  up.explanation = "up given";
  return up;
}

}  // namespace

FootholdFinder::FootholdFinder(const PointCloud& cloud, const Foot& foot,
                               const PipelineOptions& options)
    : cloud_(cloud),
      foot_(foot),
      options_(options),
      radius_m_(options.radius_m > 0.0 ? options.radius_m
                                       : NeighborhoodRadiusForFootprint(foot.FootprintRadius())),
      viewpoint_W_(options.viewpoint_W.value_or(cloud.sensor_origin)),
      up_([&] {
        internal::StageClock clock;
        UpEstimate up = FindUp(cloud, options, viewpoint_W_);
        clock.Stop(&up_s_, &up_cpu_s_);
        return up;
      }()),
      index_([&] {
        internal::StageClock clock;
        NeighborhoodIndex index(cloud);
        clock.Stop(&index_s_, &index_cpu_s_);
        return index;
      }()),
      grids_(std::make_unique<FootprintGrids>()) {
  const bool depth_camera = index_.method() == NeighborhoodSearch::kImageWindow;
  noise_floor_m_ = options.noise_floor_m.value_or(depth_camera ? 0.002 : 0.01);
  noise_quadratic_per_m_ = options.noise_quadratic_per_m.value_or(depth_camera ? 1.5e-3 : 0.0);
  // The whole FitPatch sees each neighborhood subsampled to fit.max_points points
  // (SeedFitOptions::neighborhood_max_points), not only the surface fit: the exact residual and
  // the coverage are linear in the points and dominate the cost of a dense neighborhood.
  fit_options_.radius_m = radius_m_;
  fit_options_.fit = options.fit;
  fit_options_.fit.viewpoint_W = viewpoint_W_;
  fit_options_.neighborhood_max_points = options.fit.max_points;
  fit_options_.neighborhood_sample = options.neighborhood_sample;
  reach_ball_m_ = std::hypot(foot.FootprintRadius(), options.residual_reach_m);
  for (int k = 0; k < 5; ++k) {
    grids_->grids.emplace_back(foot, options.footprint_cell_m * (1 << k));
  }
}

FootholdFinder::~FootholdFinder() = default;

double FootholdFinder::NoiseSigma(const Eigen::Vector3d& p_W) const {
  return noise_floor_m_ + noise_quadratic_per_m_ * (p_W - viewpoint_W_).squaredNorm();
}

SeedResult FootholdFinder::Fit(const Eigen::Vector3d& seed_W) const {
  RequireValue(seed_W.allFinite(), "seed_W", seed_W.transpose(), "must be finite");
  SeedResult seed;
  const Eigen::Vector3d ray_W = seed_W - viewpoint_W_;
  seed.noise_sigma_m = NoiseSigma(seed_W);
  seed.fit = FitAtSeed(cloud_, index_, seed_W,
                       AtSeed(fit_options_, options_, seed.noise_sigma_m,
                              StripeSpacing(seed.noise_sigma_m, ray_W, up_.up_W), radius_m_));
  return seed;
}

bool FootholdFinder::PlaceContact(SeedResult* seed,
                                  const std::optional<Eigen::Vector3d>& heading_W) const {
  RequireValue(seed != nullptr, "seed", "null", "must point to a SeedResult");
  if (heading_W.has_value()) {
    RequireValue(heading_W->allFinite(), "heading_W", heading_W->transpose(), "must be finite");
  }
  const PatchFit& fit = seed->fit.fit;
  if (!fit.patch.has_value()) {
    seed->outcome = SeedOutcome::kNoPatch;
    return false;
  }
  if (!fit.accepted()) {
    seed->outcome = SeedOutcome::kRejected;
    return false;
  }
  const Patch& patch = *fit.patch;
  const Eigen::Vector3d normal_W = patch.pose().R() * Eigen::Vector3d::UnitZ();
  seed->slope_rad = std::acos(std::clamp(normal_W.dot(up_.up_W), -1.0, 1.0));
  if (seed->slope_rad > options_.max_slope_deg * M_PI / 180.0) {
    seed->outcome = SeedOutcome::kTooSteep;
    return false;
  }
  ContactQuery query;
  query.heading_W = heading_W.has_value() ? heading_W : options_.heading_W;
  query.contact_tolerance_m = options_.contact_tolerance_m;
  query.residual_threshold_m = ResidualThreshold(*seed);
  seed->contact = AnalyzeContact(patch, foot_, query);
  if (!seed->contact->contact.has_value()) {
    seed->outcome = SeedOutcome::kNoContact;
    return false;
  }
  return true;
}

double FootholdFinder::ResidualThreshold(const SeedResult& seed) const {
  return std::max(options_.residual_threshold_m, options_.risk_sigmas * seed.noise_sigma_m);
}

void FootholdFinder::CheckContact(SeedResult* seed) const {
  RequireValue(seed != nullptr, "seed", "null", "must point to a SeedResult");
  RequireValue(seed->fit.fit.patch.has_value() && seed->contact.has_value() &&
                   seed->contact->contact.has_value(),
               "seed", "without a placed contact", "must hold the contact PlaceContact placed");
  const PatchFit& fit = seed->fit.fit;
  Contact& contact = *seed->contact->contact;
  // The positive residual against the cloud points near the sole (pipeline_options_.h): over
  // the ball's points that may lie over the footprint, the same residual as over the whole ball.
  std::vector<std::size_t> near;
  std::vector<std::size_t> over_sole;
  index_.RadiusOverBox(contact.X_WS.t(), reach_ball_m_, contact.X_WS.R().leftCols<2>().transpose(),
                       FootprintHalfBox(foot_), &near, &over_sole);
  contact.residual = ComputePositiveResidual(foot_, contact.X_WS, cloud_.points, over_sole,
                                             ResidualThreshold(*seed));
  // The footprint cells follow the sampling as the coverage cells do: the finest grid whose
  // cells are at least the stripe spacing on the sole, so that the stripes of a far depth image
  // are not unseen ground.
  const double stripe_m =
      StripeSpacing(seed->noise_sigma_m, contact.X_WS.t() - viewpoint_W_, contact.X_WS.R().col(2));
  std::size_t g = 0;
  while (g + 1 < grids_->grids.size() && grids_->grids[g].cell_m < stripe_m) ++g;
  seed->footprint = CheckFootprint(foot_, grids_->grids[g], contact.X_WS, cloud_, near,
                                   viewpoint_W_, options_.residual_reach_m,
                                   std::max(0.01, options_.support_sigmas * seed->noise_sigma_m),
                                   std::max(0.01, options_.bump_sigmas * seed->noise_sigma_m));
  const FootprintCheck& f = seed->footprint;
  // Something under the sole (a risky positive residual), ground the sensor did not see or that
  // does not hold the sole, or a patch that fits its points worse than their noise explains (a
  // rock's flank, an edge a single surface does not hold): not a foothold to trust.
  const bool fits_to_noise =
      fit.rms_distance_m <=
      std::max(options_.fit.max_residual_m, options_.stable_residual_sigmas * seed->noise_sigma_m);
  contact.stable = contact.stable && fits_to_noise && !contact.residual->risky &&
                   f.points_high < options_.max_bump_points &&
                   f.points_shadowing < options_.max_bump_points && f.unseen == 0 &&
                   f.centre_supported &&
                   static_cast<double>(f.supported) >= options_.min_support_share * f.cells;
  seed->score = ScoreFoothold(contact.residual->rms_m, contact.stable, contact.support.margin_m,
                              seed->slope_rad, options_.max_slope_deg * M_PI / 180.0,
                              fit.rms_distance_m, options_.fit.max_residual_m, options_.score);
  seed->outcome = SeedOutcome::kFoothold;
}

void FootholdFinder::Analyze(SeedResult* seed,
                             const std::optional<Eigen::Vector3d>& heading_W) const {
  if (PlaceContact(seed, heading_W)) CheckContact(seed);
}

SeedResult FootholdFinder::At(const Eigen::Vector3d& seed_W,
                              const std::optional<Eigen::Vector3d>& heading_W) const {
  SeedResult seed = Fit(seed_W);
  Analyze(&seed, heading_W);
  return seed;
}

}  // namespace foothold
