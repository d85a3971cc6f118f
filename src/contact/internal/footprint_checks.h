// Argument checks shared by the feet's contact localization.
#pragma once

#include <span>

#include <Eigen/Core>

#include "foothold/patch/patch.h"

namespace foothold::internal {

/// @throws std::invalid_argument unless yaw and offset are finite and the tolerance is a
///     finite value > 0.
void RequireLocalizeArguments(double yaw_rad, const Eigen::Vector2d& offset_L, double tolerance_m);

/// @throws std::invalid_argument if a vertex of the convex polygon `footprint_L` lies outside
///     the domain of a sphere (|u| <= 1/|k|) or cylinder (|y| <= 1/|k|) patch.
void RequirePolygonInDomain(const Patch& patch, std::span<const Eigen::Vector2d> footprint_L);

/// @throws std::invalid_argument if the disk of `radius_m` about `centre_L` leaves the domain
///     of a sphere or cylinder patch.
void RequireDiskInDomain(const Patch& patch, double radius_m, const Eigen::Vector2d& centre_L);

}  // namespace foothold::internal
