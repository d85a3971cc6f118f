#include "contact/internal/surface_height.h"

#include <cmath>

namespace foothold::internal {

double RimSafeHeight(const Patch& patch, const Eigen::Vector2d& u_L) {
  const double z = patch.Height(u_L);
  if (!std::isnan(z)) return z;
  // (1 - sqrt(1 - k^2 s)) / k at k^2 s = 1 (Eqs. 5-6).
  if (patch.surface() == SurfaceType::kSphere) return 1.0 / patch.k().x();
  if (patch.surface() == SurfaceType::kCylinder) return 1.0 / patch.k().y();
  return z;
}

Eigen::Vector3d RimSafePoint(const Patch& patch, const Eigen::Vector2d& u_L) {
  return {u_L.x(), u_L.y(), RimSafeHeight(patch, u_L)};
}

}  // namespace foothold::internal
