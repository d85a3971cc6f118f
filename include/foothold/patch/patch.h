// A bounded curved surface patch (paper Sec. II, Eqs. 1-6).
//
// In its local frame L a patch is a height field z = zl(u), u = (x, y), over a boundary in the
// xy plane, with the apex at the origin and the local z axis the surface normal there, pointing
// out of the surface (toward the sensor). Positive curvature bends the surface toward +z
// (concave, a bowl); negative curvature bends it away (convex, a dome).
//
// clang-format off
//  surface                JSON name              k (1/m)   zl(u)
//  plane                  plane                  [0, 0]    0
//  elliptic paraboloid    elliptic_paraboloid    [kx, ky]  (kx x^2 + ky y^2)/2, kx ky > 0, kx != ky
//  hyperbolic paraboloid  hyperbolic_paraboloid  [kx, ky]  same, kx ky < 0
//  cylindric paraboloid   cylindric_paraboloid   [0, ky]   ky y^2/2 (or [kx, 0]: kx x^2/2)
//  circular paraboloid    circular_paraboloid    [k, k]    k (x^2 + y^2)/2
//  upright hemisphere     sphere                 [k]       (1 - sqrt(1 - k^2 |u|^2))/k   (Eq. 5)
//  circular half-cylinder cylinder               [k]       (1 - sqrt(1 - k^2 y^2))/k     (Eq. 6)
// clang-format on
//
// Internally k() is always the pair of principal curvatures at the apex: (k, k) for a sphere and
// (0, k) for a cylinder. Allowed boundaries: elliptic and hyperbolic -> ellipse; cylindric
// paraboloid and cylinder -> rectangle; circular paraboloid and sphere -> circle; plane -> any.
// A sphere needs |k| r <= 1 and a cylinder |k| dy <= 1 (the surface must exist over the boundary).
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/geometry/pose.h"
#include "foothold/patch/boundary.h"

namespace foothold {

enum class SurfaceType {
  kPlane,
  kEllipticParaboloid,
  kHyperbolicParaboloid,
  kCylindricParaboloid,
  kCircularParaboloid,
  kSphere,
  kCylinder,
};

/// Every surface type, in declaration order.
inline constexpr SurfaceType kAllSurfaceTypes[] = {SurfaceType::kPlane,
                                                   SurfaceType::kEllipticParaboloid,
                                                   SurfaceType::kHyperbolicParaboloid,
                                                   SurfaceType::kCylindricParaboloid,
                                                   SurfaceType::kCircularParaboloid,
                                                   SurfaceType::kSphere,
                                                   SurfaceType::kCylinder};

/// The JSON name of a surface type ("plane", "elliptic_paraboloid", ..., "sphere", "cylinder").
std::string_view ToString(SurfaceType type);
/// @throws std::invalid_argument naming `field` for an unknown name.
SurfaceType SurfaceTypeFromString(std::string_view name, std::string_view field = "surface");
/// True for the five paraboloid types and the plane (Eq. 1).
bool IsParaboloid(SurfaceType type);
/// Whether `boundary` may bound a patch of `surface` (see the table above).
bool IsAllowedBoundary(SurfaceType surface, BoundaryType boundary);

class Patch {
 public:
  /// A validated patch. `k` holds the principal curvatures (1/m) as described above: for a sphere
  /// pass (k, k), for a cylinder (0, k). Use FromCurvatureList for the JSON form.
  /// @throws std::invalid_argument naming the field, value and rule when a value is not finite,
  ///     the curvatures do not match the surface type, the boundary is not allowed for the
  ///     surface, or a sphere/cylinder does not exist over its boundary.
  Patch(SurfaceType surface, const Eigen::Vector2d& k, const Boundary& boundary, const Pose& X_WL);

  /// From the JSON form of k: [kx, ky] for paraboloids and planes, [k] for sphere and cylinder.
  static Patch FromCurvatureList(SurfaceType surface, std::span<const double> k,
                                 const Boundary& boundary, const Pose& X_WL);

  SurfaceType surface() const { return surface_; }
  /// Principal curvatures at the apex (1/m): (kx, ky).
  const Eigen::Vector2d& k() const { return k_; }
  /// The JSON form of k: [kx, ky], or [k] for sphere and cylinder.
  std::vector<double> CurvatureList() const;
  const Boundary& boundary() const { return boundary_; }
  /// X_WL, the pose of the local frame in the world.
  const Pose& pose() const { return X_WL_; }

  /// zl(u) (m) at a local point u (m). For sphere and cylinder outside the surface's domain
  /// (|k| |u| > 1, resp. |k| |y| > 1, by more than rounding) the result is NaN; a point within
  /// rounding (8 eps in 1 - k^2 |u|^2) of the rim gets the rim's height 1/k.
  double Height(const Eigen::Vector2d& u_L) const;
  /// Gradient of zl at u (dimensionless). Infinite on the rim of a sphere or cylinder, NaN outside
  /// its domain.
  Eigen::Vector2d HeightGradient(const Eigen::Vector2d& u_L) const;
  /// (u, zl(u)) in L.
  Eigen::Vector3d SurfacePointLocal(const Eigen::Vector2d& u_L) const;
  /// Unit normal at (u, zl(u)) in L, with positive z component (pointing out of the surface).
  Eigen::Vector3d NormalLocal(const Eigen::Vector2d& u_L) const;
  /// The same point and normal in W.
  Eigen::Vector3d SurfacePointWorld(const Eigen::Vector2d& u_L) const;
  Eigen::Vector3d NormalWorld(const Eigen::Vector2d& u_L) const;

  /// Apex p_W (the pose translation) and apex normal n_W (local z in W).
  const Eigen::Vector3d& apex_W() const { return X_WL_.t(); }
  Eigen::Vector3d apex_normal_W() const { return X_WL_.R().col(2); }

 private:
  SurfaceType surface_;
  Eigen::Vector2d k_;
  Boundary boundary_;
  Pose X_WL_;
};

}  // namespace foothold
