#include "foothold/fitting/patch_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "foothold/fitting/boundary_fit.h"
#include "foothold/fitting/coverage.h"
#include "foothold/patch/distance.h"

namespace foothold {
namespace {

// The boundary each surface type takes (patch.h), planes by choice.
BoundaryType BoundaryFor(SurfaceType surface, BoundaryType plane_boundary) {
  switch (surface) {
    case SurfaceType::kPlane:
      return plane_boundary;
    case SurfaceType::kEllipticParaboloid:
    case SurfaceType::kHyperbolicParaboloid:
      return BoundaryType::kEllipse;
    case SurfaceType::kCylindricParaboloid:
    case SurfaceType::kCylinder:
      return BoundaryType::kRectangle;
    case SurfaceType::kCircularParaboloid:
    case SurfaceType::kSphere:
      return BoundaryType::kCircle;
  }
  return BoundaryType::kCircle;
}

void Reject(PatchFit* fit, PatchRejection rejection, double value, double threshold,
            const std::string& message) {
  fit->rejection = rejection;
  fit->rejected_value = value;
  fit->rejected_threshold = threshold;
  fit->message = message;
}

// Six significant digits: a message, not a serialisation.
std::string Short(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

// "<what> <value> <relation> <option> <threshold>", e.g. "coverage 0.62 < min_coverage 0.75".
std::string Describe(std::string_view what, double value, std::string_view relation,
                     std::string_view option, double threshold) {
  return std::string(what) + " " + Short(value) + " " + std::string(relation) + " " +
         std::string(option) + " " + Short(threshold);
}

}  // namespace

std::string_view ToString(PatchRejection rejection) {
  switch (rejection) {
    case PatchRejection::kNone:
      return "none";
    case PatchRejection::kSurfaceFit:
      return "surface_fit";
    case PatchRejection::kBoundaryFit:
      return "boundary_fit";
    case PatchRejection::kTooFewPoints:
      return "too_few_points";
    case PatchRejection::kCurvatureBounds:
      return "curvature_bounds";
    case PatchRejection::kCurvatureExtent:
      return "curvature_extent";
    case PatchRejection::kResidual:
      return "residual";
    case PatchRejection::kCoverage:
      return "coverage";
  }
  return "unknown";
}

PatchFit FitPatch(std::span<const Eigen::Vector3d> points_W, const FitOptions& options) {
  options.Validate();
  PatchFit fit;
  // The boundary and the validation use every finite point (not a max_points subsample): the
  // input itself when all are finite, else a finite copy.
  std::vector<Eigen::Vector3d> finite;
  std::span<const Eigen::Vector3d> points = points_W;
  if (!std::all_of(points_W.begin(), points_W.end(),
                   [](const Eigen::Vector3d& p) { return p.allFinite(); })) {
    finite.reserve(points_W.size());
    for (const Eigen::Vector3d& p : points_W) {
      if (p.allFinite()) finite.push_back(p);
    }
    points = finite;
  }
  const int n = static_cast<int>(points.size());

  // 1. points
  if (n < options.min_points) {
    fit.surface.status = FitStatus::kTooFewPoints;
    fit.surface.num_points = n;
    fit.surface.num_dropped = static_cast<int>(points_W.size()) - n;
    Reject(&fit, PatchRejection::kTooFewPoints, n, options.min_points,
           Describe("points", n, "<", "min_points", options.min_points));
    return fit;
  }

  fit.surface = FitSurface(points_W, options);
  const SurfaceFit& s = fit.surface;
  if (!s.HasSurface()) {
    Reject(&fit, PatchRejection::kSurfaceFit, std::numeric_limits<double>::quiet_NaN(),
           std::numeric_limits<double>::quiet_NaN(),
           "surface fit: " + std::string(ToString(s.status)));
    return fit;
  }

  // 2. curvature bounds, on the principal curvatures (a cylinder's are 0 and k).
  const double k_low = std::min(s.k.x(), s.k.y());
  const double k_high = std::max(s.k.x(), s.k.y());
  if (k_low < options.min_curvature) {
    Reject(&fit, PatchRejection::kCurvatureBounds, k_low, options.min_curvature,
           Describe("curvature", k_low, "<", "min_curvature", options.min_curvature));
    return fit;
  }
  if (k_high > options.max_curvature) {
    Reject(&fit, PatchRejection::kCurvatureBounds, k_high, options.max_curvature,
           Describe("curvature", k_high, ">", "max_curvature", options.max_curvature));
    return fit;
  }

  // The boundary; FitBoundary throws on points it cannot bound (too few or collinear in L, a
  // quad's hull under 4 vertices), which for FitPatch is a rejection, not an error.
  try {
    const BoundaryFit b =
        FitBoundary(s.surface, s.k, s.X_WL, BoundaryFor(s.surface, options.plane_boundary), points,
                    options.boundary_coverage_probability);
    fit.patch.emplace(s.surface, s.k, b.boundary, b.X_WL);
  } catch (const std::invalid_argument& e) {
    Reject(&fit, PatchRejection::kBoundaryFit, std::numeric_limits<double>::quiet_NaN(),
           std::numeric_limits<double>::quiet_NaN(), std::string("boundary fit: ") + e.what());
    return fit;
  }
  const Patch& patch = *fit.patch;

  // 3. curvature extent
  fit.curvature_extent =
      std::max(std::abs(s.k.x()), std::abs(s.k.y())) * patch.boundary().CircumscribedRadius();
  if (fit.curvature_extent > options.max_curvature_extent) {
    Reject(&fit, PatchRejection::kCurvatureExtent, fit.curvature_extent,
           options.max_curvature_extent,
           Describe("curvature extent", fit.curvature_extent, ">", "max_curvature_extent",
                    options.max_curvature_extent));
    return fit;
  }

  // 4. residual
  fit.rms_distance_m = RmsDistance(patch, points);
  if (!(fit.rms_distance_m <= options.max_residual_m)) {
    Reject(&fit, PatchRejection::kResidual, fit.rms_distance_m, options.max_residual_m,
           Describe("residual", fit.rms_distance_m, ">", "max_residual_m", options.max_residual_m));
    return fit;
  }

  // 5. coverage
  fit.coverage = Coverage(patch, points, options.coverage);
  if (!(fit.coverage >= options.min_coverage)) {
    Reject(&fit, PatchRejection::kCoverage, fit.coverage, options.min_coverage,
           Describe("coverage", fit.coverage, "<", "min_coverage", options.min_coverage));
    return fit;
  }

  fit.rejection = PatchRejection::kNone;
  fit.message = "accepted";
  return fit;
}

}  // namespace foothold
