#include "foothold/pipeline/pipeline_options.h"

#include <cmath>
#include <string>

#include "common/enum_text.h"
#include "foothold/common/error.h"

namespace foothold {

std::string_view ToString(SeedMethod method) {
  switch (method) {
    case SeedMethod::kGround:
      return "ground";
    case SeedMethod::kDense:
      return "dense";
    case SeedMethod::kSpread:
      return "spread";
    case SeedMethod::kSalient:
      return "salient";
  }
  return "unknown";
}

SeedMethod SeedMethodFromString(std::string_view name, std::string_view field) {
  return internal::EnumFromText<SeedMethod>(
      name, static_cast<std::size_t>(SeedMethod::kSalient) + 1, field);
}

FitOptions DefaultPipelineFitOptions() {
  FitOptions fit;
  fit.max_points = kDefaultPipelineMaxPoints;
  fit.plane_boundary = kDefaultPipelinePlaneBoundary;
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
  if (up_W.has_value()) {
    RequireValue(up_W->allFinite() && up_W->norm() > 0.0, "up", up_W->transpose(),
                 "must be a finite nonzero vector (or auto)");
  }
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
  if (noise_floor_m.has_value()) {
    RequireValue(std::isfinite(*noise_floor_m) && *noise_floor_m >= 0.0, "noise_floor_m",
                 *noise_floor_m, "must be a finite length >= 0 (m)");
  }
  if (noise_quadratic_per_m.has_value()) {
    RequireValue(std::isfinite(*noise_quadratic_per_m) && *noise_quadratic_per_m >= 0.0,
                 "noise_quadratic_per_m", *noise_quadratic_per_m, "must be finite and >= 0 (1/m)");
  }
  RequireValue(std::isfinite(residual_sigmas) && residual_sigmas > 0.0, "residual_sigmas",
               residual_sigmas, "must be finite and > 0");
  RequireValue(std::isfinite(risk_sigmas) && risk_sigmas > 0.0, "risk_sigmas", risk_sigmas,
               "must be finite and > 0");
  RequireValue(std::isfinite(footprint_cell_m) && footprint_cell_m > 0.0, "footprint_cell_m",
               footprint_cell_m, "must be a finite length > 0 (m)");
  RequireValue(min_support_share >= 0.0 && min_support_share <= 1.0, "min_support_share",
               min_support_share, "must be in [0, 1]");
  RequireValue(std::isfinite(support_sigmas) && support_sigmas > 0.0, "support_sigmas",
               support_sigmas, "must be finite and > 0");
  RequireValue(std::isfinite(bump_sigmas) && bump_sigmas > 0.0, "bump_sigmas", bump_sigmas,
               "must be finite and > 0");
  RequireValue(max_bump_points >= 1, "max_bump_points", max_bump_points, "must be >= 1");
  RequireValue(std::isfinite(stable_residual_sigmas) && stable_residual_sigmas > 0.0,
               "stable_residual_sigmas", stable_residual_sigmas, "must be finite and > 0");
  score.Validate();
  RequireValue(std::isfinite(cell_size_m) && cell_size_m >= 0.0, "cell_size_m", cell_size_m,
               "must be a finite length >= 0 (m; 0: the neighborhood radius)");
  RequireValue(threads >= 0, "threads", threads, "must be >= 0 (0: all cores)");
}

}  // namespace foothold
