#include "support/random_patch.h"

#include <cmath>

namespace foothold::test {

std::vector<PatchCombo> AllPatchCombos() {
  return {{SurfaceType::kPlane, BoundaryType::kCircle},
          {SurfaceType::kPlane, BoundaryType::kEllipse},
          {SurfaceType::kPlane, BoundaryType::kRectangle},
          {SurfaceType::kPlane, BoundaryType::kQuad},
          {SurfaceType::kEllipticParaboloid, BoundaryType::kEllipse},
          {SurfaceType::kHyperbolicParaboloid, BoundaryType::kEllipse},
          {SurfaceType::kCylindricParaboloid, BoundaryType::kRectangle},
          {SurfaceType::kCircularParaboloid, BoundaryType::kCircle},
          {SurfaceType::kSphere, BoundaryType::kCircle},
          {SurfaceType::kCylinder, BoundaryType::kRectangle}};
}

Pose RandomPose(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> angle(0.0, M_PI);
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  return Pose(angle(rng) * axis, 2.0 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
}

Boundary RandomBoundary(BoundaryType type, std::mt19937_64& rng) {
  BoundaryRange range;
  range.log_uniform = true;
  return RandomBoundaryIn(type, range, rng);
}

Patch RandomPatch(const PatchCombo& combo, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> log_k(std::log(0.1), std::log(20.0));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto sign = [&] { return unit(rng) < 0.5 ? -1.0 : 1.0; };
  auto curvature = [&] { return sign() * std::exp(log_k(rng)); };
  const Boundary b = RandomBoundary(combo.boundary, rng);
  const Pose X = RandomPose(rng);
  switch (combo.surface) {
    case SurfaceType::kPlane:
      return Patch(combo.surface, Eigen::Vector2d::Zero(), b, X);
    case SurfaceType::kEllipticParaboloid: {
      const double s = sign();
      double kx = std::exp(log_k(rng));
      double ky = std::exp(log_k(rng));
      if (kx == ky) ky *= 1.5;
      return Patch(combo.surface, Eigen::Vector2d(s * kx, s * ky), b, X);
    }
    case SurfaceType::kHyperbolicParaboloid: {
      const double kx = curvature();
      const double ky = (kx > 0 ? -1.0 : 1.0) * std::exp(log_k(rng));
      return Patch(combo.surface, Eigen::Vector2d(kx, ky), b, X);
    }
    case SurfaceType::kCylindricParaboloid: {
      const double k = curvature();
      const Eigen::Vector2d kv =
          unit(rng) < 0.5 ? Eigen::Vector2d(0.0, k) : Eigen::Vector2d(k, 0.0);
      return Patch(combo.surface, kv, b, X);
    }
    case SurfaceType::kCircularParaboloid: {
      const double k = curvature();
      return Patch(combo.surface, Eigen::Vector2d(k, k), b, X);
    }
    case SurfaceType::kSphere:
    case SurfaceType::kCylinder: {
      // |k| d in (0.05, 1], exactly 1 one time in five (a full hemisphere / half-cylinder).
      const double d =
          combo.surface == SurfaceType::kSphere ? b.parameters()[0] : b.parameters()[1];
      const double kd = unit(rng) < 0.2 ? 1.0 : 0.05 + 0.95 * unit(rng);
      double k = sign() * kd / d;
      // Round-off in kd / d can push |k| d a hair above 1.
      while (std::abs(k) * d > 1.0) k = std::nextafter(k, 0.0);
      const Eigen::Vector2d kv =
          combo.surface == SurfaceType::kSphere ? Eigen::Vector2d(k, k) : Eigen::Vector2d(0.0, k);
      return Patch(combo.surface, kv, b, X);
    }
  }
  return Patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), b, X);
}

std::vector<Patch> RandomPatches(int per_combo, std::mt19937_64& rng) {
  std::vector<Patch> out;
  for (int i = 0; i < per_combo; ++i) {
    for (const PatchCombo& c : AllPatchCombos()) out.push_back(RandomPatch(c, rng));
  }
  return out;
}

Patch RandomPatchOverWideRanges(std::mt19937_64& rng) {
  const BoundaryRange range{0.01, 1.0, 1e-6, M_PI / 2 - 1e-6, true};
  const Pose X_WL = RandomPoseInBox(rng, 3.0, Eigen::Vector3d(1e3, 1e3, 1e3));
  // |k| r log-uniform in [1e-3, 3], over the boundary's circumscribed radius r.
  const auto slope = [&] { return LogUniform(rng, 1e-3, 3.0); };
  switch (RandomInt(rng, 7)) {
    case 0:
      return Patch(SurfaceType::kPlane, {0, 0},
                   RandomBoundaryIn(static_cast<BoundaryType>(RandomInt(rng, 4)), range, rng),
                   X_WL);
    case 1: {
      const Boundary b = RandomBoundaryIn(BoundaryType::kEllipse, range, rng);
      const double r = b.CircumscribedRadius();
      const double kx = RandomSign(rng) * slope() / r;
      double ky = std::copysign(slope() / r, kx);
      if (ky == kx) ky *= 1.5;
      return Patch(SurfaceType::kEllipticParaboloid, {kx, ky}, b, X_WL);
    }
    case 2: {
      const Boundary b = RandomBoundaryIn(BoundaryType::kEllipse, range, rng);
      const double r = b.CircumscribedRadius();
      const double kx = RandomSign(rng) * slope() / r;
      return Patch(SurfaceType::kHyperbolicParaboloid, {kx, -std::copysign(slope() / r, kx)}, b,
                   X_WL);
    }
    case 3: {
      const Boundary b = RandomBoundaryIn(BoundaryType::kRectangle, range, rng);
      return Patch(SurfaceType::kCylindricParaboloid,
                   {0, RandomSign(rng) * slope() / b.CircumscribedRadius()}, b, X_WL);
    }
    case 4: {
      const Boundary b = RandomBoundaryIn(BoundaryType::kCircle, range, rng);
      const double k = RandomSign(rng) * slope() / b.CircumscribedRadius();
      return Patch(SurfaceType::kCircularParaboloid, {k, k}, b, X_WL);
    }
    case 5: {
      const Boundary b = RandomBoundaryIn(BoundaryType::kCircle, range, rng);
      const double limit = 1.0 / b.parameters()[0];
      const double k =
          RandomSign(rng) * (RandomInt(rng, 10) == 0 ? limit : Uniform(rng, 1e-3, 1.0) * limit);
      return Patch(SurfaceType::kSphere, {k, k}, b, X_WL);
    }
    default: {
      const Boundary b = RandomBoundaryIn(BoundaryType::kRectangle, range, rng);
      const double limit = 1.0 / b.parameters()[1];
      const double k =
          RandomSign(rng) * (RandomInt(rng, 10) == 0 ? limit : Uniform(rng, 1e-3, 1.0) * limit);
      return Patch(SurfaceType::kCylinder, {0, k}, b, X_WL);
    }
  }
}

}  // namespace foothold::test
