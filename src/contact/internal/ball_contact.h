// A spherical foot lowered onto a patch (paper Appendix I, generalised to any offset).
#pragma once

#include <Eigen/Core>

#include "foothold/contact/contact_set.h"
#include "foothold/patch/patch.h"

namespace foothold::internal {

/// The contact of a ball of radius `radius_m` whose centre is above `offset_L` (patch xy
/// plane, m), lowered along the patch's z onto `patch`. delta_m is the height of the ball's
/// lowest point. A surface point is in contact when the vertical gap between it and the ball's
/// lower surface is <= `tolerance_m`. The disk of the ball's radius about the offset must lie
/// where the surface exists (checked by the caller).
ContactSet BallContact(const Patch& patch, double radius_m, const Eigen::Vector2d& offset_L,
                       double tolerance_m);

}  // namespace foothold::internal
