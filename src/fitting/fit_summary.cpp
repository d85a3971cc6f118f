#include "foothold/fitting/fit_summary.h"

namespace foothold {

FitSummary SummarizeFit(const SeedFit& seed_fit) {
  const PatchFit& fit = seed_fit.fit;
  FitSummary s;
  s.seed_W = seed_fit.seed_W;
  s.num_points = seed_fit.num_points;
  s.rejection = fit.rejection;
  s.rejected_value = fit.rejected_value;
  s.rejected_threshold = fit.rejected_threshold;
  s.message = fit.message;
  s.rms_distance_m = fit.rms_distance_m;
  s.coverage = fit.coverage;
  s.curvature_extent = fit.curvature_extent;
  s.status = fit.surface.status;
  s.iterations = fit.surface.iterations;
  if (fit.surface.has_covariance) s.covariance = fit.surface.covariance;
  return s;
}

}  // namespace foothold
