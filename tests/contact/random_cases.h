// Random boundaries, feet and offsets for the contact tests.
#pragma once

#include <cmath>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foothold/patch/boundary.h"
#include "support/random_patch.h"

namespace foothold::testing {

using test::kAllBoundaryTypes;

inline double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A boundary of `type` with sizes in [0.05, 1] m and, for quads, gamma in [0.05, pi/2 - 0.05].
inline Boundary RandomBoundary(std::mt19937& rng, BoundaryType type) {
  return test::RandomBoundaryIn(type, {0.05, 1.0, 0.05, M_PI / 2 - 0.05}, rng);
}

/// A point drawn uniformly from the boundary's bounding box, enlarged by `grow` about its
/// centre (grow > 1 also gives points outside).
inline Eigen::Vector2d RandomPointNear(std::mt19937& rng, const Boundary& boundary,
                                       double grow = 1.0) {
  const auto [lo, hi] = boundary.BoundingBox();
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const Eigen::Vector2d half = 0.5 * grow * (hi - lo);
  return mid +
         Eigen::Vector2d(Uniform(rng, -half.x(), half.x()), Uniform(rng, -half.y(), half.y()));
}

/// A point drawn uniformly from the boundary's inside.
inline Eigen::Vector2d RandomPointInside(std::mt19937& rng, const Boundary& boundary) {
  for (;;) {
    const Eigen::Vector2d p = RandomPointNear(rng, boundary);
    if (boundary.Implicit(p) < 0.0) return p;
  }
}

}  // namespace foothold::testing
