// Rays and ray hits for the simulated scene (world frame W, meters).
#pragma once

#include <Eigen/Core>

namespace foothold {

/// The half-line p(t) = origin_W + t direction_W, t >= 0. The direction need not be a unit
/// vector; a hit's t is in units of |direction_W| (meters when it is a unit vector).
struct Ray {
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitZ();

  Eigen::Vector3d At(double t) const { return origin_W + t * direction_W; }
};

/// Where a ray first crosses a surface.
struct RayHit {
  double t = 0.0;                                       ///< Ray parameter of the hit.
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();    ///< The hit point (m).
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();  ///< Unit outward surface normal there.
};

}  // namespace foothold
