#include <cmath>

#include "foothold/common/error.h"
#include "foothold/scene/primitives.h"
#include "scene/quadratic.h"

namespace foothold {

Cylinder::Cylinder(const Pose& X_WA, double radius_m, double half_length_m)
    : X_WA_(X_WA), radius_(radius_m), half_length_(half_length_m) {
  RequireValue(std::isfinite(radius_) && radius_ > 0.0, "Cylinder.radius_m", radius_,
               "must be > 0 and finite (m)");
  RequireValue(std::isfinite(half_length_) && half_length_ > 0.0, "Cylinder.half_length_m",
               half_length_, "must be > 0 and finite (m)");
}

std::optional<RayHit> Intersect(const Cylinder& cylinder, const Ray& ray, double t_min) {
  internal::RequireValidRay(ray);
  const Pose& X_WA = cylinder.pose();
  const double r = cylinder.radius_m();
  const double h = cylinder.half_length_m();
  const Eigen::Vector3d o = X_WA.ToLocal(ray.origin_W);
  const Eigen::Vector3d d = X_WA.DirectionToLocal(ray.direction_W);

  // The earliest valid crossing among the side (y^2 + z^2 = r^2 with |x| <= h) and the two caps
  // (x = +-h with y^2 + z^2 <= r^2).
  double best_t = 0.0;
  Eigen::Vector3d best_n_A = Eigen::Vector3d::Zero();
  bool found = false;
  auto consider = [&](double t, const Eigen::Vector3d& n_A) {
    if (t > t_min && (!found || t < best_t)) {
      best_t = t;
      best_n_A = n_A;
      found = true;
    }
  };
  const internal::QuadraticRoots side =
      internal::SolveHalfQuadratic(d.y() * d.y() + d.z() * d.z(), o.y() * d.y() + o.z() * d.z(),
                                   o.y() * o.y() + o.z() * o.z() - r * r);
  for (int i = 0; i < side.count; ++i) {
    const Eigen::Vector3d p = o + side.t[i] * d;
    if (std::abs(p.x()) <= h) consider(side.t[i], Eigen::Vector3d(0.0, p.y(), p.z()).normalized());
  }
  if (d.x() != 0.0) {
    for (const double cap : {-h, h}) {
      const double t = (cap - o.x()) / d.x();
      const Eigen::Vector3d p = o + t * d;
      if (p.y() * p.y() + p.z() * p.z() <= r * r) {
        consider(t, Eigen::Vector3d(cap > 0.0 ? 1.0 : -1.0, 0.0, 0.0));
      }
    }
  }
  if (!found) return std::nullopt;
  return RayHit{best_t, ray.At(best_t), X_WA.DirectionToWorld(best_n_A)};
}

}  // namespace foothold
