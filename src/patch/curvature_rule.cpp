#include "patch/curvature_rule.h"

#include <cmath>
#include <string>

#include "foothold/common/error.h"

namespace foothold::internal {

void RequireCurvatures(SurfaceType surface, const Eigen::Vector2d& k) {
  RequireValue(std::isfinite(k.x()), "k[0]", k.x(), "must be finite (1/m)");
  RequireValue(std::isfinite(k.y()), "k[1]", k.y(), "must be finite (1/m)");
  const double kx = k.x();
  const double ky = k.y();
  const std::string v = "[" + ToText(kx) + ", " + ToText(ky) + "]";
  switch (surface) {
    case SurfaceType::kPlane:
      RequireValue(kx == 0.0 && ky == 0.0, "k", v, "a plane has k = [0, 0]");
      return;
    case SurfaceType::kEllipticParaboloid:
      RequireValue(kx != 0.0 && ky != 0.0 && (kx > 0.0) == (ky > 0.0) && kx != ky, "k", v,
                   "an elliptic paraboloid has kx, ky of the same sign and kx != ky");
      return;
    case SurfaceType::kHyperbolicParaboloid:
      RequireValue(kx != 0.0 && ky != 0.0 && (kx > 0.0) != (ky > 0.0), "k", v,
                   "a hyperbolic paraboloid has kx, ky nonzero of opposite signs");
      return;
    case SurfaceType::kCylindricParaboloid:
      RequireValue((kx == 0.0) != (ky == 0.0), "k", v,
                   "a cylindric paraboloid has exactly one zero curvature");
      return;
    case SurfaceType::kCircularParaboloid:
      RequireValue(kx == ky && kx != 0.0, "k", v, "a circular paraboloid has kx = ky != 0");
      return;
    case SurfaceType::kSphere:
      RequireValue(kx == ky && kx != 0.0, "k", v, "a sphere has k = [k, k], k != 0");
      return;
    case SurfaceType::kCylinder:
      RequireValue(kx == 0.0 && ky != 0.0, "k", v,
                   "a cylinder has k = [0, k], k != 0 (across its axis, local y)");
      return;
  }
}

}  // namespace foothold::internal
