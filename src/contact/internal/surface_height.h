// Surface heights for the contact code, safe at the rim of a sphere or cylinder.
#pragma once

#include <Eigen/Core>

#include "foothold/patch/patch.h"

namespace foothold::internal {

/// zl(u) (m), and for a sphere or cylinder just past its rim (where Patch::Height is NaN, which
/// the footprint checks allow up to rounding) the rim's height 1/k.
double RimSafeHeight(const Patch& patch, const Eigen::Vector2d& u_L);

/// (u, RimSafeHeight(u)) in L.
Eigen::Vector3d RimSafePoint(const Patch& patch, const Eigen::Vector2d& u_L);

}  // namespace foothold::internal
