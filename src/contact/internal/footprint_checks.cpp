#include "contact/internal/footprint_checks.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "foothold/common/error.h"

namespace foothold::internal {
namespace {

// Relative slack on the domain's edge, for footprints that touch the rim up to rounding: of the
// domain's radius, or of the footprint's largest coordinate where that is larger (a corner at the
// end of a yaw interval is rounded by a few eps times its lever arm; found by
// fuzz/contact_fuzzer.cpp: a corner of a 16 km sole across a 1 m half-cylinder, 5.6e-12 m beyond
// the rim).
constexpr double kDomainSlack = 1e-12;

std::string Text(const Eigen::Vector2d& v) {
  return "(" + internal::ToText(v.x()) + ", " + internal::ToText(v.y()) + ")";
}

// The distance from the surface's axis that matters (|u| for a sphere, |y| for a cylinder)
// and the domain's radius 1/|k|; radius 0 for unbounded surfaces.
double DomainRadius(const Patch& patch) {
  if (patch.surface() == SurfaceType::kSphere) return 1.0 / std::abs(patch.k().x());
  if (patch.surface() == SurfaceType::kCylinder) return 1.0 / std::abs(patch.k().y());
  return 0.0;
}

double AxisDistance(const Patch& patch, const Eigen::Vector2d& u) {
  return patch.surface() == SurfaceType::kSphere ? u.norm() : std::abs(u.y());
}

}  // namespace

void RequireLocalizeArguments(double yaw_rad, const Eigen::Vector2d& offset_L, double tolerance_m) {
  RequireValue(std::isfinite(yaw_rad), "yaw", yaw_rad, "must be finite (rad)");
  if (!offset_L.allFinite()) ThrowInvalid("offset", Text(offset_L), "must be finite (m)");
  RequireValue(std::isfinite(tolerance_m) && tolerance_m > 0.0, "contact tolerance", tolerance_m,
               "must be finite and > 0 (m)");
}

void RequirePolygonInDomain(const Patch& patch, std::span<const Eigen::Vector2d> footprint_L) {
  const double radius = DomainRadius(patch);
  if (radius == 0.0) return;
  double scale = radius;
  for (const Eigen::Vector2d& v : footprint_L) scale = std::max(scale, v.cwiseAbs().maxCoeff());
  for (const Eigen::Vector2d& v : footprint_L) {
    if (AxisDistance(patch, v) <= radius + kDomainSlack * scale) continue;
    ThrowInvalid("footprint corner", Text(v),
                 "must lie where the " + std::string(ToString(patch.surface())) +
                     " exists (distance from its axis <= 1/|k| = " + internal::ToText(radius) +
                     " m)");
  }
}

void RequireDiskInDomain(const Patch& patch, double radius_m, const Eigen::Vector2d& centre_L) {
  const double radius = DomainRadius(patch);
  if (radius == 0.0) return;
  if (AxisDistance(patch, centre_L) + radius_m <= radius * (1.0 + kDomainSlack)) return;
  ThrowInvalid("ball footprint centre", Text(centre_L),
               "the disk of the ball's radius must lie where the " +
                   std::string(ToString(patch.surface())) +
                   " exists (within 1/|k| = " + internal::ToText(radius) + " m of its axis)");
}

}  // namespace foothold::internal
