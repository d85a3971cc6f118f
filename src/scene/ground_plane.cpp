#include <cmath>
#include <string>
#include <utility>

#include "foothold/common/error.h"
#include "foothold/scene/primitives.h"
#include "scene/quadratic.h"

namespace foothold {

GroundPlane::GroundPlane(double height_m, std::vector<Disc> holes)
    : height_m_(height_m), holes_(std::move(holes)) {
  RequireValue(std::isfinite(height_m_), "GroundPlane.height_m", height_m_, "must be finite (m)");
  for (std::size_t i = 0; i < holes_.size(); ++i) {
    const std::string field = "GroundPlane.holes[" + std::to_string(i) + "]";
    const Disc& hole = holes_[i];
    RequireValue(hole.center_xy.allFinite(), field + ".center_xy", hole.center_xy.transpose(),
                 "must be finite (m)");
    RequireValue(std::isfinite(hole.radius_m) && hole.radius_m > 0.0, field + ".radius_m",
                 hole.radius_m, "must be > 0 and finite (m)");
  }
}

bool GroundPlane::InHole(const Eigen::Vector2d& p_xy) const {
  for (const Disc& hole : holes_) {
    if ((p_xy - hole.center_xy).squaredNorm() < hole.radius_m * hole.radius_m) return true;
  }
  return false;
}

std::optional<RayHit> Intersect(const GroundPlane& plane, const Ray& ray, double t_min) {
  internal::RequireValidRay(ray);
  const double dz = ray.direction_W.z();
  if (dz == 0.0) return std::nullopt;
  const double t = (plane.height_m() - ray.origin_W.z()) / dz;
  if (!(t > t_min)) return std::nullopt;
  Eigen::Vector3d p_W = ray.At(t);
  if (plane.InHole(p_W.head<2>())) return std::nullopt;
  p_W.z() = plane.height_m();  // exact on the plane
  return RayHit{t, p_W, Eigen::Vector3d::UnitZ()};
}

}  // namespace foothold
