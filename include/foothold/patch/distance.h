// Exact Euclidean distance from a point to a patch surface, and the closest point on it.
//
// The surface is the UNBOUNDED one of the patch's type, in its local frame L: the patch boundary
// is ignored (this is the geometric residual of the paper's patch fit, "RMS of the Euclidean
// point-to-surface distance"). "Unbounded" means:
//  - plane and paraboloids (Eq. 1): the whole height field z = (kx x^2 + ky y^2)/2 over R^2;
//  - sphere (Eq. 5): the closed spherical cap |u| <= 1/|k| that contains the apex, i.e. the
//    hemisphere of the sphere with centre (0, 0, 1/k) and radius 1/|k| on the apex side of the
//    plane z = 1/k (the lower half for k > 0, a bowl; the upper half for k < 0, a dome), rim
//    circle included. The other hemisphere is not part of the surface;
//  - cylinder (Eq. 6): the half-cylinder |y| <= 1/|k| on the apex side of z = 1/k, any x.
// A point beyond the rim plane (k z > 1) is closest to the rim (circle or pair of lines).
//
// Signed distance: positive on the side the surface normal points to (the +z side of a height
// field; Patch::NormalLocal), negative on the other; formally sign((q - p) . n(p)) times the
// distance, with zero counted as positive. For a paraboloid this is the sign of qz - zl(qx, qy).
//
// The closest point is the global minimiser. Where it is not unique, one minimiser is returned,
// chosen so that the coordinate that leaves the symmetry plane is positive:
//  - a query on the axis of a circular paraboloid beyond its centre of curvature (a circle of
//    minimisers): the one in the +x direction;
//  - a query on a paraboloid's symmetry plane x = 0 (y = 0) beyond the osculating centre of the
//    section across it (two mirror minimisers): the one with x > 0 (y > 0);
//  - a query on a sphere's or cylinder's axis beyond the rim plane: the rim point at +x (+y);
//  - a query at the centre of a sphere or on a cylinder's axis line (all cap points equidistant):
//    the apex (resp. the point of the apex line with the query's x).
// All functions are pure and thread-safe.
#pragma once

#include <span>

#include <Eigen/Core>

#include "foothold/patch/patch.h"

namespace foothold {

/// The closest point of a surface to a query point, in the surface's local frame L.
struct ClosestPoint {
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  ///< Closest point on the surface, in L (m).
  double distance_m = 0.0;                        ///< |q - p| (m), >= 0.
  double signed_distance_m = 0.0;                 ///< +-distance_m, + on the normal's side (m).
};

/// The closest point of the unbounded surface of `surface` with principal curvatures `k` (1/m,
/// as stored by Patch: (k, k) for a sphere, (0, k) for a cylinder) to the point `q_L` (m, local
/// frame L).
/// @throws std::invalid_argument when k is not finite or does not match `surface` (the rules of
///     Patch), or q_L is not finite.
ClosestPoint ClosestPointOnSurface(SurfaceType surface, const Eigen::Vector2d& k,
                                   const Eigen::Vector3d& q_L);

/// The closest point of the patch's unbounded surface (boundary ignored) to the world point
/// `q_W` (m). The result's p_L is in the patch frame L; patch.pose().ToWorld(p_L) gives p_W.
/// @throws std::invalid_argument when q_W is not finite.
ClosestPoint ClosestPointOnSurface(const Patch& patch, const Eigen::Vector3d& q_W);

/// ClosestPointOnSurface(surface, k, q_L).distance_m (m). Same @throws.
double DistanceToSurface(SurfaceType surface, const Eigen::Vector2d& k, const Eigen::Vector3d& q_L);
/// ClosestPointOnSurface(patch, q_W).distance_m (m). Same @throws.
double DistanceToSurface(const Patch& patch, const Eigen::Vector3d& q_W);
/// ClosestPointOnSurface(patch, q_W).signed_distance_m (m). Same @throws.
double SignedDistanceToSurface(const Patch& patch, const Eigen::Vector3d& q_W);

/// The fitting residual: sqrt(mean of squared distances) (m) from the world points `q_W` (m) to
/// the patch's unbounded surface. Allocation-free; the surface type is dispatched once.
/// @throws std::invalid_argument when q_W is empty or a point is not finite (filter invalid
///     returns first).
double RmsDistance(const Patch& patch, std::span<const Eigen::Vector3d> q_W);
/// The same for single-precision points (computed in double).
double RmsDistance(const Patch& patch, std::span<const Eigen::Vector3f> q_W);

/// Writes the signed distance (m) of every world point q_W[i] (m) to the patch's unbounded
/// surface into signed_distance_m[i]. Allocation-free.
/// @throws std::invalid_argument when the sizes differ or a point is not finite.
void SignedDistances(const Patch& patch, std::span<const Eigen::Vector3d> q_W,
                     std::span<double> signed_distance_m);
/// The same for single-precision points (computed in double).
void SignedDistances(const Patch& patch, std::span<const Eigen::Vector3f> q_W,
                     std::span<double> signed_distance_m);

}  // namespace foothold
