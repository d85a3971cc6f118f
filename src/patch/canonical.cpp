#include "foothold/patch/canonical.h"

#include <cmath>

namespace foothold {

Boundary QuarterTurnBoundary(const Boundary& b) {
  const std::span<const double> d = b.parameters();
  switch (b.type()) {
    case BoundaryType::kCircle:
      return b;
    case BoundaryType::kEllipse:
      return Boundary::Ellipse(d[1], d[0]);
    case BoundaryType::kRectangle:
      return Boundary::Rectangle(d[1], d[0]);
    case BoundaryType::kQuad: {
      double gamma = M_PI / 2.0 - d[4];
      if (gamma >= M_PI / 2.0) gamma = std::nextafter(M_PI / 2.0, 0.0);
      return Boundary::Quad(d[1], d[2], d[3], d[0], gamma);
    }
  }
  return b;
}

bool IsCanonical(const Patch& patch) { return std::abs(patch.k().x()) <= std::abs(patch.k().y()); }

Patch Canonicalize(const Patch& patch) {
  if (IsCanonical(patch)) return patch;
  // Only paraboloids with kx != ky get here: planes, circular paraboloids, spheres (kx = ky) and
  // cylinders (kx = 0) are canonical.
  const Eigen::Matrix3d& R = patch.pose().R();
  // R_WL' = R_WL Rz(+pi/2) = [R y | -R x | R z], formed exactly (a signed column permutation).
  Eigen::Matrix3d R_turned;
  R_turned.col(0) = R.col(1);
  R_turned.col(1) = -R.col(0);
  R_turned.col(2) = R.col(2);
  const Pose X_WLturned = Pose::FromRotation(R_turned, patch.pose().t());
  const Eigen::Vector2d k_turned(patch.k().y(), patch.k().x());
  return Patch(patch.surface(), k_turned, QuarterTurnBoundary(patch.boundary()), X_WLturned);
}

}  // namespace foothold
