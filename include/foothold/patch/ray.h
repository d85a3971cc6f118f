// Intersection of a ray with a bounded patch (what a range sensor measures; SPL's `ri`).
//
// The ray is origin + t * direction / |direction|, t >= 0 (m). A hit is a point of the patch's
// surface (for sphere and cylinder the cap of Eqs. 5-6: the half on the apex side of the rim
// plane z = 1/k) whose u = (x, y) lies inside the boundary (Boundary::Contains, tolerance 0).
// The nearest such point is returned.
//
// Each surface is a quadric, so substituting the ray gives a quadratic in t:
//   plane and paraboloids (Eq. 1):  kx x^2 + ky y^2 - 2 z = 0
//   sphere (Eq. 5):                 k (x^2 + y^2 + z^2) - 2 z = 0, on the cap k z <= 1
//   cylinder (Eq. 6):               k (y^2 + z^2) - 2 z = 0,       on the cap k z <= 1
// A ray lying in the surface (all three coefficients exactly zero: a ray in a plane, along a
// ruling of a hyperbolic or cylindric paraboloid or of a cylinder) hits where it first enters
// the boundary. Tangent (grazing) rays are ill conditioned: a double root becomes a hit at
// about the tangent point or a miss, depending on rounding.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "foothold/patch/patch.h"

namespace foothold {

/// The nearest intersection of a ray with a patch.
struct RayHit {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();   ///< Hit point in W (m).
  double range_m = 0.0;                            ///< t >= 0 along the unit direction (m).
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  ///< Unit surface normal at the hit, in W
                                                   ///< (the patch's outward side, not flipped
                                                   ///< toward the ray).
  Eigen::Vector2d u_L = Eigen::Vector2d::Zero();   ///< The hit's (x, y) in the patch frame L (m).
};

/// The nearest hit (t >= 0) of the ray origin_W + t direction_W/|direction_W| with the patch
/// inside its boundary, or nullopt when the ray misses. Frames: W; units: m.
/// @throws std::invalid_argument when origin_W or direction_W is not finite, or direction_W is
///     zero.
std::optional<RayHit> IntersectRay(const Patch& patch, const Eigen::Vector3d& origin_W,
                                   const Eigen::Vector3d& direction_W);

}  // namespace foothold
