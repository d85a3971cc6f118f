#include <cmath>

#include "foothold/common/error.h"
#include "foothold/scene/primitives.h"
#include "scene/quadratic.h"

namespace foothold {

ParaboloidBowl::ParaboloidBowl(const Eigen::Vector2d& center_xy, double rim_height_m,
                               double radius_m, double depth_m)
    : center_xy_(center_xy), rim_height_(rim_height_m), radius_(radius_m), depth_(depth_m) {
  RequireValue(center_xy_.allFinite(), "ParaboloidBowl.center_xy", center_xy_.transpose(),
               "must be finite (m)");
  RequireValue(std::isfinite(rim_height_), "ParaboloidBowl.rim_height_m", rim_height_,
               "must be finite (m)");
  RequireValue(std::isfinite(radius_) && radius_ > 0.0, "ParaboloidBowl.radius_m", radius_,
               "must be > 0 and finite (m)");
  RequireValue(std::isfinite(depth_) && depth_ > 0.0, "ParaboloidBowl.depth_m", depth_,
               "must be > 0 and finite (m)");
}

double ParaboloidBowl::Height(const Eigen::Vector2d& p_xy) const {
  return rim_height_ - depth_ + depth_ * (p_xy - center_xy_).squaredNorm() / (radius_ * radius_);
}

std::optional<RayHit> Intersect(const ParaboloidBowl& bowl, const Ray& ray, double t_min) {
  internal::RequireValidRay(ray);
  // With q = origin - (c, rim - depth) and s = depth / R^2 the surface is z = s (x^2 + y^2):
  // -s (dx^2 + dy^2) t^2 + 2 (dz/2 - s (qx dx + qy dy)) t + (qz - s (qx^2 + qy^2)) = 0.
  const double s = bowl.depth_m() / (bowl.radius_m() * bowl.radius_m());
  const Eigen::Vector3d q =
      ray.origin_W - Eigen::Vector3d(bowl.center_xy().x(), bowl.center_xy().y(),
                                     bowl.rim_height_m() - bowl.depth_m());
  const Eigen::Vector3d& d = ray.direction_W;
  const internal::QuadraticRoots roots = internal::SolveHalfQuadratic(
      -s * d.head<2>().squaredNorm(), 0.5 * d.z() - s * q.head<2>().dot(d.head<2>()),
      q.z() - s * q.head<2>().squaredNorm());
  const double radius_squared = bowl.radius_m() * bowl.radius_m();
  for (int i = 0; i < roots.count; ++i) {
    const double t = roots.t[i];
    if (!(t > t_min)) continue;
    const Eigen::Vector2d u = q.head<2>() + t * d.head<2>();
    if (u.squaredNorm() > radius_squared) continue;
    // Up normal of the height field: (-dz/dx, -dz/dy, 1).
    const Eigen::Vector3d n_W(-2.0 * s * u.x(), -2.0 * s * u.y(), 1.0);
    return RayHit{t, ray.At(t), n_W.normalized()};
  }
  return std::nullopt;
}

}  // namespace foothold
