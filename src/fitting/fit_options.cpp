#include "foothold/fitting/fit_options.h"

#include <cmath>
#include <string>

#include "common/enum_text.h"
#include "foothold/common/error.h"

namespace foothold {
namespace {

// The message is only built on failure: Validate runs on every fit.
void RequireFiniteAtLeast(double value, double low, std::string_view field) {
  if (!(std::isfinite(value) && value >= low)) {
    ThrowInvalid(field, value, "must be finite and >= " + internal::ToText(low));
  }
}

}  // namespace

std::string_view ToString(SurfaceChoice choice) {
  switch (choice) {
    case SurfaceChoice::kAuto:
      return "auto";
    case SurfaceChoice::kPlane:
      return "plane";
    case SurfaceChoice::kParaboloid:
      return "paraboloid";
    case SurfaceChoice::kSphere:
      return "sphere";
    case SurfaceChoice::kCylinder:
      return "cylinder";
  }
  return "unknown";
}

SurfaceChoice SurfaceChoiceFromString(std::string_view name, std::string_view field) {
  return internal::EnumFromText<SurfaceChoice>(
      name, static_cast<std::size_t>(SurfaceChoice::kCylinder) + 1, field);
}

void FitOptions::Validate() const {
  RequireValue(static_cast<int>(surface) >= 0 && static_cast<int>(surface) <= 4,
               "FitOptions.surface", static_cast<int>(surface), "must be a SurfaceChoice");
  RequireValue(static_cast<int>(robust_loss) >= 0 && static_cast<int>(robust_loss) <= 2,
               "FitOptions.robust_loss", static_cast<int>(robust_loss), "must be a RobustLoss");
  RequireFiniteAtLeast(curvature_tolerance, 0.0, "FitOptions.curvature_tolerance");
  RequireFiniteAtLeast(curvature_significance, 0.0, "FitOptions.curvature_significance");
  RequireValue(std::isfinite(non_paraboloid_factor) && non_paraboloid_factor > 0.0 &&
                   non_paraboloid_factor <= 1.0,
               "FitOptions.non_paraboloid_factor", non_paraboloid_factor, "must be in (0, 1]");
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(viewpoint_W(i))) {
      ThrowInvalid("FitOptions.viewpoint_W[" + std::to_string(i) + "]", viewpoint_W(i),
                   "must be finite (m)");
    }
  }
  RequireFiniteAtLeast(robust_scale_m, 0.0, "FitOptions.robust_scale_m");
  RequireValue(max_points >= 0, "FitOptions.max_points", max_points, "must be >= 0 (0: all)");
  RequireFiniteAtLeast(coincident_tolerance_m, 0.0, "FitOptions.coincident_tolerance_m");
  RequireValue(
      std::isfinite(collinear_tolerance) && collinear_tolerance >= 0.0 && collinear_tolerance < 1.0,
      "FitOptions.collinear_tolerance", collinear_tolerance, "must be in [0, 1)");
  RequireValue(max_iterations >= 1, "FitOptions.max_iterations", max_iterations, "must be >= 1");
  RequireFiniteAtLeast(function_tolerance, 0.0, "FitOptions.function_tolerance");
  RequireFiniteAtLeast(parameter_tolerance, 0.0, "FitOptions.parameter_tolerance");
  RequireFiniteAtLeast(gradient_tolerance, 0.0, "FitOptions.gradient_tolerance");
  RequireValue(static_cast<int>(plane_boundary) >= 0 && static_cast<int>(plane_boundary) <= 3,
               "FitOptions.plane_boundary", static_cast<int>(plane_boundary),
               "must be a BoundaryType");
  RequireValue(boundary_coverage_probability > 0.0 && boundary_coverage_probability <= 1.0,
               "FitOptions.boundary_coverage_probability", boundary_coverage_probability,
               "must be in (0, 1]");
  RequireValue(min_points >= 1, "FitOptions.min_points", min_points, "must be >= 1");
  RequireValue(
      !std::isnan(min_curvature) && !std::isnan(max_curvature) && min_curvature <= max_curvature,
      "FitOptions.min_curvature", min_curvature, "must not be NaN and must be <= max_curvature");
  RequireValue(max_curvature_extent > 0.0, "FitOptions.max_curvature_extent", max_curvature_extent,
               "must be > 0 (infinity: off)");
  RequireValue(std::isfinite(max_residual_m) && max_residual_m > 0.0, "FitOptions.max_residual_m",
               max_residual_m, "must be finite and > 0 (m)");
  RequireValue(min_coverage >= 0.0 && min_coverage <= 1.0, "FitOptions.min_coverage", min_coverage,
               "must be in [0, 1]");
  RequireFiniteAtLeast(coverage.cell_size_m, 0.0, "FitOptions.coverage.cell_size_m");
  RequireValue(coverage.target_cells >= 1, "FitOptions.coverage.target_cells",
               coverage.target_cells, "must be >= 1");
  RequireFiniteAtLeast(coverage.inside_threshold, 0.0, "FitOptions.coverage.inside_threshold");
  RequireFiniteAtLeast(coverage.outside_threshold, 0.0, "FitOptions.coverage.outside_threshold");
  RequireValue(coverage.ball_center_W.allFinite(), "FitOptions.coverage.ball_center_W",
               coverage.ball_center_W.transpose(), "must be finite (m)");
  RequireValue(coverage.ball_radius_m >= 0.0, "FitOptions.coverage.ball_radius_m",
               coverage.ball_radius_m, "must be >= 0 (m; infinity: no ball)");
}

}  // namespace foothold
