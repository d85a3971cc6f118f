#include "foothold/contact/positive_residual.h"

#include <algorithm>
#include <cmath>

#include "foothold/common/error.h"

namespace foothold {

PositiveResidual ComputePositiveResidual(const Foot& foot, const Pose& X_WS,
                                         std::span<const Eigen::Vector3f> cloud_W,
                                         double threshold_m) {
  RequireValue(std::isfinite(threshold_m) && threshold_m >= 0.0, "positive residual threshold",
               threshold_m, "must be finite and >= 0 (m)");
  PositiveResidual out;
  out.threshold_m = threshold_m;
  double sum_sq = 0.0;
  double highest = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3f& p : cloud_W) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d p_S = X_WS.ToLocal(p.cast<double>());
    const Eigen::Vector2d xy = p_S.head<2>();
    if (!foot.InFootprint(xy)) continue;
    const double height = p_S.z() - foot.SoleHeight(xy);
    ++out.points_in_footprint;
    highest = std::max(highest, height);
    if (height > 0.0) {
      ++out.points_above;
      sum_sq += height * height;
    }
  }
  if (out.points_in_footprint > 0) out.max_height_m = highest;
  if (out.points_above > 0) out.rms_m = std::sqrt(sum_sq / static_cast<double>(out.points_above));
  out.risky = out.rms_m > threshold_m;
  return out;
}

}  // namespace foothold
