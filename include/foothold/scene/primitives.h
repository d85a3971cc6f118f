// The analytic shapes of the simulated terrain, each with an exact ray intersection.
//
// All shapes live in the world frame W (meters, z up). Solids (ellipsoid, box, cylinder) are
// given by a pose X_WS of their own frame S and their extents in S; their normals point out of
// the solid. The ground plane and the paraboloid bowl are open surfaces (height fields over the
// world xy plane); their normals point up (+z side: the side the terrain is seen from).
//
//  shape            in its frame                                          intersection
//  GroundPlane      z = height, except inside its holes (discs in xy)      linear
//  Ellipsoid        (x/a)^2 + (y/b)^2 + (z/c)^2 <= 1                       quadratic (unit sphere
//                                                                          after scaling)
//  Box              |x| <= hx, |y| <= hy, |z| <= hz                         slabs
//  Cylinder         y^2 + z^2 <= r^2, |x| <= h (axis along S's x, capped)   quadratic + caps
//  ParaboloidBowl   z = zr - depth + depth |u - c|^2 / R^2, |u - c| <= R    quadratic
//                   (u = (x, y); rim at height zr, bottom at zr - depth)
//
// Every Intersect returns the first crossing of the shape's surface with t > t_min, or nothing.
// A ray that starts inside a solid returns its exit point. Quadratics are solved with the
// cancellation-free form q = -(b + sign(b) sqrt(b^2 - 4ac))/2, t = q/a and t = c/q.
#pragma once

#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "foothold/geometry/pose.h"
#include "foothold/scene/ray.h"

namespace foothold {

/// A disc in the world xy plane (m).
struct Disc {
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

/// The horizontal plane z = height_m with circular holes (where bowls sink into the ground).
class GroundPlane {
 public:
  /// @throws std::invalid_argument unless the height and every hole are finite and every hole
  ///     radius is > 0.
  explicit GroundPlane(double height_m = 0.0, std::vector<Disc> holes = {});

  double height_m() const { return height_m_; }
  const std::vector<Disc>& holes() const { return holes_; }
  /// Whether the world point's (x, y) lies strictly inside a hole.
  bool InHole(const Eigen::Vector2d& p_xy) const;

 private:
  double height_m_;
  std::vector<Disc> holes_;
};

/// A solid ellipsoid with semi-axes (a, b, c) along the x, y, z axes of its frame E.
/// With a = b = c it is a ball; half-buried in the ground it is a rock (a spherical or
/// ellipsoidal cap).
class Ellipsoid {
 public:
  /// @throws std::invalid_argument unless every semi-axis is > 0 and finite.
  Ellipsoid(const Pose& X_WE, const Eigen::Vector3d& semi_axes_m);

  const Pose& pose() const { return X_WE_; }
  const Eigen::Vector3d& semi_axes_m() const { return semi_axes_; }

 private:
  Pose X_WE_;
  Eigen::Vector3d semi_axes_;
};

/// A solid box with half-extents (hx, hy, hz) along the axes of its frame B, centred at B's
/// origin. A box on the ground is a step; a tilted one is a slope.
class Box {
 public:
  /// @throws std::invalid_argument unless every half-extent is > 0 and finite.
  Box(const Pose& X_WB, const Eigen::Vector3d& half_extents_m);

  const Pose& pose() const { return X_WB_; }
  const Eigen::Vector3d& half_extents_m() const { return half_extents_; }

 private:
  Pose X_WB_;
  Eigen::Vector3d half_extents_;
};

/// A solid circular cylinder of radius r about the x axis of its frame A, from x = -h to x = h,
/// closed by flat caps. Lying with its axis on the ground, it is a half-cylinder ridge.
class Cylinder {
 public:
  /// @throws std::invalid_argument unless the radius and half-length are > 0 and finite.
  Cylinder(const Pose& X_WA, double radius_m, double half_length_m);

  const Pose& pose() const { return X_WA_; }
  double radius_m() const { return radius_; }
  double half_length_m() const { return half_length_; }

 private:
  Pose X_WA_;
  double radius_;
  double half_length_;
};

/// A concave circular paraboloid sunk into the ground: z = rim - depth + depth |u - c|^2 / R^2
/// over the disc |u - c| <= R (u = (x, y) in W). Its curvature at the bottom is
/// 2 depth / R^2 (1/m), positive (concave) in the patch convention of patch.h. The ground plane
/// needs the matching hole (see Terrain).
class ParaboloidBowl {
 public:
  /// @throws std::invalid_argument unless every value is finite and radius and depth are > 0.
  ParaboloidBowl(const Eigen::Vector2d& center_xy, double rim_height_m, double radius_m,
                 double depth_m);

  const Eigen::Vector2d& center_xy() const { return center_xy_; }
  double rim_height_m() const { return rim_height_; }
  double radius_m() const { return radius_; }
  double depth_m() const { return depth_; }
  /// The curvature at the bottom, 2 depth / R^2 (1/m).
  double curvature() const { return 2.0 * depth_ / (radius_ * radius_); }
  /// The surface height (m) over world (x, y), for |u - c| <= R.
  double Height(const Eigen::Vector2d& p_xy) const;

 private:
  Eigen::Vector2d center_xy_;
  double rim_height_;
  double radius_;
  double depth_;
};

using Primitive = std::variant<GroundPlane, Ellipsoid, Box, Cylinder, ParaboloidBowl>;

/// "ground_plane", "ellipsoid", "box", "cylinder" or "paraboloid_bowl".
std::string_view TypeName(const Primitive& primitive);

/// First crossing with t > t_min (see the file comment).
/// @throws std::invalid_argument if the ray's origin or direction is not finite or the
///     direction is zero.
std::optional<RayHit> Intersect(const GroundPlane& plane, const Ray& ray, double t_min = 0.0);
std::optional<RayHit> Intersect(const Ellipsoid& ellipsoid, const Ray& ray, double t_min = 0.0);
std::optional<RayHit> Intersect(const Box& box, const Ray& ray, double t_min = 0.0);
std::optional<RayHit> Intersect(const Cylinder& cylinder, const Ray& ray, double t_min = 0.0);
std::optional<RayHit> Intersect(const ParaboloidBowl& bowl, const Ray& ray, double t_min = 0.0);
std::optional<RayHit> Intersect(const Primitive& primitive, const Ray& ray, double t_min = 0.0);

}  // namespace foothold
