// Private helpers of the scene's ray intersections.
#pragma once

#include "foothold/scene/ray.h"

namespace foothold::internal {

/// The real roots of a t^2 + 2 h t + c = 0 (note the half coefficient h = b/2), ascending.
/// Uses q = -(h + sign(h) sqrt(h^2 - a c)), t = q/a and t = c/q, which never subtracts nearly
/// equal numbers. a = 0 gives the single root of the linear equation. Infinite roots are left
/// out, so count is 0, 1 or 2.
struct QuadraticRoots {
  int count = 0;
  double t[2] = {0.0, 0.0};
};
QuadraticRoots SolveHalfQuadratic(double a, double h, double c);

/// @throws std::invalid_argument unless the ray's origin and direction are finite and the
///     direction is not zero.
void RequireValidRay(const Ray& ray);

}  // namespace foothold::internal
