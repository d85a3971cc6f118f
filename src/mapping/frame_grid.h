// Private: a frame's points bucketed by ground cells, for judging map footholds against the frame
// (mapper.h, step 3) without a radius search per foothold.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"
#include "foothold/map/ground_frame.h"

namespace foothold::internal {

/// Every s-th valid point of cloud_W (s = ceil(valid / max_points), max_points >= 1) whose
/// ground position lies in the box [clip_lo_G, clip_hi_G] (m; infinite bounds allowed), in index
/// order.
std::vector<Eigen::Vector3f> SampleGroundPoints(const PointCloud& cloud_W,
                                                const GroundFrame& ground,
                                                const Eigen::Vector2d& clip_lo_G,
                                                const Eigen::Vector2d& clip_hi_G,
                                                std::size_t max_points);

class FrameGrid {
 public:
  /// Buckets the points into square cells of about cell_m over their ground bounds (larger
  /// cells when those would need more than kMaxCells). Three passes: bounds, counts, placement.
  FrameGrid(std::span<const Eigen::Vector3f> points_W, const GroundFrame& ground, double cell_m);

  static constexpr std::size_t kMaxCells = std::size_t{1} << 20;

  /// Calls visit(p_W) for each point within ground distance radius_m of g_G.
  template <typename Visit>
  void ForEachNear(const Eigen::Vector2d& g_G, double radius_m, Visit&& visit) const {
    if (cells_x_ == 0) return;
    const Eigen::Vector2d lo = ((g_G - lo_G_).array() - radius_m) / cell_m_;
    const Eigen::Vector2d hi = ((g_G - lo_G_).array() + radius_m) / cell_m_;
    const long x0 = std::max(0L, static_cast<long>(std::floor(lo.x())));
    const long y0 = std::max(0L, static_cast<long>(std::floor(lo.y())));
    const long x1 =
        std::min(static_cast<long>(cells_x_) - 1, static_cast<long>(std::floor(hi.x())));
    const long y1 =
        std::min(static_cast<long>(cells_y_) - 1, static_cast<long>(std::floor(hi.y())));
    const double r2 = radius_m * radius_m;
    for (long y = y0; y <= y1; ++y) {
      for (long x = x0; x <= x1; ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * cells_x_ + static_cast<std::size_t>(x);
        for (std::uint32_t i = start_[c]; i < start_[c + 1]; ++i) {
          if ((ground_[i].cast<double>() - g_G).squaredNorm() <= r2) visit(points_[i]);
        }
      }
    }
  }

  /// The points bucketed.
  std::size_t size() const { return points_.size(); }

 private:
  Eigen::Vector2d lo_G_ = Eigen::Vector2d::Zero();
  double cell_m_ = 1.0;
  std::size_t cells_x_ = 0, cells_y_ = 0;
  std::vector<std::uint32_t> start_;  // cells_x_ * cells_y_ + 1 offsets into the arrays below
  std::vector<Eigen::Vector3f> points_;
  std::vector<Eigen::Vector2f> ground_;
};

}  // namespace foothold::internal
