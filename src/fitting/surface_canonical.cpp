#include "surface_canonical.h"

#include <cmath>
#include <utility>

#include "foothold/geometry/so3.h"

namespace foothold::internal {
namespace {

bool HasSpin(Model m) {
  return m == Model::kParaboloid || m == Model::kCylindricParaboloid || m == Model::kCylinder;
}

// The frame before the canonical decisions: in the world, with the sphere re-anchored.
void RawFrame(Model model, const QuadricVector& b, const PreparedPoints& prep, Eigen::Vector3d* K,
              Eigen::Matrix3d* R_WL, Eigen::Vector3d* c_W) {
  *K = b.head<3>();
  Eigen::Matrix3d R_PL = Exp(b.segment<3>(3));
  Eigen::Vector3d c_P = b.tail<3>();
  if (model == Model::kSphere) {
    // The sphere point nearest the centroid (P's origin) and the direction from the centre
    // o = c + z/k through it, in a form without cancellation as k -> 0:
    // u = (k c + z)/|k c + z|, apex = u (k |c|^2 + 2 c_z) / (|k c + z| + 1).
    const double k = b(0);
    const Eigen::Vector3d v = k * c_P + Eigen::Vector3d::UnitZ();
    const double nv = v.norm();
    if (nv > 1e-12) {
      const Eigen::Vector3d u = v / nv;
      c_P = u * ((k * c_P.squaredNorm() + 2.0 * c_P.z()) / (nv + 1.0));
      R_PL = MinimalRotation(u);
    }
  }
  *R_WL = prep.R_WP * R_PL;
  *c_W = prep.m_W + prep.R_WP * c_P;
}

double RotationAngle(const Eigen::Matrix3d& R) { return Log(R).norm(); }

}  // namespace

FinalSurface Finalize(Model model, const QuadricVector& b, const Decisions& d,
                      const PreparedPoints& prep) {
  Eigen::Vector3d K;
  FinalSurface out;
  RawFrame(model, b, prep, &K, &out.R_WL, &out.c_W);
  if (d.flip) {
    out.R_WL = out.R_WL * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    K = -K;
  }
  if (d.swap) {
    out.R_WL = out.R_WL * QuarterTurn();
    std::swap(K(0), K(1));
  }
  if (HasSpin(model)) {
    if (d.half_turn) out.R_WL = out.R_WL * Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  } else {
    out.R_WL = MinimalRotation(out.R_WL.col(2));
  }
  switch (model) {
    case Model::kParaboloid:
      out.surface =
          K(0) * K(1) < 0.0 ? SurfaceType::kHyperbolicParaboloid : SurfaceType::kEllipticParaboloid;
      out.k = K.head<2>();
      break;
    case Model::kCylindricParaboloid:
      out.surface = SurfaceType::kCylindricParaboloid;
      out.k = Eigen::Vector2d(0.0, K(1));
      break;
    case Model::kCircularParaboloid:
      out.surface = SurfaceType::kCircularParaboloid;
      out.k = Eigen::Vector2d(K(0), K(0));
      break;
    case Model::kPlane:
      out.surface = SurfaceType::kPlane;
      out.k = Eigen::Vector2d::Zero();
      break;
    case Model::kSphere:
      out.surface = SurfaceType::kSphere;
      out.k = Eigen::Vector2d(K(0), K(0));
      break;
    case Model::kCylinder:
      out.surface = SurfaceType::kCylinder;
      out.k = Eigen::Vector2d(0.0, K(1));
      break;
  }
  return out;
}

Decisions Decide(Model model, const QuadricVector& b, const PreparedPoints& prep,
                 const FitOptions& o) {
  Decisions d;
  Eigen::Vector3d K;
  Eigen::Matrix3d R;
  Eigen::Vector3d c;
  RawFrame(model, b, prep, &K, &R, &c);
  d.flip = R.col(2).dot(o.viewpoint_W - c) < 0.0;
  if (d.flip) R = R * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  d.swap = model == Model::kParaboloid && std::abs(K(0)) > std::abs(K(1));
  if (d.swap) R = R * QuarterTurn();
  if (HasSpin(model)) {
    d.half_turn =
        RotationAngle(R * Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal()) < RotationAngle(R);
  }
  return d;
}

// Whether the surface is one Patch accepts (a curvature that the constraints drove to zero is
// not).
bool IsValidSurface(const FinalSurface& s) {
  if (!s.k.allFinite() || !s.R_WL.allFinite() || !s.c_W.allFinite()) return false;
  switch (s.surface) {
    case SurfaceType::kPlane:
      return true;
    case SurfaceType::kEllipticParaboloid:
      return s.k.x() * s.k.y() > 0.0 && s.k.x() != s.k.y();
    case SurfaceType::kHyperbolicParaboloid:
      return s.k.x() * s.k.y() < 0.0;
    default:
      return s.k.y() != 0.0;
  }
}

// (dk, dtheta, dc_L) of `s` relative to `nominal`.
Eigen::Matrix<double, 8, 1> Tangent(const FinalSurface& s, const FinalSurface& nominal) {
  Eigen::Matrix<double, 8, 1> t;
  t.head<2>() = s.k - nominal.k;
  t.segment<3>(2) = Log(nominal.R_WL.transpose() * s.R_WL);
  t.tail<3>() = nominal.R_WL.transpose() * (s.c_W - nominal.c_W);
  return t;
}

}  // namespace foothold::internal
