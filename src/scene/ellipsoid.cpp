#include <cmath>

#include "foothold/common/error.h"
#include "foothold/scene/primitives.h"
#include "scene/quadratic.h"

namespace foothold {

Ellipsoid::Ellipsoid(const Pose& X_WE, const Eigen::Vector3d& semi_axes_m)
    : X_WE_(X_WE), semi_axes_(semi_axes_m) {
  RequireValue(semi_axes_.allFinite() && (semi_axes_.array() > 0.0).all(), "Ellipsoid.semi_axes_m",
               semi_axes_.transpose(), "must be > 0 and finite (m)");
}

std::optional<RayHit> Intersect(const Ellipsoid& ellipsoid, const Ray& ray, double t_min) {
  internal::RequireValidRay(ray);
  const Pose& X_WE = ellipsoid.pose();
  const Eigen::Vector3d& axes = ellipsoid.semi_axes_m();
  // In E scaled by 1/axes the ellipsoid is the unit sphere |o + t d|^2 = 1:
  // (d.d) t^2 + 2 (o.d) t + (o.o - 1) = 0.
  const Eigen::Vector3d o = X_WE.ToLocal(ray.origin_W).cwiseQuotient(axes);
  const Eigen::Vector3d d = X_WE.DirectionToLocal(ray.direction_W).cwiseQuotient(axes);
  const internal::QuadraticRoots roots =
      internal::SolveHalfQuadratic(d.squaredNorm(), o.dot(d), o.squaredNorm() - 1.0);
  for (int i = 0; i < roots.count; ++i) {
    const double t = roots.t[i];
    if (!(t > t_min)) continue;
    const Eigen::Vector3d p_E = (o + t * d).cwiseProduct(axes);
    // Gradient of (x/a)^2 + (y/b)^2 + (z/c)^2 points out of the solid.
    const Eigen::Vector3d gradient_E = p_E.cwiseQuotient(axes.cwiseProduct(axes));
    return RayHit{t, ray.At(t), X_WE.DirectionToWorld(gradient_E).normalized()};
  }
  return std::nullopt;
}

}  // namespace foothold
