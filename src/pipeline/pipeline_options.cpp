#include "foothold/pipeline/pipeline_options.h"

#include <cmath>
#include <string>

#include "foothold/common/error.h"

namespace foothold {

std::string_view ToString(SeedMethod method) {
  switch (method) {
    case SeedMethod::kSpread:
      return "spread";
    case SeedMethod::kSalient:
      return "salient";
  }
  return "unknown";
}

SeedMethod SeedMethodFromString(std::string_view name, std::string_view field) {
  if (name == "spread") return SeedMethod::kSpread;
  if (name == "salient") return SeedMethod::kSalient;
  ThrowInvalid(field, name, "must be \"spread\" or \"salient\"");
}

FitOptions DefaultPipelineFitOptions() {
  FitOptions fit;
  fit.max_points = kDefaultPipelineMaxPoints;
  return fit;
}

void PipelineOptions::Validate() const {
  for (std::size_t i = 0; i < seed_points_W.size(); ++i) {
    RequireValue(seed_points_W[i].allFinite(), "seed_points[" + std::to_string(i) + "]",
                 seed_points_W[i].transpose(), "must be finite (m)");
  }
  RequireValue(spread_candidates >= 1, "spread_candidates", spread_candidates, "must be >= 1");
  RequireValue(std::isfinite(salient_normal_radius_m) && salient_normal_radius_m > 0.0,
               "salient_normal_radius_m", salient_normal_radius_m,
               "must be a finite length > 0 (m)");
  RequireValue(std::isfinite(radius_m) && radius_m >= 0.0, "radius_m", radius_m,
               "must be a finite length >= 0 (m; 0: from the foot)");
  fit.Validate();
  if (viewpoint_W.has_value()) {
    RequireValue(viewpoint_W->allFinite(), "viewpoint", viewpoint_W->transpose(),
                 "must be finite (m)");
  }
  RequireValue(up_W.allFinite() && up_W.norm() > 0.0, "up", up_W.transpose(),
               "must be a finite nonzero vector");
  RequireValue(max_slope_deg > 0.0 && max_slope_deg <= 90.0, "max_slope_deg", max_slope_deg,
               "must be in (0, 90] (degrees)");
  if (heading_W.has_value()) {
    RequireValue(heading_W->allFinite() && heading_W->norm() > 0.0, "heading",
                 heading_W->transpose(), "must be a finite nonzero vector");
  }
  RequireValue(std::isfinite(contact_tolerance_m) && contact_tolerance_m > 0.0,
               "contact_tolerance_m", contact_tolerance_m, "must be a finite length > 0 (m)");
  RequireValue(std::isfinite(residual_threshold_m) && residual_threshold_m >= 0.0,
               "residual_threshold_m", residual_threshold_m, "must be a finite length >= 0 (m)");
  RequireValue(std::isfinite(residual_reach_m) && residual_reach_m > 0.0, "residual_reach_m",
               residual_reach_m, "must be a finite length > 0 (m)");
  score.Validate();
  RequireValue(std::isfinite(cell_size_m) && cell_size_m >= 0.0, "cell_size_m", cell_size_m,
               "must be a finite length >= 0 (m; 0: the neighborhood radius)");
  RequireValue(threads >= 0, "threads", threads, "must be >= 0 (0: all cores)");
}

}  // namespace foothold
