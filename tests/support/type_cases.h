// The 10 patch types at foothold scale, for the fitting tests: one known patch per type.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "foothold/patch/boundary.h"
#include "foothold/patch/patch.h"

namespace foothold::test {

struct TypeCase {
  std::string name;
  SurfaceType surface;
  Eigen::Vector2d k;  ///< 1/m
  Boundary boundary;
};

/// 10 cm neighborhoods of the 10 types; spheres and cylinders of radius 10.5 cm (|k| r = 0.95,
/// caps big enough to tell from a paraboloid at depth-sensor noise).
std::vector<TypeCase> FootholdScaleTypeCases();

}  // namespace foothold::test
