// Where a circle runs outside an ellipse that is not centred on it: the crossings of the
// degree-2 trigonometric polynomial
//   f(psi) = (ox + r cos psi)^2 / a^2 + (oy + r sin psi)^2 / b^2 - 1,
// isolated by subdivision certified with a bound on |f''|, polished by safeguarded Newton, and
// decided in double-double precision next to a tangency (the method: ellipse_crossings.cpp).
#pragma once

#include <Eigen/Core>

#include "contact/circle_outside.h"
#include "contact/compensated.h"

namespace foothold::internal {

/// Adds to `out` the open arcs of angles psi (rad) at which o + r (cos psi, sin psi) is outside
/// the ellipse of semi-axes a != b (along x and y) about the origin, or sets `out.all` when it is
/// outside at every psi; o != 0 (the centred case has a closed form in CircleOutsideArcs, which
/// also scales the lengths so that their squares neither overflow nor underflow). `r2` is r^2 to
/// double-double precision. Coefficients that still overflow give `all` (no yaw is certified).
/// A circle within kTouchTolerance of touching counts as touching exactly, as in
/// CircleOutsideArcs.
void AddOffCenterEllipseArcs(OutsideArcs& out, double a, double b, const Eigen::Vector2d& o,
                             double r, const DoubleDouble& r2);

}  // namespace foothold::internal
