// Step 3 of the surface fit (surface_fit.h): initial curvatures and axes from a linear
// least-squares height field in the plane frame P.
#pragma once

#include <Eigen/Core>

#include "foothold/fitting/quadric_model.h"

namespace foothold::internal {

/// z = (A x^2 + 2 B xy + C y^2)/2 + D x + E y + F, summarised.
struct HeightField {
  /// Eigenvalues of [[A, B], [B, C]] (1/m): k(0) the one of smaller magnitude.
  Eigen::Vector2d k = Eigen::Vector2d::Zero();
  /// The angle (rad) from P's x axis to the eigenvector of k(0).
  double spin_rad = 0.0;
  /// F (m), the height at the centroid.
  double height_m = 0.0;
};

/// Least squares over the points p_P, from their moments (the normal equations are sums of
/// products of monomials of degree <= 2); a singular design (e.g. points on one conic) gives
/// k = 0.
HeightField FitHeightField(const QuadricMoments& moments_P);

}  // namespace foothold::internal
