#include <cmath>
#include <limits>

#include "foothold/common/error.h"
#include "foothold/scene/primitives.h"
#include "scene/quadratic.h"

namespace foothold {

Box::Box(const Pose& X_WB, const Eigen::Vector3d& half_extents_m)
    : X_WB_(X_WB), half_extents_(half_extents_m) {
  RequireValue(half_extents_.allFinite() && (half_extents_.array() > 0.0).all(),
               "Box.half_extents_m", half_extents_.transpose(), "must be > 0 and finite (m)");
}

std::optional<RayHit> Intersect(const Box& box, const Ray& ray, double t_min) {
  internal::RequireValidRay(ray);
  const Pose& X_WB = box.pose();
  const Eigen::Vector3d& h = box.half_extents_m();
  const Eigen::Vector3d o = X_WB.ToLocal(ray.origin_W);
  const Eigen::Vector3d d = X_WB.DirectionToLocal(ray.direction_W);
  // Slabs: the ray is inside slab i for t between (-h_i - o_i)/d_i and (h_i - o_i)/d_i. It is in
  // the box between the latest entry and the earliest exit.
  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  Eigen::Vector3d n_enter = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_exit = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    if (d(i) == 0.0) {
      if (std::abs(o(i)) > h(i)) return std::nullopt;  // parallel to the slab and outside it
      continue;
    }
    const double sign = d(i) > 0.0 ? 1.0 : -1.0;
    const double t_near = (-sign * h(i) - o(i)) / d(i);
    const double t_far = (sign * h(i) - o(i)) / d(i);
    if (t_near > t_enter) {
      t_enter = t_near;
      n_enter = Eigen::Vector3d::Zero();
      n_enter(i) = -sign;
    }
    if (t_far < t_exit) {
      t_exit = t_far;
      n_exit = Eigen::Vector3d::Zero();
      n_exit(i) = sign;
    }
  }
  if (t_enter > t_exit) return std::nullopt;
  if (t_enter > t_min) return RayHit{t_enter, ray.At(t_enter), X_WB.DirectionToWorld(n_enter)};
  if (t_exit > t_min) return RayHit{t_exit, ray.At(t_exit), X_WB.DirectionToWorld(n_exit)};
  return std::nullopt;
}

}  // namespace foothold
