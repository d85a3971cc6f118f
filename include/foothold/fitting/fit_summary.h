// What a fit at a seed records besides its patch: where it was, how many points it saw, the
// validation values and the surface fit's status (the fields of the fit JSON, fit_json.h).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "foothold/fitting/patch_fit.h"
#include "foothold/fitting/seed_fit.h"
#include "foothold/fitting/surface_fit.h"

namespace foothold {

struct FitSummary {
  Eigen::Vector3d seed_W = Eigen::Vector3d::Zero();  ///< The neighborhood's centre (m, W).
  std::size_t num_points = 0;                        ///< Valid cloud points in the neighborhood.
  /// The failing validation test (kNone when valid), its value and threshold (NaN when not
  /// measured) and message, as PatchFit has them.
  PatchRejection rejection = PatchRejection::kNone;
  double rejected_value = std::numeric_limits<double>::quiet_NaN();
  double rejected_threshold = std::numeric_limits<double>::quiet_NaN();
  std::string message;
  /// The validation values (NaN for a test not reached), as PatchFit has them.
  double rms_distance_m = std::numeric_limits<double>::quiet_NaN();
  double coverage = std::numeric_limits<double>::quiet_NaN();
  double curvature_extent = std::numeric_limits<double>::quiet_NaN();
  FitStatus status = FitStatus::kConverged;  ///< SurfaceFit::status
  int iterations = 0;                        ///< SurfaceFit::iterations
  /// SurfaceFit::covariance when SurfaceFit::has_covariance.
  std::optional<Eigen::Matrix<double, 8, 8>> covariance;

  bool accepted() const { return rejection == PatchRejection::kNone; }
};

/// The summary of `seed_fit`.
FitSummary SummarizeFit(const SeedFit& seed_fit);

}  // namespace foothold
