// Options of the foothold pipeline (pipeline.h): where to seed, how to fit, which way is up, how
// to place the foot and how to rank and index the footholds. Every field is also a key of the
// YAML config (config.h, docs/pipeline.md), named with its unit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/contact/contact_analysis.h"
#include "foothold/fitting/fit_options.h"
#include "foothold/fitting/seed_fit.h"
#include "foothold/map/score.h"

namespace foothold {

/// How the pipeline picks its seeds when none are given.
enum class SeedMethod {
  /// Seeds on the ground a foot could use, spread evenly over its area (GroundSeeds, seeds.h,
  /// in cells of the neighborhood radius): seed_count of them.
  kGround,
  /// Every ground cell's worth of GroundSeeds (seed_count is ignored): a map of all support
  /// surfaces, about one seed per map cell.
  kDense,
  /// Farthest-point sampling (SpreadSeeds, seeds.h) over at most
  /// PipelineOptions::spread_candidates valid points taken at a regular stride.
  kSpread,
  /// Salient seeds (SalientCellSeeds, seeds.h: ICRA 2014's DoN and DoNG tests on surface
  /// cells of the salient normal radius and half of it, gravity = -up), spread by farthest-point
  /// sampling.
  kSalient,
};

/// "ground", "dense", "spread" or "salient".
std::string_view ToString(SeedMethod method);
/// @throws std::invalid_argument naming `field` for an unknown name.
SeedMethod SeedMethodFromString(std::string_view name, std::string_view field = "seed_method");

/// The pipeline's default FitOptions::max_points. The pipeline subsamples each neighborhood to at
/// most this many points (every floor(i n / max_points)-th, in index order) before FitPatch, so
/// that the fit, the boundary and the validation (exact residual, coverage) all run on the
/// subsample; 0 keeps every point. Measured on the simulated scene (benchmarks/README.md): at 256
/// the planes' median residual and the number of footholds stay within the noise of the
/// all-points result, at a fraction of the fit time of neighborhoods of thousands of points.
inline constexpr int kDefaultPipelineMaxPoints = 256;

/// The pipeline's default FitOptions::plane_boundary: an ellipse, not FitOptions' circle (the
/// paper's). A depth camera or lidar samples a neighborhood's disc unevenly (denser on its near
/// side), so the points' smaller spread, which sizes the circle, is shorter than the disc: the
/// circle then holds too little of the ground for the sole (no contact) and its centre shifts to
/// the dense side (coverage holes); the ellipse keeps the longer spread. Measured at 300 seeds
/// (docs/pipeline.md): on scene seeds 1-12 the truth's coverage 0.802-0.854 -> 0.915-0.937,
/// stable footholds 1135 -> 2007, truly safe 1134 -> 2006; on the shared real clouds 24-113%
/// more stable footholds (the stereo table 2 -> 6). A rectangle covers about as much but is less
/// safe (2048 of 2058).
inline constexpr BoundaryType kDefaultPipelinePlaneBoundary = BoundaryType::kEllipse;

/// FitOptions with the pipeline's defaults (max_points = kDefaultPipelineMaxPoints,
/// plane_boundary = kDefaultPipelinePlaneBoundary; the rest as FitOptions{}).
FitOptions DefaultPipelineFitOptions();

struct PipelineOptions {
  // ---- Seeds ----

  /// Given seed points (m, cloud frame W), each snapped to its nearest valid cloud point
  /// (SnapToCloud). When not empty, seed_count and seed_method are ignored.
  std::vector<Eigen::Vector3d> seed_points_W;
  /// How many seeds to pick without given points, >= 0.
  std::size_t seed_count = 300;
  SeedMethod seed_method = SeedMethod::kGround;
  /// kSpread: the farthest-point sampling runs over at most this many valid points (every s-th
  /// valid point, s = ceil(valid / spread_candidates)), >= 1. Its cost is seed_count x this, so
  /// the default 5000 keeps 300 seeds on a 640 x 480 frame at about 2 ms while the candidates
  /// (every ~60th pixel) are still a few centimetres apart, well under the seeds' spacing.
  std::size_t spread_candidates = 5000;
  /// kSalient: radius (m) of the large normal neighborhood (SalientSeedOptions), > 0.
  double salient_normal_radius_m = 0.11;
  /// Seed of the random choices (the first spread seed, the salient candidates' order).
  std::uint64_t random_seed = 0;

  // ---- Neighborhoods and fits ----

  /// The neighborhood radius r (m), >= 0; 0: NeighborhoodRadiusForFootprint(foot's footprint
  /// radius), 1.1 times it (0.123 m for a 0.20 x 0.10 m sole).
  double radius_m = 0.0;
  /// Which points of each neighborhood the fit keeps (seed_fit.h): kIndexOrder (the default)
  /// gathers the whole neighborhood and keeps every floor(i n / fit.max_points)-th point;
  /// kImageLattice keeps only the points at a lattice of an image window's pixels (the fit
  /// stage 9-18% cheaper on the scene; a different sample, so different maps: on the scene's seeds
  /// 1-12 it covered 0.812-0.854 of the seen ground against the default's 0.777-0.844, every stable
  /// foothold but seed 7's one truly safe, while the on-demand plans from the scene's usual start
  /// found no way past the first step: docs/pipeline.md).
  NeighborhoodSample neighborhood_sample = NeighborhoodSample::kIndexOrder;
  /// The fit and its validation (fit_options.h). Its viewpoint_W is replaced by `viewpoint_W`
  /// below, or by the cloud's sensor origin.
  FitOptions fit = DefaultPipelineFitOptions();
  /// The sensor position (m, W) that patch normals point to. Absent: the cloud's sensor_origin
  /// (its VIEWPOINT; the origin when the file has none, right for camera-frame clouds).
  std::optional<Eigen::Vector3d> viewpoint_W;

  // ---- Gravity and slope ----

  /// Up in the cloud frame (gravity's opposite; any length > 0, normalized). Absent (the
  /// default, "auto"): found by EstimateUp's rule (gravity.h: +z for a cloud registered in a
  /// world frame, else the normal of the dominant surfaces facing the sensor from below it);
  /// PipelineResult::up says which up was used and how it was found.
  std::optional<Eigen::Vector3d> up_W;
  /// A patch whose normal is more than this (degrees) from up is too steep to stand on, in
  /// (0, 90]. 35 degrees: ICRA 2014's DoNG threshold n . (-g) >= 0.8195 = cos 35 deg.
  double max_slope_deg = 35.0;

  // ---- Contact ----

  /// The preferred heading of the foot's x axis (W): the contact takes the valid yaw nearest
  /// it. Absent: the patch's x axis.
  std::optional<Eigen::Vector3d> heading_W;
  /// The contact tolerance (m, ContactQuery), > 0.
  double contact_tolerance_m = kDefaultContactTolerance_m;
  /// The positive residual's risk threshold (m, ContactQuery), >= 0.
  double residual_threshold_m = kDefaultPositiveResidualThreshold_m;
  /// The positive residual counts the cloud points within this distance (m) of the sole plane,
  /// above or below, > 0: the points in the ball of radius sqrt(R^2 + h^2) about the sole
  /// centre (R the footprint radius), which holds every footprint point at most h from the sole.
  double residual_reach_m = 0.10;

  // ---- The sensor's noise ----

  /// The depth noise (m, one standard deviation) of a point at range rho (m) from the viewpoint:
  /// sigma(rho) = noise_floor_m + noise_quadratic_per_m rho^2. The quadratic term is that of
  /// triangulating sensors (structured light, stereo: Khoshelham and Oude Elberink 2012 measure
  /// about 1.5e-3 rho^2 for the Kinect). Absent, each is chosen by the cloud's kind: clouds
  /// searched by the image window (organized pinhole clouds: depth cameras) get 2 mm and
  /// 1.5e-3 1/m; the others (lidars, whose noise does not grow with range, at 1-3 cm for the
  /// time-of-flight scanners robots carry, and elevation maps) get 1 cm and 0. Both >= 0.
  std::optional<double> noise_floor_m;
  std::optional<double> noise_quadratic_per_m;
  /// A patch at range rho passes the residual test when its RMS distance is at most
  /// max(fit.max_residual_m, residual_sigmas sigma(rho)), > 0.
  double residual_sigmas = 3.0;
  /// The positive residual is risky above max(residual_threshold_m, risk_sigmas sigma(rho)):
  /// the RMS height of sensor noise above a sole is about sigma, so a risky sole has something
  /// under it, > 0.
  double risk_sigmas = 2.0;
  /// The sole's footprint is checked in cells of about this side (m; at most 64 cells a side),
  /// > 0, doubled (up to 16 times) while it is below the sampling's stripe spacing 2 sigma(rho) /
  /// |n . d| at the sole (n its normal, d the unit ray to it): a cell with no cloud point within
  /// residual_reach_m of the sole is unseen ground, and a foothold over unseen ground is not stable
  /// (SeedResult::footprint).
  double footprint_cell_m = 0.025;
  /// A stable foothold needs at least this share of its footprint cells supported (a point
  /// within support_sigmas sigma(rho), at least 1 cm, of the sole), in [0, 1], and the sole
  /// centre inside the hull of the supported cells.
  double min_support_share = 0.5;
  double support_sigmas = 3.0;
  /// A stable foothold has fewer than max_bump_points points more than max(1 cm, bump_sigmas
  /// sigma(rho)) above its sole (Gaussian noise passes 4 sigma once in 30 000 points), >= 1.
  double bump_sigmas = 4.0;
  std::size_t max_bump_points = 5;
  /// A stable foothold's patch fits its points to the noise: RMS distance at most
  /// max(fit.max_residual_m, stable_residual_sigmas sigma(rho)), > 0; worse, the points hold
  /// something a single surface does not (a rock's flank, an edge).
  double stable_residual_sigmas = 1.5;

  // ---- Score and map ----

  ScoreOptions score;
  /// Side of the map's ground cells (m), >= 0; 0: the neighborhood radius (so a cell holds the
  /// best of the footholds about one patch radius apart).
  double cell_size_m = 0.0;

  // ---- Execution ----

  /// Worker threads, >= 0; 0: all cores. The result does not depend on it (bit for bit).
  int threads = 1;

  /// @throws std::invalid_argument naming the option, its value and the rule it breaks.
  void Validate() const;
};

}  // namespace foothold
