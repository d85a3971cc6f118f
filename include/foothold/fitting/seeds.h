// Where to fit patches: seed points on a cloud, and the neighborhood radius for a foot.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"
#include "foothold/fitting/neighborhood.h"

namespace foothold {

/// The neighborhood radius (m) for fitting patches that a rectangular sole of
/// foot_length_m x foot_width_m (m) must fit inside:
///     r = 1.1 * sqrt(L^2 + W^2) / 2,
/// 10% more than the sole's half-diagonal. Rationale: on flat ground a radius-r neighborhood is a
/// disk of radius r, and the sole fits in it at EVERY yaw exactly when r is at least its
/// half-diagonal (the corners sweep that circle). The paper makes the patch "slightly bigger"
/// than the foot (22 cm for a 20 cm sole, 1.1x its length); we take the same 10% over the
/// half-diagonal, since a length-only radius (0.11 m for a 0.20 m sole) cannot hold the corners
/// of a sole of any width (0.112 m away for 0.20 x 0.10 m) once boundaries are sized honestly
/// (see boundary_fit.h). The margin absorbs the boundary's coverage-probability shrink
/// (sqrt(0.95) = 0.975) and sampling noise. A 0.20 x 0.10 m sole gets r = 0.123 m; the rule
/// tends to the paper's 0.11 m as the width goes to 0.
/// @throws std::invalid_argument unless both dimensions are finite and > 0.
double NeighborhoodRadiusForFoot(double foot_length_m, double foot_width_m);

/// The same rule for any footprint: r = 1.1 * footprint_radius_m, the radius (m) of the
/// smallest disk about the sole's centre that holds the footprint (Foot::FootprintRadius: a
/// sole's half-diagonal, a ball's radius).
/// @throws std::invalid_argument unless footprint_radius_m is finite and > 0.
double NeighborhoodRadiusForFootprint(double footprint_radius_m);

/// A user point snapped to the cloud.
struct SnappedPoint {
  std::size_t index = 0;    ///< A nearest valid cloud point (ties broken arbitrarily).
  double distance_m = 0.0;  ///< Its distance to the user point (m).
};

/// Each of `points` (m, cloud frame) snapped to a nearest valid point of `cloud` (k-d tree).
/// @throws std::invalid_argument if a point is not finite, or if points is not empty and the
///     cloud has no valid point.
std::vector<SnappedPoint> SnapToCloud(const PointCloud& cloud,
                                      std::span<const Eigen::Vector3d> points);

/// The seed points of `indices` into cloud.points (m, cloud frame, as doubles), in order: what
/// a fit at a seed takes (seed_fit.h) from a seed selection that gives indices.
/// @throws std::invalid_argument naming the first index >= cloud.points.size().
std::vector<Eigen::Vector3d> SeedPoints(const PointCloud& cloud,
                                        std::span<const std::size_t> indices);

/// The seed points of user points: each of `points` snapped to the cloud (SnapToCloud), as the
/// cloud point it snapped to (`foothold fit --seed` and PipelineOptions::seed_points_W).
/// @throws std::invalid_argument as SnapToCloud.
std::vector<Eigen::Vector3d> SnappedSeedPoints(const PointCloud& cloud,
                                               std::span<const Eigen::Vector3d> points);

/// `count` seeds spread evenly over the valid points of `cloud` by farthest-point sampling:
/// the first is a valid point drawn with std::mt19937_64(random_seed) (the engine's first output
/// modulo the number of valid points, so the same on every platform), and each next one is the
/// valid point farthest from all seeds so far (ties: the lowest index). The seeds are then at
/// least D apart and every valid point is within D of one, D the last selection's distance (a
/// 2-approximation of the best covering). Fewer than `count` come back when the cloud has
/// fewer distinct valid points. O(count x valid points) time, O(valid points) memory.
/// Returns indices into cloud.points in selection order.
std::vector<std::size_t> SpreadSeeds(const PointCloud& cloud, std::size_t count,
                                     std::uint64_t random_seed);

/// Seeds where a foot can go (GroundSeeds).
struct GroundSeedOptions {
  /// The side (m) of the cells the cloud's surfaces are summarized in (surface_cells.h), > 0;
  /// the pipeline uses its neighborhood radius, so that a cell is about one patch.
  double cell_size_m = 0.123;
  /// Up (any length > 0) in the cloud frame.
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();
  /// A cell whose normal is more than this (degrees) from up is not ground, in (0, 90].
  double max_slope_deg = 35.0;
  /// A cell must hold at least this many cloud points, >= 1 (a patch's FitOptions::min_points).
  std::size_t min_points = 10;
  /// A cell's points must spread across at least this fraction of the cell in both directions
  /// of the surface (spread_m.y >= min_width * cell_size_m), in [0, 1): points along one line,
  /// such as one ring of a lidar, give no patch.
  double min_width = 0.1;
  /// Normals are turned to the side of this point (m, cloud frame): the sensor.
  Eigen::Vector3d viewpoint_W = Eigen::Vector3d::Zero();
  /// How many seeds; 0: dense, every ground cell's worth (farthest-point sampling until the
  /// next seed would be closer than dense_spacing_m to one already taken).
  std::size_t count = 100;
  /// The dense seeds' spacing (m), > 0.
  double dense_spacing_m = 0.1;
  /// Seed of the first choice (as SpreadSeeds).
  std::uint64_t random_seed = 0;
  /// The cells use at most about this many valid points (SurfaceCellOptions::max_points), >= 1.
  std::size_t max_points = 60000;

  /// @throws std::invalid_argument naming the option, its value and the rule it breaks.
  void Validate() const;
};

/// Seeds on the surfaces a foot could use, spread evenly over their area (not over the points,
/// whose density falls with range): the cloud is summarized in cells (ComputeSurfaceCells), a
/// cell is ground when it holds min_points, spreads over min_width of the cell both ways and
/// faces up within max_slope_deg, and the seeds are the centroids of ground cells picked by
/// farthest-point sampling among them. When count exceeds the ground cells (a small surface such
/// as a table top), the rest are picked the same way among the ground cells of half the side
/// (holding a quarter of min_points), farthest from those already taken. Deterministic;
/// O(points + count x cells). Returns the seed points (m, cloud frame) in selection order.
std::vector<Eigen::Vector3d> GroundSeeds(const PointCloud& cloud, const GroundSeedOptions& options);

/// Saliency (Kanoulas and Vona, ICRA 2014): the difference of normals (DoN) and the difference
/// of the normal and gravity (DoNG).
struct SalientSeedOptions {
  /// Radius (m) of the large normal neighborhood; the small one is half of it.
  double normal_radius_m = 0.11;
  /// DoN: |n_r . n_{r/2}| >= this (cos 15.3 deg: ICRA 2014's 0.9645).
  double min_normal_agreement = 0.9645;
  /// DoNG: n_r . (-g) >= this (cos 35 deg: ICRA 2014's 0.8195), normals oriented toward the
  /// sensor (cloud.sensor_origin).
  double min_gravity_alignment = 0.8195;
  /// Gravity (any length > 0) in the cloud frame; camera-frame clouds need their IMU's value.
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -1.0);
  /// Stop after this many salient seeds (ICRA 2014 keeps at most 100)...
  std::size_t max_seeds = 100;
  /// ...or after testing this many random candidates.
  std::size_t max_candidates = 5000;
  /// A normal needs at least this many points in the small neighborhood (>= 3).
  std::size_t min_neighbors = 10;
  /// Salient seeds closer than this (m) to an accepted one are skipped (0: no spacing).
  double min_separation_m = 0.0;
  /// Seed of the std::mt19937_64 that orders the candidates.
  std::uint64_t random_seed = 0;
};

/// The saliency of one point.
struct Saliency {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();       ///< n_r, toward the sensor.
  Eigen::Vector3d half_normal = Eigen::Vector3d::UnitZ();  ///< n_{r/2}, toward the sensor.
  double normal_agreement = 0.0;                           ///< |n_r . n_{r/2}|.
  double gravity_alignment = 0.0;                          ///< n_r . (-g / |g|).
  std::size_t neighbors = 0;                               ///< Points in the small neighborhood.
  bool salient = false;  ///< Both tests pass with enough well-defined neighbors.
};

/// The saliency of the valid cloud point `index`, with neighborhoods from `neighborhoods` (built
/// on the same cloud).
/// @throws std::invalid_argument for an out-of-range or invalid point, an index built on
///     another cloud (size mismatch), or bad options (radius not finite and > 0, min_neighbors
///     < 3, gravity zero or not finite, thresholds not finite, min_separation_m < 0).
Saliency EvaluateSaliency(const PointCloud& cloud, const NeighborhoodIndex& neighborhoods,
                          std::size_t index, const SalientSeedOptions& options = {});

/// Up to max_seeds salient seeds: candidates are the valid points in a random order (partial
/// Fisher-Yates with std::mt19937_64(random_seed), deterministic), tested with EvaluateSaliency
/// until max_seeds pass or max_candidates were tested. Indices in acceptance order.
/// @throws std::invalid_argument as EvaluateSaliency.
std::vector<std::size_t> SalientSeeds(const PointCloud& cloud,
                                      const NeighborhoodIndex& neighborhoods,
                                      const SalientSeedOptions& options = {});

/// The same tests on the cloud's surface cells, at a small share of the cost (the pipeline's
/// salient seeds): the large normal n_r is that of the cell of side r = normal_radius_m holding
/// a point, the small one n_{r/2} that of its cell of side r/2 (ComputeSurfaceCellPair, one
/// pass over the points, normals toward `viewpoint_W`). A small cell with at least min_neighbors
/// points (counting the stride) is salient when |n_r . n_{r/2}| >= min_normal_agreement (DoN) and
/// n_r . (-g) >= min_gravity_alignment (DoNG); each large cell offers its salient small cell
/// nearest its centroid, and max_seeds of those centroids are picked by farthest-point sampling
/// (first pick from random_seed; at least min_separation_m apart when it is > 0). max_candidates is
/// not used. Deterministic; O(points + seeds x cells).
/// @throws std::invalid_argument for bad options, as EvaluateSaliency.
std::vector<Eigen::Vector3d> SalientCellSeeds(const PointCloud& cloud,
                                              const SalientSeedOptions& options,
                                              const Eigen::Vector3d& viewpoint_W);

}  // namespace foothold
