// Fitting a whole patch to a point neighborhood and validating it (paper Sec. II-A; the
// original's patchfit, then its residual, coverage and curvature tests).
//
//  1. FitSurface (surface_fit.h): type, curvatures, pose, covariance.
//  2. FitBoundary (boundary_fit.h): the boundary for that type (FitOptions::plane_boundary for a
//     plane), which may recentre the apex in the local xy plane and spin the frame about z.
//  3. The Patch, then the validation tests of FitOptions in order: points, curvature bounds,
//     curvature extent, residual (RMS exact distance, patch/distance.h), coverage
//     (fitting/coverage.h). The first test that fails rejects the patch and names itself with
//     its value and threshold; the tests after it are not run (their values stay NaN).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "foothold/fitting/fit_options.h"
#include "foothold/fitting/surface_fit.h"
#include "foothold/patch/patch.h"

namespace foothold {

/// Why a patch was not accepted.
enum class PatchRejection {
  kNone,             ///< Accepted.
  kSurfaceFit,       ///< FitSurface gave no surface (SurfaceFit::status says why).
  kBoundaryFit,      ///< No boundary could be fitted (e.g. the points are collinear in L).
  kTooFewPoints,     ///< Fewer than FitOptions::min_points.
  kCurvatureBounds,  ///< A curvature outside [min_curvature, max_curvature].
  kCurvatureExtent,  ///< max |k| r above max_curvature_extent.
  kResidual,         ///< RMS distance above max_residual_m.
  kCoverage,         ///< Coverage below min_coverage.
};
/// The number of PatchRejection values.
inline constexpr std::size_t kPatchRejectionCount = 8;

/// "none", "surface_fit", "boundary_fit", "too_few_points", "curvature_bounds",
/// "curvature_extent", "residual" or "coverage".
std::string_view ToString(PatchRejection rejection);

struct PatchFit {
  /// The surface fit (always run).
  SurfaceFit surface;
  /// The patch, once the boundary is fitted (also when a later test rejects it, for
  /// inspection); empty for kSurfaceFit and kBoundaryFit.
  std::optional<Patch> patch;

  PatchRejection rejection = PatchRejection::kSurfaceFit;
  bool accepted() const { return rejection == PatchRejection::kNone; }
  /// The failing test's value and threshold (NaN when accepted or for kSurfaceFit), and a
  /// message such as "coverage 0.62 < min_coverage 0.75".
  double rejected_value = std::numeric_limits<double>::quiet_NaN();
  double rejected_threshold = std::numeric_limits<double>::quiet_NaN();
  std::string message;

  /// The validation values measured (NaN for a test not reached).
  double rms_distance_m = std::numeric_limits<double>::quiet_NaN();    ///< exact, RMS (m)
  double coverage = std::numeric_limits<double>::quiet_NaN();          ///< in [0, 1]
  double curvature_extent = std::numeric_limits<double>::quiet_NaN();  ///< max |k| r
};

/// Fits and validates a patch for `points_W` (m, world frame). Degenerate input, a failed fit
/// and a failed test are results, never exceptions.
/// @throws std::invalid_argument if `options` is invalid (FitOptions::Validate).
PatchFit FitPatch(std::span<const Eigen::Vector3d> points_W, const FitOptions& options = {});

}  // namespace foothold
