// The curvature rule of each surface type (patch.h), in one place: Patch checks it on
// construction, and the free functions that take a surface type and k directly
// (ClosestPointOnSurface, DistanceToSurface) check the same rule.
#pragma once

#include <Eigen/Core>

#include "foothold/patch/patch.h"

namespace foothold::internal {

/// Throws std::invalid_argument (naming k, its value and the rule) unless both curvatures (1/m)
/// are finite and fit `surface`:
///  - plane: k = [0, 0];
///  - elliptic paraboloid: kx, ky nonzero of the same sign, kx != ky;
///  - hyperbolic paraboloid: kx, ky nonzero of opposite signs;
///  - cylindric paraboloid: exactly one of kx, ky zero;
///  - circular paraboloid and sphere: kx = ky != 0;
///  - cylinder: kx = 0, ky != 0 (across its axis, local y).
/// Signs are compared directly, never through kx * ky (which underflows to 0, or overflows, at
/// curvatures such as 1e-200 or 1e200 1/m), so the rule holds at every scale.
void RequireCurvatures(SurfaceType surface, const Eigen::Vector2d& k);

}  // namespace foothold::internal
