#include "scene/quadratic.h"

#include <algorithm>
#include <cmath>

#include "foothold/common/error.h"

namespace foothold::internal {

QuadraticRoots SolveHalfQuadratic(double a, double h, double c) {
  QuadraticRoots roots;
  const double discriminant = h * h - a * c;
  if (!(discriminant >= 0.0)) return roots;
  const double q = -(h + std::copysign(std::sqrt(discriminant), h));
  auto add = [&roots](double t) {
    if (std::isfinite(t)) roots.t[roots.count++] = t;
  };
  if (q == 0.0) {
    // h = 0 and a c = 0: either c = 0 (a root at 0) or a = 0 = h (no root unless c = 0).
    if (c == 0.0) add(0.0);
    return roots;
  }
  if (a != 0.0) add(q / a);
  add(c / q);
  if (roots.count == 2 && roots.t[0] > roots.t[1]) std::swap(roots.t[0], roots.t[1]);
  return roots;
}

void RequireValidRay(const Ray& ray) {
  // Cheap when valid: the messages are built only on failure (this runs for every ray).
  if (ray.origin_W.allFinite() && ray.direction_W.allFinite() &&
      ray.direction_W.squaredNorm() > 0.0) {
    return;
  }
  for (int i = 0; i < 3; ++i) {
    RequireValue(std::isfinite(ray.origin_W(i)), "Ray.origin_W[" + std::to_string(i) + "]",
                 ray.origin_W(i), "must be finite (m)");
    RequireValue(std::isfinite(ray.direction_W(i)), "Ray.direction_W[" + std::to_string(i) + "]",
                 ray.direction_W(i), "must be finite");
  }
  ThrowInvalid("Ray.direction_W", ray.direction_W.norm(), "must not be the zero vector");
}

}  // namespace foothold::internal
