#include "foothold/mapping/mapper_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "foothold/common/error.h"

namespace foothold {

void MapperOptions::Validate() const {
  try {
    pipeline.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("pipeline.") + e.what());
  }
  RequireValue(pipeline.seed_points_W.empty(), "pipeline.seed_points_W.size()",
               pipeline.seed_points_W.size(), "must be 0 (each frame picks its own seeds)");
  RequireValue(!pipeline.viewpoint_W.has_value(), "pipeline.viewpoint_W", "given",
               "must be absent (each frame's normals point to its own sensor)");
  RequireValue(region_radius_m > 0.0 && !std::isnan(region_radius_m), "region_radius_m",
               region_radius_m, "must be > 0 (m; infinity keeps every foothold)");
  RequireValue(same_surface_angle_deg > 0.0 && same_surface_angle_deg < 90.0,
               "same_surface_angle_deg", same_surface_angle_deg, "must be in (0, 90) (degrees)");
  RequireValue(std::isfinite(surface_sigmas) && surface_sigmas > 0.0, "surface_sigmas",
               surface_sigmas, "must be finite and > 0");
  RequireValue(std::isfinite(pose_error_m) && pose_error_m >= 0.0, "pose_error_m", pose_error_m,
               "must be finite and >= 0 (m)");
  RequireValue(pose_error_deg >= 0.0 && pose_error_deg <= 10.0, "pose_error_deg", pose_error_deg,
               "must be in [0, 10] (degrees)");
  RequireValue(std::isfinite(merge_distance_m) && merge_distance_m >= 0.0, "merge_distance_m",
               merge_distance_m, "must be finite and >= 0 (m; 0: half the cell size)");
  RequireValue(min_seen_points >= 1, "min_seen_points", min_seen_points, "must be >= 1");
  RequireValue(min_consistent_share >= 0.0 && min_consistent_share < 1.0, "min_consistent_share",
               min_consistent_share, "must be in [0, 1)");
  RequireValue(max_judge_points >= 1, "max_judge_points", max_judge_points, "must be >= 1");
}

}  // namespace foothold
