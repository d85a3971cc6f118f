// Random valid patches of the 10 surface/boundary combinations, for tests.
#pragma once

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

/// A random rotation (|r| < pi) and translation (about 2 m per axis).
Pose RandomPose(std::mt19937_64& rng);

/// A random boundary of `type`: lengths 2 cm to 0.5 m, quad gamma in (0.05, pi/2 - 0.05).
Boundary RandomBoundary(BoundaryType type, std::mt19937_64& rng);

/// A random valid patch of the combination: |k| from 0.1 to 20 1/m with random signs (spheres
/// and cylinders with |k| d up to 1, sometimes exactly 1), cylindric paraboloids given as [0, ky]
/// or [kx, 0] at random, random pose.
Patch RandomPatch(const PatchCombo& combo, std::mt19937_64& rng);

/// `per_combo` random patches of each of the 10 combinations.
std::vector<Patch> RandomPatches(int per_combo, std::mt19937_64& rng);

}  // namespace foothold::test
