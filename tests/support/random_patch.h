// Random draws, poses, boundaries and valid patches for the tests, all from one engine
// (std::mt19937_64).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "foothold/geometry/pose.h"
#include "foothold/patch/boundary.h"
#include "foothold/patch/patch.h"

namespace foothold::test {

/// One allowed (surface, boundary) pair.
struct PatchCombo {
  SurfaceType surface;
  BoundaryType boundary;
};

/// The 10 allowed combinations (paper Fig. 2): plane x 4 boundaries, elliptic and hyperbolic
/// paraboloid x ellipse, cylindric paraboloid x rectangle, circular paraboloid x circle,
/// sphere x circle, cylinder x rectangle.
std::vector<PatchCombo> AllPatchCombos();

using ::foothold::kAllBoundaryTypes;

/// Where a random boundary's sizes come from: lengths (m) uniform in [min_length_m,
/// max_length_m] (log-uniform when log_uniform), a quad's gamma uniform in [min_gamma,
/// max_gamma] (rad).
struct BoundaryRange {
  double min_length_m = 0.02;
  double max_length_m = 0.5;
  double min_gamma = 0.05;
  double max_gamma = M_PI / 2 - 0.05;
  bool log_uniform = false;
};

/// A random boundary of `type` in `range`. The parameters are drawn last first (a quad's gamma,
/// then d4 .. d1): the order in which GCC evaluated the nested calls this replaces, so that the
/// seeded random cases of the existing tests stay the same.
template <typename Rng>
Boundary RandomBoundaryIn(BoundaryType type, const BoundaryRange& range, Rng& rng) {
  const auto size = [&] {
    if (!range.log_uniform) {
      return std::uniform_real_distribution<double>(range.min_length_m, range.max_length_m)(rng);
    }
    return std::exp(std::uniform_real_distribution<double>(std::log(range.min_length_m),
                                                           std::log(range.max_length_m))(rng));
  };
  switch (type) {
    case BoundaryType::kCircle:
      return Boundary::Circle(size());
    case BoundaryType::kEllipse: {
      const double b = size();
      return Boundary::Ellipse(size(), b);
    }
    case BoundaryType::kRectangle: {
      const double b = size();
      return Boundary::Rectangle(size(), b);
    }
    case BoundaryType::kQuad: {
      const double gamma =
          std::uniform_real_distribution<double>(range.min_gamma, range.max_gamma)(rng);
      const double d4 = size();
      const double d3 = size();
      const double d2 = size();
      return Boundary::Quad(size(), d2, d3, d4, gamma);
    }
  }
  return Boundary::Circle(1.0);
}

/// A value uniform in [lo, hi). The draws take any engine (Rng: a uniform random bit
/// generator such as std::mt19937_64).
template <typename Rng>
double Uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A value log-uniform in [lo, hi] (0 < lo <= hi): exp of a value uniform in [log lo, log hi).
template <typename Rng>
double LogUniform(Rng& rng, double lo, double hi) {
  return std::exp(Uniform(rng, std::log(lo), std::log(hi)));
}

/// -1 or +1, each with chance 1/2.
template <typename Rng>
double RandomSign(Rng& rng) {
  return Uniform(rng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0;
}

/// True with chance p.
template <typename Rng>
bool Chance(Rng& rng, double p) {
  return Uniform(rng, 0.0, 1.0) < p;
}

/// An integer uniform in [0, n).
template <typename Rng>
int RandomInt(Rng& rng, int n) {
  return std::uniform_int_distribution<int>(0, n - 1)(rng);
}

/// A pose whose rotation vector (rad) is uniform in the cube [-max_rotation_rad,
/// max_rotation_rad]^3 and whose translation (m) is uniform in the box [-max_translation_m,
/// max_translation_m] (per axis).
template <typename Rng>
Pose RandomPoseInBox(Rng& rng, double max_rotation_rad, const Eigen::Vector3d& max_translation_m) {
  const double r = max_rotation_rad;
  const Eigen::Vector3d& t = max_translation_m;
  return Pose(Eigen::Vector3d(Uniform(rng, -r, r), Uniform(rng, -r, r), Uniform(rng, -r, r)),
              Eigen::Vector3d(Uniform(rng, -t.x(), t.x()), Uniform(rng, -t.y(), t.y()),
                              Uniform(rng, -t.z(), t.z())));
}

/// A random rotation (|r| < pi, about a uniformly random axis) and translation (2 m times a
/// standard normal per axis).
Pose RandomPose(std::mt19937_64& rng);

/// A random boundary of `type`: lengths log-uniform from 2 cm to 0.5 m, quad gamma in
/// (0.05, pi/2 - 0.05).
Boundary RandomBoundary(BoundaryType type, std::mt19937_64& rng);

/// A random valid patch of the combination: |k| from 0.1 to 20 1/m with random signs (spheres
/// and cylinders with |k| d up to 1, sometimes exactly 1), cylindric paraboloids given as [0, ky]
/// or [kx, 0] at random, random pose.
Patch RandomPatch(const PatchCombo& combo, std::mt19937_64& rng);

/// `per_combo` random patches of each of the 10 combinations.
std::vector<Patch> RandomPatches(int per_combo, std::mt19937_64& rng);

/// A random patch of `surface` for placing a foot of about `reach_m` (m) on: a boundary allowed
/// for the surface whose inscribed size is about reach_m (ellipse semi-axes 1 to 1.8 reach_m,
/// rectangle half-sizes 0.8 to 1.6, circle radius 1 to 1.6, quad distances 1.1 to 2 and gamma
/// 0.5 to 1 rad; any of the four for a plane), curvatures (1/m) of both signs with magnitudes
/// log-uniform in [min_k, max_k] (spheres and cylinders limited to |k| d <= 1, so often exactly
/// 1), and RandomPoseInBox(rng, 2, (3, 3, 1)).
template <typename Rng>
Patch RandomPatchOfReach(SurfaceType surface, double reach_m, double min_k, double max_k,
                         Rng& rng) {
  const double reach = reach_m;
  auto ellipse = [&] {
    const double dx = reach * Uniform(rng, 1.0, 1.8);
    const double dy = reach * Uniform(rng, 1.0, 1.8);
    return Boundary::Ellipse(dx, dy);
  };
  auto rectangle = [&] {
    return Boundary::Rectangle(reach * Uniform(rng, 0.8, 1.6), reach * Uniform(rng, 0.8, 1.6));
  };
  auto circle = [&] { return Boundary::Circle(reach * Uniform(rng, 1.0, 1.6)); };
  auto quad = [&] {
    return Boundary::Quad(reach * Uniform(rng, 1.1, 2.0), reach * Uniform(rng, 1.1, 2.0),
                          reach * Uniform(rng, 1.1, 2.0), reach * Uniform(rng, 1.1, 2.0),
                          Uniform(rng, 0.5, 1.0));
  };
  auto signed_k = [&] { return RandomSign(rng) * LogUniform(rng, min_k, max_k); };
  const Pose pose = RandomPoseInBox(rng, 2.0, Eigen::Vector3d(3.0, 3.0, 1.0));
  switch (surface) {
    case SurfaceType::kPlane: {
      const int which = static_cast<int>(Uniform(rng, 0.0, 4.0));
      const Boundary b = which == 0   ? ellipse()
                         : which == 1 ? rectangle()
                         : which == 2 ? circle()
                                      : quad();
      return Patch(surface, Eigen::Vector2d::Zero(), b, pose);
    }
    case SurfaceType::kEllipticParaboloid: {
      const double s = RandomSign(rng);
      double kx = LogUniform(rng, min_k, max_k);
      double ky = LogUniform(rng, min_k, max_k);
      if (std::abs(kx - ky) < 0.05 * std::max(kx, ky)) ky = 1.3 * kx;
      return Patch(surface, Eigen::Vector2d(s * kx, s * ky), ellipse(), pose);
    }
    case SurfaceType::kHyperbolicParaboloid: {
      const double s = RandomSign(rng);
      return Patch(
          surface,
          Eigen::Vector2d(s * LogUniform(rng, min_k, max_k), -s * LogUniform(rng, min_k, max_k)),
          ellipse(), pose);
    }
    case SurfaceType::kCylindricParaboloid: {
      const double k = signed_k();
      const Eigen::Vector2d kv =
          Chance(rng, 0.5) ? Eigen::Vector2d(0.0, k) : Eigen::Vector2d(k, 0.0);
      return Patch(surface, kv, rectangle(), pose);
    }
    case SurfaceType::kCircularParaboloid: {
      const double k = signed_k();
      return Patch(surface, Eigen::Vector2d(k, k), circle(), pose);
    }
    case SurfaceType::kSphere: {
      const Boundary b = circle();
      const double r = b.parameters()[0];
      const double k = RandomSign(rng) * std::min(LogUniform(rng, min_k, max_k), 1.0 / r);
      return Patch(surface, Eigen::Vector2d(k, k), b, pose);
    }
    case SurfaceType::kCylinder: {
      const Boundary b = rectangle();
      const double dy = b.parameters()[1];
      const double k = RandomSign(rng) * std::min(LogUniform(rng, min_k, max_k), 1.0 / dy);
      return Patch(surface, Eigen::Vector2d(0.0, k), b, pose);
    }
  }
  return Patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), circle(), pose);
}

/// A random valid patch over wide ranges, of a type drawn uniformly: boundary sizes log-uniform
/// from 1 cm to 1 m (a quad's gamma anywhere in (1e-6, pi/2 - 1e-6)), paraboloid curvatures
/// |k| r log-uniform from 1e-3 to 3 (r the boundary's circumscribed radius), spheres and
/// cylinders with |k| d uniform up to 1 (exactly 1 one time in ten), and
/// RandomPoseInBox(rng, 3, (1e3, 1e3, 1e3)).
Patch RandomPatchOverWideRanges(std::mt19937_64& rng);

}  // namespace foothold::test
