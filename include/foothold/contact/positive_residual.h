// The positive residual of a contact (paper Sec. V-B): how far cloud points rise above the
// sole, i.e. how much of the real surface the placed foot would hit before its planned pose.
#pragma once

#include <cstddef>
#include <limits>
#include <span>

#include <Eigen/Core>

#include "foothold/contact/foot.h"
#include "foothold/geometry/pose.h"

namespace foothold {

/// The paper's risk threshold (Sec. V-B): the mean positive residual of good contacts, 3.17 mm.
inline constexpr double kDefaultPositiveResidualThreshold_m = 3.17e-3;

struct PositiveResidual {
  /// Cloud points whose projection onto the sole plane lies in the footprint.
  std::size_t points_in_footprint = 0;
  /// Of those, the points above the sole (height > 0).
  std::size_t points_above = 0;
  /// RMS of the heights of the points above (m); 0 when there are none.
  double rms_m = 0.0;
  /// Largest height of a point in the footprint (m), possibly negative; NaN when none.
  double max_height_m = std::numeric_limits<double>::quiet_NaN();
  /// The threshold used (m) and whether the residual exceeds it: rms_m > threshold_m.
  double threshold_m = kDefaultPositiveResidualThreshold_m;
  bool risky = false;
};

/// The half sides (m) of the box about the sole frame's origin, along its x and y axes, that
/// holds `foot`'s footprint: a rectangle's own, else the footprint radius. Only the points over
/// it count in the residual (NeighborhoodIndex::RadiusOverBox finds them with the ball).
Eigen::Vector2d FootprintHalfBox(const Foot& foot);

/// The positive residual of `foot` placed at X_WS (sole frame S in the world W) against
/// `cloud_W` (world, m). A point's height is z_S - foot.SoleHeight(x_S, y_S), its height
/// above the sole's lower surface; non-finite points are skipped.
/// @throws std::invalid_argument unless threshold_m is finite and >= 0.
PositiveResidual ComputePositiveResidual(const Foot& foot, const Pose& X_WS,
                                         std::span<const Eigen::Vector3f> cloud_W,
                                         double threshold_m = kDefaultPositiveResidualThreshold_m);

/// The same over the points cloud_W[i] for i in `indices` (such as a radius search's result),
/// without copying them: equal to the call above on those points in that order.
/// @throws std::invalid_argument as above, or naming the first index >= cloud_W.size().
PositiveResidual ComputePositiveResidual(const Foot& foot, const Pose& X_WS,
                                         std::span<const Eigen::Vector3f> cloud_W,
                                         std::span<const std::size_t> indices,
                                         double threshold_m = kDefaultPositiveResidualThreshold_m);

}  // namespace foothold
