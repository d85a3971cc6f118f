// The returned form of a solved surface (surface_fit.h, step 5): world frame, the sphere
// re-anchored, the discrete canonical choices, the patch type and its curvatures.
#pragma once

#include <Eigen/Core>

#include "foothold/fitting/fit_options.h"
#include "foothold/fitting/quadric_model.h"
#include "foothold/patch/patch.h"
#include "point_preparation.h"
#include "surface_models.h"

namespace foothold::internal {

struct Decisions {
  bool flip = false;       // rotate by pi about local x and negate k (a symmetry of f = 0)
  bool swap = false;       // post-multiply by QuarterTurn() and swap kx, ky
  bool half_turn = false;  // post-multiply by Rz(pi)
};

struct FinalSurface {
  SurfaceType surface = SurfaceType::kPlane;
  Eigen::Vector2d k = Eigen::Vector2d::Zero();
  Eigen::Matrix3d R_WL = Eigen::Matrix3d::Identity();
  Eigen::Vector3d c_W = Eigen::Vector3d::Zero();
};

/// The discrete choices at the solution b: flip when the local z points away from the viewpoint,
/// swap when |kx| > |ky| (general paraboloid), half turn when R Rz(pi) has the smaller angle.
Decisions Decide(Model model, const QuadricVector& b, const PreparedPoints& prep,
                 const FitOptions& options);

/// The surface of `model` at b with the decisions `d` (held fixed, so that this is a smooth
/// function of b for the covariance's differences). Plane, circular paraboloid and sphere get
/// the minimal rotation from the world z axis to their normal.
FinalSurface Finalize(Model model, const QuadricVector& b, const Decisions& d,
                      const PreparedPoints& prep);

/// Whether Patch accepts the curvatures for the type (a curvature the constraints drove to zero
/// is not).
bool IsValidSurface(const FinalSurface& s);

/// (dk, dtheta, dc_L) of `s` relative to `nominal` (SurfaceFit::covariance's coordinates).
Eigen::Matrix<double, 8, 1> Tangent(const FinalSurface& s, const FinalSurface& nominal);

}  // namespace foothold::internal
