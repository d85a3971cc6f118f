#include "foothold/patch/patch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/enum_text.h"
#include "foothold/common/error.h"
#include "patch/curvature_rule.h"

namespace foothold {
namespace {

// 1 - k^2 s, where s is the squared radial distance, or NaN outside the surface's domain. A
// point within rounding of the rim (|k| |u| = 1, reached when |k| d = 1) is put on the rim:
// k^2 s carries a rounding error of a few eps there, and the rim is part of the patch.
double RimClearance(double k, double s) {
  constexpr double kRimTolerance = 8.0 * std::numeric_limits<double>::epsilon();
  const double w = 1.0 - k * k * s;
  if (w >= 0.0) return w;
  return w >= -kRimTolerance ? 0.0 : std::numeric_limits<double>::quiet_NaN();
}

// zl for the circular sections of Eqs. 5-6 written without cancellation:
// (1 - sqrt(1 - k^2 s))/k = k s / (1 + sqrt(1 - k^2 s)).
double CircularHeight(double k, double s) { return k * s / (1.0 + std::sqrt(RimClearance(k, s))); }

}  // namespace

std::string_view ToString(SurfaceType type) {
  switch (type) {
    case SurfaceType::kPlane:
      return "plane";
    case SurfaceType::kEllipticParaboloid:
      return "elliptic_paraboloid";
    case SurfaceType::kHyperbolicParaboloid:
      return "hyperbolic_paraboloid";
    case SurfaceType::kCylindricParaboloid:
      return "cylindric_paraboloid";
    case SurfaceType::kCircularParaboloid:
      return "circular_paraboloid";
    case SurfaceType::kSphere:
      return "sphere";
    case SurfaceType::kCylinder:
      return "cylinder";
  }
  return "unknown";
}

SurfaceType SurfaceTypeFromString(std::string_view name, std::string_view field) {
  return internal::EnumFromText<SurfaceType>(
      name, static_cast<std::size_t>(SurfaceType::kCylinder) + 1, field);
}

bool IsParaboloid(SurfaceType type) {
  return type != SurfaceType::kSphere && type != SurfaceType::kCylinder;
}

bool IsAllowedBoundary(SurfaceType surface, BoundaryType boundary) {
  switch (surface) {
    case SurfaceType::kPlane:
      return true;
    case SurfaceType::kEllipticParaboloid:
    case SurfaceType::kHyperbolicParaboloid:
      return boundary == BoundaryType::kEllipse;
    case SurfaceType::kCylindricParaboloid:
    case SurfaceType::kCylinder:
      return boundary == BoundaryType::kRectangle;
    case SurfaceType::kCircularParaboloid:
    case SurfaceType::kSphere:
      return boundary == BoundaryType::kCircle;
  }
  return false;
}

Patch::Patch(SurfaceType surface, const Eigen::Vector2d& k, const Boundary& boundary,
             const Pose& X_WL)
    : surface_(surface), k_(k), boundary_(boundary), X_WL_(X_WL) {
  internal::RequireCurvatures(surface, k);
  if (!IsAllowedBoundary(surface, boundary.type())) {
    ThrowInvalid("boundary", std::string(ToString(boundary.type())),
                 "a " + std::string(ToString(surface)) + " patch cannot have this boundary");
  }
  if (surface == SurfaceType::kSphere) {
    const double kd = std::abs(k.x()) * boundary.parameters()[0];
    RequireValue(kd <= 1.0, "|k| d", kd, "a sphere needs |k| r <= 1 (the hemisphere's rim)");
  }
  if (surface == SurfaceType::kCylinder) {
    const double kd = std::abs(k.y()) * boundary.parameters()[1];
    RequireValue(kd <= 1.0, "|k| d[1]", kd,
                 "a cylinder needs |k| dy <= 1 (the half-cylinder's rim)");
  }
}

Patch Patch::FromCurvatureList(SurfaceType surface, std::span<const double> k,
                               const Boundary& boundary, const Pose& X_WL) {
  const bool single = !IsParaboloid(surface);
  const std::size_t expected = single ? 1 : 2;
  if (k.size() != expected) {
    ThrowInvalid("k.size", k.size(),
                 "a " + std::string(ToString(surface)) + " takes " + std::to_string(expected) +
                     " curvature" + (single ? "" : "s"));
  }
  Eigen::Vector2d kv;
  if (surface == SurfaceType::kSphere) {
    kv = Eigen::Vector2d(k[0], k[0]);
  } else if (surface == SurfaceType::kCylinder) {
    kv = Eigen::Vector2d(0.0, k[0]);
  } else {
    kv = Eigen::Vector2d(k[0], k[1]);
  }
  if (single) RequireValue(std::isfinite(k[0]), "k[0]", k[0], "must be finite (1/m)");
  return Patch(surface, kv, boundary, X_WL);
}

std::vector<double> Patch::CurvatureList() const {
  if (surface_ == SurfaceType::kSphere || surface_ == SurfaceType::kCylinder) return {k_.y()};
  return {k_.x(), k_.y()};
}

double Patch::Height(const Eigen::Vector2d& u) const {
  switch (surface_) {
    case SurfaceType::kSphere:
      return CircularHeight(k_.x(), u.squaredNorm());
    case SurfaceType::kCylinder:
      return CircularHeight(k_.y(), u.y() * u.y());
    default:
      return 0.5 * (k_.x() * u.x() * u.x() + k_.y() * u.y() * u.y());
  }
}

Eigen::Vector2d Patch::HeightGradient(const Eigen::Vector2d& u) const {
  switch (surface_) {
    case SurfaceType::kSphere: {
      const double w = RimClearance(k_.x(), u.squaredNorm());
      return k_.x() * u / std::sqrt(w);
    }
    case SurfaceType::kCylinder: {
      const double w = RimClearance(k_.y(), u.y() * u.y());
      return Eigen::Vector2d(0.0, k_.y() * u.y() / std::sqrt(w));
    }
    default:
      return Eigen::Vector2d(k_.x() * u.x(), k_.y() * u.y());
  }
}

Eigen::Vector3d Patch::SurfacePointLocal(const Eigen::Vector2d& u) const {
  return Eigen::Vector3d(u.x(), u.y(), Height(u));
}

Eigen::Vector3d Patch::NormalLocal(const Eigen::Vector2d& u) const {
  // n ~ (-grad zl, 1); for the circular sections scale by sqrt(w) so that the rim (w = 0),
  // where the normal is horizontal, stays finite.
  switch (surface_) {
    case SurfaceType::kSphere: {
      const double w = std::max(0.0, 1.0 - k_.x() * k_.x() * u.squaredNorm());
      return Eigen::Vector3d(-k_.x() * u.x(), -k_.x() * u.y(), std::sqrt(w)).normalized();
    }
    case SurfaceType::kCylinder: {
      const double w = std::max(0.0, 1.0 - k_.y() * k_.y() * u.y() * u.y());
      return Eigen::Vector3d(0.0, -k_.y() * u.y(), std::sqrt(w)).normalized();
    }
    default:
      return Eigen::Vector3d(-k_.x() * u.x(), -k_.y() * u.y(), 1.0).normalized();
  }
}

Eigen::Vector3d Patch::SurfacePointWorld(const Eigen::Vector2d& u) const {
  return X_WL_.ToWorld(SurfacePointLocal(u));
}

Eigen::Vector3d Patch::NormalWorld(const Eigen::Vector2d& u) const {
  return X_WL_.DirectionToWorld(NormalLocal(u));
}

}  // namespace foothold
