// Options of the patch fit (FitSurface, FitPatch): what to fit, how to treat the input, when the
// solver stops. Every tolerance is documented by the inequality it tests. Validate() throws on
// an option out of range; the fits call it first.
#pragma once

#include <limits>
#include <string_view>

#include <Eigen/Core>

#include "foothold/fitting/boundary_fit.h"
#include "foothold/fitting/coverage.h"
#include "foothold/fitting/robust_loss.h"
#include "foothold/patch/boundary.h"

namespace foothold {

/// Which surface a fit may return.
enum class SurfaceChoice {
  /// The paraboloid family, a sphere and a cylinder; a sphere or cylinder only when it fits
  /// clearly better (FitOptions::non_paraboloid_factor).
  kAuto,
  /// A plane only.
  kPlane,
  /// The general paraboloid, classified by FitOptions::curvature_tolerance into a plane or a
  /// cylindric, circular, elliptic or hyperbolic paraboloid.
  kParaboloid,
  /// An upright hemisphere only.
  kSphere,
  /// A circular half-cylinder only.
  kCylinder,
};

/// "auto", "plane", "paraboloid", "sphere" or "cylinder".
std::string_view ToString(SurfaceChoice choice);
/// @throws std::invalid_argument naming `field` for an unknown name.
SurfaceChoice SurfaceChoiceFromString(std::string_view name, std::string_view field = "surface");

struct FitOptions {
  // ---- The surface model ----

  /// Which surfaces to consider.
  SurfaceChoice surface = SurfaceChoice::kAuto;

  /// ktol (1/m), >= 0, and z = curvature_significance, >= 0: the general paraboloid's
  /// curvatures (kx, ky) are simplified, in order,
  ///  1. plane        if kx and ky are both "zero",
  ///  2. cylindric    if the one of smaller magnitude is "zero" (it is set to 0),
  ///     circular     if kx - ky is "zero" (both set to their mean);
  ///     when both tests of step 2 pass, the one that changes the curvatures less wins
  ///     (min(|kx|, |ky|) against |kx - ky| / 2),
  ///  3. elliptic or hyperbolic otherwise, by the sign of kx ky,
  /// where a curvature (or difference) c with standard deviation sigma_c (from the fit's
  /// covariance) is "zero" when |c| <= max(ktol, z sigma_c).
  /// The comparisons are absolute (1/m), not relative to |k|: each simplification changes the
  /// surface height by at most max(ktol, z sigma) r^2 / 2 over a patch of radius r, whatever the
  /// curvature (a relative test would let a strongly curved patch lose a large absolute
  /// difference). No fixed ktol suits every neighborhood: on a 10 cm patch with 2.4 mm noise a
  /// plane's fitted curvatures have sigma ~0.35 1/m at 50 points and ~0.07 at 500, so MATLAB's
  /// ktol = 0.1 alone curves two thirds of such planes at 500 points (all at 50), and the C++'s
  /// ktol = 1 alone flattens half of the k = 1 1/m surfaces that 500 points resolve clearly.
  /// The significance test (z = 3: a plane stays a plane in ~97-99% of fits) adapts to the
  /// points and noise;
  /// ktol = 0.1 1/m (a 10 m radius) is the floor below which a curvature is called flat however
  /// precise the data: see tests/fitting/classification_test.cpp.
  double curvature_tolerance = 0.1;
  double curvature_significance = 3.0;

  /// Constrain the paraboloid's (and cylinder's) apex to the line through the centroid of the
  /// points along the plane-fit normal (the original's "ccon"): 6 paraboloid parameters instead
  /// of 8. Without it the apex of a nearly flat patch is poorly determined (it can slide a long
  /// way along the surface).
  bool constrain_apex = true;

  /// kAuto takes a sphere or cylinder instead of the paraboloid only when its residual standard
  /// error s = sqrt(sum d_i^2 / (n - p)) (d_i the first-order point distance, p the number of
  /// fitted parameters) satisfies s_other <= non_paraboloid_factor * s_paraboloid; between a
  /// sphere and a cylinder that both qualify, the smaller s wins; a noise-free paraboloid (s at
  /// rounding level) stays one (s_other must also be 1e-9 m lower). In (0, 1]. With 1, the extra
  /// freedom of a sphere or cylinder wins on noise (60% of noisy 50-point planes come out round);
  /// 0.9 keeps every plane and paraboloid tested, and takes a sphere or cylinder once its cap is
  /// big enough to tell (10 cm patches, 2.4 mm noise: |k| r = 0.95 always, 0.8 in 15%, 0.5
  /// never; a circular paraboloid fits those as well): tests/fitting/auto_choice_test.cpp.
  double non_paraboloid_factor = 0.9;

  /// The sensor position (m, world frame). The fitted local z axis (the patch normal) points to
  /// the side of the patch where the viewpoint is; the curvature signs follow from it.
  Eigen::Vector3d viewpoint_W = Eigen::Vector3d::Zero();

  // ---- Robustness ----

  /// The loss on the residuals (see robust_loss.h). With a robust loss the fit first solves plain
  /// least squares, then re-solves from there with the loss.
  RobustLoss robust_loss = RobustLoss::kNone;
  /// The loss scale b (m of distance), >= 0. 0: automatic, b = c sigma with sigma =
  /// 1.4826 median |d_i| of the plain fit's first-order distances and c = 1.345 (Huber) or
  /// 2.385 (Cauchy), the constants that give 95% efficiency on Gaussian noise.
  double robust_scale_m = 0.0;

  // ---- The input ----

  /// At most this many points are used, >= 0 (0: all). Larger inputs are subsampled
  /// deterministically: point floor(i n / max_points) for i = 0 .. max_points - 1.
  int max_points = 0;
  /// Drop points with a non-finite coordinate (true), or fail with kNonFinitePoints (false).
  bool drop_non_finite = true;
  /// The points coincide (kCoincidentPoints) when sqrt(lambda_max / n) <= coincident_tolerance_m,
  /// lambda_max the largest eigenvalue of the scatter matrix sum (p - m)(p - m)^T (m^2): the RMS
  /// spread along the main axis is under this length (m). >= 0.
  double coincident_tolerance_m = 1e-6;
  /// The points are collinear (kCollinearPoints) when sqrt(lambda_mid / lambda_max) <=
  /// collinear_tolerance: their RMS width across the main axis is under this fraction of their
  /// RMS length along it. In [0, 1).
  double collinear_tolerance = 1e-3;

  // ---- The solver (each fit is a Levenberg-Marquardt solve, levenberg_marquardt.h) ----

  /// Steps per solve, >= 1.
  int max_iterations = 100;
  /// A solve stops after an accepted step with F_old - F_new <= function_tolerance F_old (F the
  /// cost). >= 0. The default 1e-6 (the original used 1e-3) leaves a parameter error well under
  /// 1% of its standard deviation (tests/fitting/surface_fit_test.cpp) for one or two more steps.
  double function_tolerance = 1e-6;
  /// A solve stops when the step |delta| <= parameter_tolerance (|a| + parameter_tolerance). >= 0.
  double parameter_tolerance = 1e-8;
  /// A solve stops when every gradient entry |dF/da_i| <= gradient_tolerance (F in m^2, a in
  /// 1/m, rad and m). >= 0.
  double gradient_tolerance = 1e-10;

  // ---- The patch (FitPatch, patch_fit.h) ----

  /// The boundary of a plane patch (the other surfaces' boundaries are fixed: patch.h). A circle,
  /// as on the paper's planar footholds (Sec. V); the pipeline's default is an ellipse
  /// (kDefaultPipelinePlaneBoundary, pipeline_options.h).
  BoundaryType plane_boundary = BoundaryType::kCircle;
  /// The boundary fit's coverage probability (boundary_fit.h), in (0, 1].
  double boundary_coverage_probability = kDefaultCoverageProbability;

  // Validation, each test separate, in this order (the first that fails rejects the patch):
  /// 1. points: n >= min_points (after cleaning and subsampling), >= 1. The original's 10.
  int min_points = 10;
  /// 2. curvature bounds: min_curvature <= kx, ky <= max_curvature (1/m; the signed principal
  ///    curvatures, negative convex). Off by default; the original's map code used
  ///    [-12.06, 17.46] (human-trail statistics).
  double min_curvature = -std::numeric_limits<double>::infinity();
  double max_curvature = std::numeric_limits<double>::infinity();
  /// 3. curvature extent: max(|kx|, |ky|) r <= max_curvature_extent, r the boundary's
  ///    circumscribed radius (m): the slope at the rim of a paraboloid. MATLAB's
  ///    |k| <= 1.5 / r_neighborhood with the neighborhood radius replaced by the patch's own
  ///    size. > 0 (inf: off).
  double max_curvature_extent = 1.5;
  /// 4. residual: the RMS exact point-to-surface distance (patch/distance.h) <= max_residual_m
  ///    (m), > 0. The original's map code's 0.01.
  double max_residual_m = 0.01;
  /// 5. coverage: Coverage(patch, points, coverage) >= min_coverage, in [0, 1]. The original's
  ///    0.75 with 50 cells.
  double min_coverage = 0.75;
  CoverageOptions coverage;

  /// @throws std::invalid_argument naming the option, its value and the rule it breaks.
  void Validate() const;
};

}  // namespace foothold
