// The distance from a point inside an ellipse to the ellipse.
#pragma once

#include <Eigen/Core>

namespace foothold::internal {

/// Distance (m) from `p` (inside or on the ellipse x^2/a^2 + y^2/b^2 <= 1, a, b > 0, m) to the
/// nearest point of the ellipse curve. Exact up to rounding (see the .cpp for the method).
double DistanceToEllipseFromInside(double a, double b, const Eigen::Vector2d& p);

}  // namespace foothold::internal
