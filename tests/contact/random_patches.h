// Random patches, poses and placements for the contact tests.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "foothold/patch/boundary.h"
#include "foothold/patch/patch.h"

namespace foothold::test {

using ::foothold::kAllSurfaceTypes;
inline constexpr auto& kAllSurfaces = kAllSurfaceTypes;

class Random {
 public:
  explicit Random(unsigned seed) : rng_(seed) {}
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  // Log-uniform magnitude in [lo, hi] with a random sign.
  double SignedLog(double lo, double hi) { return Sign() * LogUniform(lo, hi); }
  double LogUniform(double lo, double hi) { return std::exp(Uniform(std::log(lo), std::log(hi))); }
  double Sign() { return Uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0; }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }
  Pose RandomPose() {
    const Eigen::Vector3d r(Uniform(-2, 2), Uniform(-2, 2), Uniform(-2, 2));
    const Eigen::Vector3d t(Uniform(-3, 3), Uniform(-3, 3), Uniform(-1, 1));
    return Pose(r, t);
  }
  std::mt19937& engine() { return rng_; }

 private:
  std::mt19937 rng_;
};

/// A random boundary allowed for `surface` whose inscribed size is about `reach` (m), and
/// random curvatures (1/m) of both signs with magnitudes in [k_lo, k_hi] (limited where the
/// surface must exist over the boundary).
inline Patch RandomPatch(SurfaceType surface, double reach, double k_lo, double k_hi, Random& rnd) {
  auto ellipse = [&] {
    const double dx = reach * rnd.Uniform(1.0, 1.8);
    const double dy = reach * rnd.Uniform(1.0, 1.8);
    return Boundary::Ellipse(dx, dy);
  };
  auto rectangle = [&] {
    return Boundary::Rectangle(reach * rnd.Uniform(0.8, 1.6), reach * rnd.Uniform(0.8, 1.6));
  };
  auto circle = [&] { return Boundary::Circle(reach * rnd.Uniform(1.0, 1.6)); };
  auto quad = [&] {
    return Boundary::Quad(reach * rnd.Uniform(1.1, 2.0), reach * rnd.Uniform(1.1, 2.0),
                          reach * rnd.Uniform(1.1, 2.0), reach * rnd.Uniform(1.1, 2.0),
                          rnd.Uniform(0.5, 1.0));
  };
  const Pose pose = rnd.RandomPose();
  switch (surface) {
    case SurfaceType::kPlane: {
      const int which = static_cast<int>(rnd.Uniform(0.0, 4.0));
      const Boundary b = which == 0   ? ellipse()
                         : which == 1 ? rectangle()
                         : which == 2 ? circle()
                                      : quad();
      return Patch(surface, Eigen::Vector2d::Zero(), b, pose);
    }
    case SurfaceType::kEllipticParaboloid: {
      const double s = rnd.Sign();
      double kx = rnd.LogUniform(k_lo, k_hi);
      double ky = rnd.LogUniform(k_lo, k_hi);
      if (std::abs(kx - ky) < 0.05 * std::max(kx, ky)) ky = 1.3 * kx;
      return Patch(surface, Eigen::Vector2d(s * kx, s * ky), ellipse(), pose);
    }
    case SurfaceType::kHyperbolicParaboloid: {
      const double s = rnd.Sign();
      return Patch(surface,
                   Eigen::Vector2d(s * rnd.LogUniform(k_lo, k_hi), -s * rnd.LogUniform(k_lo, k_hi)),
                   ellipse(), pose);
    }
    case SurfaceType::kCylindricParaboloid: {
      const double k = rnd.SignedLog(k_lo, k_hi);
      const Eigen::Vector2d kv =
          rnd.Chance(0.5) ? Eigen::Vector2d(0.0, k) : Eigen::Vector2d(k, 0.0);
      return Patch(surface, kv, rectangle(), pose);
    }
    case SurfaceType::kCircularParaboloid: {
      const double k = rnd.SignedLog(k_lo, k_hi);
      return Patch(surface, Eigen::Vector2d(k, k), circle(), pose);
    }
    case SurfaceType::kSphere: {
      const Boundary b = circle();
      const double r = b.parameters()[0];
      const double k = rnd.Sign() * std::min(rnd.LogUniform(k_lo, k_hi), 1.0 / r);
      return Patch(surface, Eigen::Vector2d(k, k), b, pose);
    }
    case SurfaceType::kCylinder: {
      const Boundary b = rectangle();
      const double dy = b.parameters()[1];
      const double k = rnd.Sign() * std::min(rnd.LogUniform(k_lo, k_hi), 1.0 / dy);
      return Patch(surface, Eigen::Vector2d(0.0, k), b, pose);
    }
  }
  return Patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), circle(), pose);
}

/// Rz(yaw) v.
inline Eigen::Vector2d Rotate(double yaw, const Eigen::Vector2d& v) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace foothold::test
