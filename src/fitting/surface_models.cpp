#include "surface_models.h"

#include <cmath>
#include <utility>

#include "foothold/geometry/so3.h"

namespace foothold::internal {
namespace {

Setup MakeSetup(Model model, bool constrain_apex) {
  Setup s;
  s.model = model;
  const int p = NumParameters(model, constrain_apex);
  s.G = QuadricMap::Zero(9, p);
  s.a0 = LmVector::Zero(p);
  return s;
}

// Maps parameters [first, first + 3) to the rotation vector.
void MapRotation(Setup* s, int first) {
  for (int i = 0; i < 3; ++i) s->G(3 + i, first + i) = 1.0;
}

}  // namespace

// Rotation by pi/2 about z: post-multiplying a frame by it makes the old y axis the new x axis.
Eigen::Matrix3d QuarterTurn() {
  Eigen::Matrix3d W;
  W << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return W;
}

// The rotation vector (z component 0) of the minimal rotation taking z onto the unit vector n.
Eigen::Vector3d MinimalRotationVector(const Eigen::Vector3d& n) {
  const Eigen::Vector3d axis(-n.y(), n.x(), 0.0);  // z x n
  const double s = axis.norm();
  const double angle = std::atan2(s, n.z());
  if (s < 1e-300) return n.z() > 0.0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(M_PI, 0, 0);
  return axis * (angle / s);
}

int NumParameters(Model model, bool constrain_apex) {
  switch (model) {
    case Model::kParaboloid:
      return constrain_apex ? 6 : 8;
    case Model::kCylindricParaboloid:
      return constrain_apex ? 5 : 6;
    case Model::kCircularParaboloid:
      return constrain_apex ? 4 : 6;
    case Model::kPlane:
      return 3;
    case Model::kSphere:
      return 4;
    case Model::kCylinder:
      return 5;
  }
  return 0;
}

Setup ParaboloidSetup(bool constrain_apex, const Eigen::Vector2d& k, const Eigen::Vector3d& r,
                      const Eigen::Vector3d& c) {
  Setup s = MakeSetup(Model::kParaboloid, constrain_apex);
  s.G(0, 0) = 1.0;
  s.G(1, 1) = 1.0;
  MapRotation(&s, 2);
  s.a0.head<2>() = k;
  s.a0.segment<3>(2) = r;
  if (constrain_apex) {
    s.G(8, 5) = 1.0;
    s.a0(5) = c.z();
  } else {
    for (int i = 0; i < 3; ++i) s.G(6 + i, 5 + i) = 1.0;
    s.a0.tail<3>() = c;
  }
  return s;
}

// The zero curvature along local x: K = (0, ky, 0).
Setup CylindricSetup(bool constrain_apex, double ky, const Eigen::Vector3d& r,
                     const Eigen::Vector3d& c) {
  Setup s = MakeSetup(Model::kCylindricParaboloid, constrain_apex);
  s.G(1, 0) = 1.0;
  MapRotation(&s, 1);
  s.a0(0) = ky;
  s.a0.segment<3>(1) = r;
  if (constrain_apex) {
    s.G(8, 4) = 1.0;
    s.a0(4) = c.z();
  } else {
    // Translation along the axis is a gauge: the apex moves only across the starting axis.
    const Eigen::Matrix3d R = Exp(r);
    s.b0.tail<3>() = c;
    s.G.block<3, 1>(6, 4) = R.col(1);
    s.G.block<3, 1>(6, 5) = R.col(2);
  }
  return s;
}

Setup CircularSetup(bool constrain_apex, double k, const Eigen::Vector3d& normal,
                    const Eigen::Vector3d& c) {
  Setup s = MakeSetup(Model::kCircularParaboloid, constrain_apex);
  s.G(0, 0) = 1.0;
  s.G(1, 0) = 1.0;
  s.G(3, 1) = 1.0;
  s.G(4, 2) = 1.0;
  const Eigen::Vector3d r = MinimalRotationVector(normal);
  s.a0(0) = k;
  s.a0(1) = r.x();
  s.a0(2) = r.y();
  if (constrain_apex) {
    s.G(8, 3) = 1.0;
    s.a0(3) = c.z();
  } else {
    for (int i = 0; i < 3; ++i) s.G(6 + i, 3 + i) = 1.0;
    s.a0.tail<3>() = c;
  }
  return s;
}

// Starts at the linear least-squares plane (a = 0), the plain optimum.
Setup PlaneSetup() {
  Setup s = MakeSetup(Model::kPlane, true);
  s.G(3, 0) = 1.0;
  s.G(4, 1) = 1.0;
  s.G(8, 2) = 1.0;
  return s;
}

Setup SphereSetup(double k, const Eigen::Vector3d& c) {
  Setup s = MakeSetup(Model::kSphere, true);
  s.G(0, 0) = s.G(1, 0) = s.G(2, 0) = 1.0;
  for (int i = 0; i < 3; ++i) s.G(6 + i, 1 + i) = 1.0;
  s.a0(0) = k;
  s.a0.tail<3>() = c;
  return s;
}

Setup CylinderSetup(double k, const Eigen::Vector3d& r, double t) {
  Setup s = MakeSetup(Model::kCylinder, true);
  s.G(1, 0) = s.G(2, 0) = 1.0;
  MapRotation(&s, 1);
  s.G(8, 4) = 1.0;
  s.a0(0) = k;
  s.a0.segment<3>(1) = r;
  s.a0(4) = t;
  return s;
}

Eigen::Matrix3d MinimalRotation(const Eigen::Vector3d& n) {
  return Exp(MinimalRotationVector(n.normalized()));
}

// The frame of the general paraboloid b with local x along its curvature of smaller magnitude.
void SmallCurvatureAlongX(const QuadricVector& b, Eigen::Vector2d* k, Eigen::Matrix3d* R) {
  *k = b.head<2>();
  *R = Exp(b.segment<3>(3));
  if (std::abs(k->x()) > std::abs(k->y())) {
    *R = *R * QuarterTurn();
    std::swap(k->x(), k->y());
  }
}

Setup RefitSetup(Model model, const QuadricVector& b, bool constrain_apex) {
  Eigen::Vector2d k;
  Eigen::Matrix3d R;
  SmallCurvatureAlongX(b, &k, &R);
  const Eigen::Vector3d c = b.tail<3>();
  switch (model) {
    case Model::kCylindricParaboloid:
      return CylindricSetup(constrain_apex, k.y(), Log(R), c);
    case Model::kCircularParaboloid:
      return CircularSetup(constrain_apex, 0.5 * (k.x() + k.y()), R.col(2), c);
    default:
      return PlaneSetup();
  }
}

}  // namespace foothold::internal
