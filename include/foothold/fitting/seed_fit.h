// Fitting patches at many seeds of one cloud: for each seed point c, the neighborhood N(c, r)
// (neighborhood.h) is gathered and FitPatch (patch_fit.h) fits and validates a patch to it.
// This is the first stage of the pipeline and what `foothold fit` runs.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"
#include "foothold/fitting/fit_options.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/fitting/patch_fit.h"

namespace foothold {

/// The fit at one seed.
struct SeedFit {
  /// The seed (m, cloud frame W): the neighborhood's centre.
  Eigen::Vector3d seed_W = Eigen::Vector3d::Zero();
  /// The number of valid cloud points in N(seed_W, radius_m), before FitOptions::max_points
  /// (estimated with NeighborhoodSample::kImageLattice: NeighborhoodIndex::RadiusSample).
  std::size_t num_points = 0;
  /// The fit and its validation.
  PatchFit fit;
};

/// Which of a neighborhood's points SeedFitOptions::neighborhood_max_points keeps.
enum class NeighborhoodSample {
  /// The whole neighborhood is gathered and its points floor(i n / m), i = 0 .. m - 1, in index
  /// order are kept (the default).
  kIndexOrder,
  /// NeighborhoodIndex::RadiusSample: on an image window only the points at a lattice of the
  /// window's pixels are kept (every s-th row and column; only those rows are read), and
  /// floor(i L / m) of its L hits; on a k-d tree the same as kIndexOrder. The fit stage reads a
  /// fraction of each window (on the scene at 300 seeds it costs 9-18% less), the sample is even
  /// over the image, and SeedFit::num_points is then an estimate (RadiusSample).
  kImageLattice,
};

/// "index_order" or "image_lattice".
std::string_view ToString(NeighborhoodSample sample);
/// @throws std::invalid_argument naming `field` for an unknown name.
NeighborhoodSample NeighborhoodSampleFromString(std::string_view name,
                                                std::string_view field = "neighborhood_sample");

/// How FitAtSeeds runs.
struct SeedFitOptions {
  /// The neighborhood radius r (m), finite and > 0.
  double radius_m = 0.123;
  /// The fit of each neighborhood. Its viewpoint_W is used as given (the caller sets it, e.g.
  /// from PointCloud::sensor_origin).
  FitOptions fit;
  /// At most this many neighborhood points go to FitPatch, >= 0 (0: all), the points
  /// floor(i n / m) for i = 0 .. m - 1 in index order, so that the boundary and the validation
  /// tests see only them too (FitOptions::max_points subsamples the surface fit alone). The
  /// exact residual and the coverage are linear in the points and dominate the cost of a dense
  /// neighborhood; the pipeline uses this.
  int neighborhood_max_points = 0;
  /// Which points neighborhood_max_points keeps.
  NeighborhoodSample neighborhood_sample = NeighborhoodSample::kIndexOrder;
  /// Worker threads, >= 0; 0: std::thread::hardware_concurrency(). Every seed is fitted on its
  /// own, so the result does not depend on the number of threads (bit for bit).
  int threads = 1;
};

/// The fit at one seed (m, cloud frame): N(seed_W, radius_m) gathered with `index` (built over
/// `cloud`), subsampled by neighborhood_max_points, and FitPatch, its coverage test told the
/// ball (CoverageOptions::ball_center_W = seed_W, ball_radius_m = radius_m, replacing the
/// options' own: coverage.h rules 7 and 8). options.threads is not used.
/// The caller validates: options as ValidateSeedFitOptions, a finite seed, the index's cloud.
SeedFit FitAtSeed(const PointCloud& cloud, const NeighborhoodIndex& index,
                  const Eigen::Vector3d& seed_W, const SeedFitOptions& options);

/// @throws std::invalid_argument naming the option for radius_m not finite and > 0, a negative
///     neighborhood_max_points or threads, or invalid fit options (FitOptions::Validate).
void ValidateSeedFitOptions(const SeedFitOptions& options);

/// The fit at each of `seeds_W` (m, cloud frame), in the order given. `index` must have been
/// built over `cloud`.
/// @throws std::invalid_argument if options are invalid (radius, threads, FitOptions::Validate),
///     a seed is not finite, or `index` was built over a cloud of a different size.
std::vector<SeedFit> FitAtSeeds(const PointCloud& cloud, const NeighborhoodIndex& index,
                                std::span<const Eigen::Vector3d> seeds_W,
                                const SeedFitOptions& options);

/// The fit of one patch to all valid points of `cloud` (`foothold fit --whole`); seed_W is the
/// centroid of the valid points (zero when there is none).
/// @throws std::invalid_argument if options.fit is invalid.
SeedFit FitWholeCloud(const PointCloud& cloud, const FitOptions& options);

}  // namespace foothold
