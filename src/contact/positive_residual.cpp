#include "foothold/contact/positive_residual.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "foothold/common/error.h"
#include "foothold/contact/rectangular_foot.h"

namespace foothold {
namespace {

// FootprintHalfBox with the foot's type known.
Eigen::Vector2d FootprintBox(const RectangularFoot& foot) {
  return {foot.length_m() / 2.0, foot.width_m() / 2.0};
}
Eigen::Vector2d FootprintBox(const Foot& foot) {
  return Eigen::Vector2d::Constant(foot.FootprintRadius());
}

// The residual over point(0), .., point(n - 1). FootType is the foot's dynamic type when it is a
// final class (Dispatch), so that its per-point InFootprint and SoleHeight inline.
template <typename FootType, typename PointAt>
PositiveResidual Compute(const FootType& foot, const Pose& X_WS, std::size_t n, PointAt point,
                         double threshold_m) {
  RequireValue(std::isfinite(threshold_m) && threshold_m >= 0.0, "positive residual threshold",
               threshold_m, "must be finite and >= 0 (m)");
  PositiveResidual out;
  out.threshold_m = threshold_m;
  // Counted in locals: out's fields would be stored back on every point.
  std::size_t in_footprint = 0;
  std::size_t above = 0;
  double sum_sq = 0.0;
  double highest = -std::numeric_limits<double>::infinity();
  // p_S = R^T (p_W - t) a row at a time: most points of a search ball lie outside the
  // footprint's box on x or y, and need neither the other rows nor the footprint test.
  const Eigen::Matrix3d R_SW = X_WS.R().transpose();
  const Eigen::Vector2d box = FootprintBox(foot);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f& p = point(k);
    if (!p.allFinite()) continue;
    const Eigen::Vector3d d = p.cast<double>() - X_WS.t();
    const double x = R_SW.row(0).dot(d);
    if (std::abs(x) > box.x()) continue;
    const double y = R_SW.row(1).dot(d);
    if (std::abs(y) > box.y()) continue;
    const Eigen::Vector2d xy(x, y);
    if (!foot.InFootprint(xy)) continue;
    const double height = R_SW.row(2).dot(d) - foot.SoleHeight(xy);
    ++in_footprint;
    highest = std::max(highest, height);
    if (height > 0.0) {
      ++above;
      sum_sq += height * height;
    }
  }
  out.points_in_footprint = in_footprint;
  out.points_above = above;
  if (out.points_in_footprint > 0) out.max_height_m = highest;
  if (out.points_above > 0) out.rms_m = std::sqrt(sum_sq / static_cast<double>(out.points_above));
  out.risky = out.rms_m > threshold_m;
  return out;
}

// Compute with the rectangular sole's type known (the common foot), else through Foot.
template <typename PointAt>
PositiveResidual Dispatch(const Foot& foot, const Pose& X_WS, std::size_t n, PointAt point,
                          double threshold_m) {
  if (const auto* rect = dynamic_cast<const RectangularFoot*>(&foot)) {
    return Compute(*rect, X_WS, n, point, threshold_m);
  }
  return Compute(foot, X_WS, n, point, threshold_m);
}

}  // namespace

Eigen::Vector2d FootprintHalfBox(const Foot& foot) {
  if (const auto* rect = dynamic_cast<const RectangularFoot*>(&foot)) return FootprintBox(*rect);
  return FootprintBox(foot);
}

PositiveResidual ComputePositiveResidual(const Foot& foot, const Pose& X_WS,
                                         std::span<const Eigen::Vector3f> cloud_W,
                                         double threshold_m) {
  return Dispatch(
      foot, X_WS, cloud_W.size(),
      [&](std::size_t k) -> const Eigen::Vector3f& { return cloud_W[k]; }, threshold_m);
}

PositiveResidual ComputePositiveResidual(const Foot& foot, const Pose& X_WS,
                                         std::span<const Eigen::Vector3f> cloud_W,
                                         std::span<const std::size_t> indices, double threshold_m) {
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (indices[k] >= cloud_W.size()) {
      ThrowInvalid("indices[" + std::to_string(k) + "]", std::to_string(indices[k]),
                   "must be < cloud_W.size() = " + std::to_string(cloud_W.size()));
    }
  }
  return Dispatch(
      foot, X_WS, indices.size(),
      [&](std::size_t k) -> const Eigen::Vector3f& { return cloud_W[indices[k]]; }, threshold_m);
}

}  // namespace foothold
