// Random valid patches of the 10 surface/boundary combinations, for tests.
#pragma once

#include <cmath>
#include <random>
#include <vector>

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

/// A random rotation (|r| < pi) and translation (about 2 m per axis).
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

}  // namespace foothold::test
