// The models FitSurface solves (surface_fit.h), each an affine parametrization b = b0 + G a of
// the quadric model (quadric_model.h) in the plane frame P: its origin the points' centroid, z
// the plane-fit normal.
#pragma once

#include <Eigen/Core>

#include "foothold/fitting/levenberg_marquardt.h"
#include "foothold/fitting/quadric_model.h"

namespace foothold::internal {

/// The model kinds and their parameters a.
enum class Model {
  kParaboloid,           // (kx, ky, r, c) or, constrained, (kx, ky, r, t): c = t z
  kCylindricParaboloid,  // (ky, r, c across the axis) or (ky, r, t); kx = 0
  kCircularParaboloid,   // (k, rx, ry, c) or (k, rx, ry, t); kx = ky = k, no spin
  kPlane,                // (rx, ry, t)
  kSphere,               // (k, c) with K = (k, k, k) and r = 0: the model normal is P's z
  kCylinder,             // (k, r, t) with K = (0, k, k)
};

/// One model's parametrization b = b0 + G a and its starting point a0.
struct Setup {
  Model model = Model::kPlane;
  QuadricVector b0 = QuadricVector::Zero();
  QuadricMap G;
  LmVector a0;
};

/// Parameters of `model`: see the list above (constrain_apex binds the apex to c = t z).
int NumParameters(Model model, bool constrain_apex);

/// b = b0 + G a.
inline QuadricVector Full(const Setup& s, const LmVector& a) { return s.b0 + s.G * a; }

/// The general paraboloid: K = (kx, ky, 0), r, and c (or c = t z), starting at the given values.
Setup ParaboloidSetup(bool constrain_apex, const Eigen::Vector2d& k, const Eigen::Vector3d& r,
                      const Eigen::Vector3d& c);
/// kx = 0, the axis along local x: K = (0, ky, 0); the apex moves across the starting axis only
/// (along it is a gauge), or c = t z.
Setup CylindricSetup(bool constrain_apex, double ky, const Eigen::Vector3d& r,
                     const Eigen::Vector3d& c);
/// kx = ky = k and no spin: r = (rx, ry, 0), starting at the minimal rotation to `normal`.
Setup CircularSetup(bool constrain_apex, double k, const Eigen::Vector3d& normal,
                    const Eigen::Vector3d& c);
/// K = 0, r = (rx, ry, 0), c = t z; starts at a = 0, the linear least-squares plane.
Setup PlaneSetup();
/// K = (k, k, k), r = 0 (the model normal is P's z), c free.
Setup SphereSetup(double k, const Eigen::Vector3d& c);
/// K = (0, k, k), r, c = t z.
Setup CylinderSetup(double k, const Eigen::Vector3d& r, double t);

/// The refit of the general paraboloid b as `model` (cylindric, circular or plane), started
/// from b with local x along its curvature of smaller magnitude.
Setup RefitSetup(Model model, const QuadricVector& b, bool constrain_apex);

/// The frame of the general paraboloid b turned so that local x is along its curvature of
/// smaller magnitude, and its curvatures in that order.
void SmallCurvatureAlongX(const QuadricVector& b, Eigen::Vector2d* k, Eigen::Matrix3d* R);

/// Rotation by pi/2 about z: post-multiplying a frame by it makes the old y axis the new x axis.
Eigen::Matrix3d QuarterTurn();
/// The rotation vector (z component 0) of the minimal rotation taking z onto the unit vector n
/// (for n = -z: pi about x).
Eigen::Vector3d MinimalRotationVector(const Eigen::Vector3d& n);
/// Its rotation matrix, for any non-zero n.
Eigen::Matrix3d MinimalRotation(const Eigen::Vector3d& n);

}  // namespace foothold::internal
