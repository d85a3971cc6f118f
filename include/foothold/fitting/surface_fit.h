// Fitting a surface (the shape and pose of a patch, without its boundary) to a point
// neighborhood: paper Sec. II-A and the original's patchfit steps 1-5, 7.
//
//  1. Clean and subsample the points (FitOptions: drop_non_finite, max_points).
//  2. Plane by linear least squares: the centroid m and the eigenvector of the smallest
//     eigenvalue of the scatter matrix, oriented toward the viewpoint. Degenerate sets (too few,
//     coincident or collinear points) end here with a status. Everything after works in this
//     plane's frame P (origin m, z the normal, x the main in-plane axis), which keeps the
//     parameters O(1) and the rotations near the identity.
//  3. Initial curvatures and principal axes from a linear least-squares height field
//     z = (A x^2 + 2 B xy + C y^2)/2 + D x + E y + F in P (the in-plane axes of the curvature,
//     which the points' own second moments need not share: a round neighborhood of an elliptic
//     paraboloid has isotropic moments).
//  4. The general paraboloid by Levenberg-Marquardt on the algebraic residual of
//     quadric_model.h, with (kx, ky, r, c) or, with constrain_apex, (kx, ky, r, t), c = m + t n.
//     When kx = ky the spin about z is a gauge: Marquardt's damping keeps it at its initial
//     value and the classification canonicalises it.
//  5. Classification by curvature_tolerance (FitOptions) and a refit of the constrained model of
//     the chosen type (kx = 0; kx = ky; k = 0), so the returned parameters are the least-squares
//     optimum for that type. Canonical form: |kx| <= |ky|; the local z points to the viewpoint's
//     side; for plane, circular paraboloid and sphere the spin is the minimal rotation taking the
//     world z axis to the normal; otherwise of the two frames R and R Rz(pi) the one with the
//     smaller rotation angle.
//  6. For kAuto, kSphere, kCylinder: an upright hemisphere, parameters (k, c) with the model's
//     normal fixed to the plane normal (its apex c slides on the sphere: 4 = the sphere's degrees
//     of freedom), afterwards re-anchored at the sphere point nearest the centroid, with the local
//     z axis from the centre through it; and a circular half-cylinder (k, r, t), apex on the
//     line m + t n, its axis along local x. kAuto's rule: see FitOptions::non_paraboloid_factor.
//  7. The covariance of the returned parameters (below).
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include <Eigen/Core>

#include "foothold/fitting/fit_options.h"
#include "foothold/fitting/levenberg_marquardt.h"
#include "foothold/geometry/pose.h"
#include "foothold/patch/patch.h"

namespace foothold {

enum class FitStatus {
  /// Every solve met a tolerance test.
  kConverged,
  /// The last solve used max_iterations steps; the surface is the best point reached.
  kMaxIterations,
  /// Fewer points (after cleaning) than the chosen models need: p + 1 for p parameters, i.e. 4
  /// for a plane, 5 sphere, 6 cylinder, 7 (8 without constrain_apex: 9) paraboloid, kAuto 7 (9).
  kTooFewPoints,
  /// See FitOptions::coincident_tolerance_m.
  kCoincidentPoints,
  /// See FitOptions::collinear_tolerance.
  kCollinearPoints,
  /// A point had a non-finite coordinate and FitOptions::drop_non_finite was false.
  kNonFinitePoints,
  /// The solver met a non-finite cost or produced a non-finite surface.
  kNumericalFailure,
};
/// The number of FitStatus values.
inline constexpr std::size_t kFitStatusCount = 7;

/// "converged", "max_iterations", "too_few_points", "coincident_points", "collinear_points",
/// "non_finite_points" or "numerical_failure".
std::string_view ToString(FitStatus status);

/// Index of each parameter in SurfaceFit::covariance.
enum CovarianceIndex : int {
  kCovKx = 0,
  kCovKy = 1,
  kCovThetaX = 2,
  kCovThetaY = 3,
  kCovThetaZ = 4,
  kCovCx = 5,
  kCovCy = 6,
  kCovCz = 7,
};

struct SurfaceFit {
  FitStatus status = FitStatus::kTooFewPoints;
  /// Whether surface, k and X_WL hold a fitted surface (kConverged or kMaxIterations).
  bool HasSurface() const {
    return status == FitStatus::kConverged || status == FitStatus::kMaxIterations;
  }

  SurfaceType surface = SurfaceType::kPlane;
  /// Principal curvatures (1/m) as in Patch: (k, k) for a sphere, (0, k) for a cylinder.
  Eigen::Vector2d k = Eigen::Vector2d::Zero();
  /// The local frame: apex and normal (local z) in the world.
  Pose X_WL;

  /// The covariance of the fitted parameters, as a local perturbation of the returned surface:
  /// (dkx, dky, dtheta, dc_L), where the perturbed surface has curvatures k + dk, rotation
  /// R_WL Exp(dtheta) (rad) and apex c_W + R_WL dc_L (m): so entries 2, 3 are the tilt of the
  /// normal about local x and y, entry 7 the apex height along the normal. It is
  /// Cov = s^2 M (J^T J)^-1 M^T with J the residual Jacobian of the final solve's own parameters
  /// a, M = d(dk, dtheta, dc_L)/da (the canonicalisation included), s^2 = SSR / (n - p) (robust
  /// losses: Huber's sandwich factor [sum psi^2 / (n - p)] / [sum psi' / n]^2). Directions the
  /// parameters do not move (a fixed curvature, the in-plane apex position under constrain_apex,
  /// the spin of a plane) have zero variance; the sphere's and cylinder's apex moves with the
  /// re-anchoring. Zero when has_covariance is false.
  /// Accuracy (tests/fitting/covariance_test.cpp, Monte Carlo): within 5% for curvatures, tilt and
  /// apex height of paraboloids and planes, within 30% for spheres and cylinders (depth noise on
  /// their steep flanks is not homoscedastic). Without constrain_apex the tilt and the in-plane
  /// apex entries are overstated up to ~1000 times: sliding the apex along the surface while
  /// tilting changes the residuals only through small higher-order terms, so the linearisation
  /// is nearly singular there while the cost is not flat; the other entries stay accurate.
  Eigen::Matrix<double, 8, 8> covariance = Eigen::Matrix<double, 8, 8>::Zero();
  /// False when n <= p or J^T J is singular.
  bool has_covariance = false;

  /// Levenberg-Marquardt steps over all solves, and the last solve's summary.
  int iterations = 0;
  LmSummary last_solve;
  /// The returned model's cost (1/2) sum rho(f_i^2) (m^2, f the algebraic residual).
  double final_cost = 0.0;
  /// RMS of the first-order point-to-surface distances (m) of the returned surface.
  double rms_distance_m = 0.0;
  /// Residual standard errors sqrt(sum d^2 / (n - p)) (m) of the candidates kAuto compared
  /// (NaN for a candidate that was not fitted).
  double paraboloid_error_m = 0.0;
  double sphere_error_m = 0.0;
  double cylinder_error_m = 0.0;
  /// The robust loss scale used (m of distance; 0 without a robust loss).
  double robust_scale_m = 0.0;

  /// Points used (after cleaning and subsampling) and non-finite points dropped.
  int num_points = 0;
  int num_dropped = 0;
};

/// Fits a surface to `points_W` (m, world frame) as described above. Degenerate input and
/// solver failures are statuses, never exceptions.
/// @throws std::invalid_argument if `options` is invalid (FitOptions::Validate).
SurfaceFit FitSurface(std::span<const Eigen::Vector3d> points_W, const FitOptions& options = {});

}  // namespace foothold
