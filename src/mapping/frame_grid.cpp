#include "mapping/frame_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foothold::internal {

std::vector<Eigen::Vector3f> SampleGroundPoints(const PointCloud& cloud_W,
                                                const GroundFrame& ground,
                                                const Eigen::Vector2d& clip_lo_G,
                                                const Eigen::Vector2d& clip_hi_G,
                                                std::size_t max_points) {
  std::vector<Eigen::Vector3f> out;
  const std::size_t valid = CountValidPoints(cloud_W);
  if (valid == 0 || max_points == 0) return out;
  const std::size_t stride = std::max<std::size_t>(1, (valid + max_points - 1) / max_points);
  out.reserve(valid / stride + 1);
  std::size_t seen = 0;
  for (const Eigen::Vector3f& p : cloud_W.points) {
    if (!IsValidPoint(p)) continue;
    if (seen++ % stride != 0) continue;
    const Eigen::Vector2d g = ground.Ground(p.cast<double>());
    if ((g.array() < clip_lo_G.array()).any() || (g.array() > clip_hi_G.array()).any()) continue;
    out.push_back(p);
  }
  return out;
}

FrameGrid::FrameGrid(std::span<const Eigen::Vector3f> points_W, const GroundFrame& ground,
                     double cell_m) {
  if (points_W.empty()) return;
  // Pass 1: the ground positions and their bounds.
  std::vector<Eigen::Vector2d> g(points_W.size());
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (std::size_t k = 0; k < points_W.size(); ++k) {
    g[k] = ground.Ground(points_W[k].cast<double>());
    lo = lo.cwiseMin(g[k]);
    hi = hi.cwiseMax(g[k]);
  }
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(cell_m);
  // Grow the cells until the box needs at most kMaxCells of them.
  cell_m_ = std::max(cell_m, std::sqrt(extent.x() * extent.y() / static_cast<double>(kMaxCells)));
  const auto count = [&](double e) {
    return static_cast<std::size_t>(std::floor(e / cell_m_)) + 1;  // the top edge included
  };
  while (count(extent.x()) * count(extent.y()) > kMaxCells) cell_m_ *= 1.25;
  cells_x_ = count(extent.x());
  cells_y_ = count(extent.y());
  lo_G_ = lo;
  // Pass 2: the cell of each point, and the count per cell.
  std::vector<std::uint32_t> cell_of(points_W.size());
  start_.assign(cells_x_ * cells_y_ + 1, 0);
  for (std::size_t k = 0; k < points_W.size(); ++k) {
    const Eigen::Vector2d c = (g[k] - lo) / cell_m_;
    const std::size_t cx = std::min(cells_x_ - 1, static_cast<std::size_t>(c.x()));
    const std::size_t cy = std::min(cells_y_ - 1, static_cast<std::size_t>(c.y()));
    cell_of[k] = static_cast<std::uint32_t>(cy * cells_x_ + cx);
    ++start_[cell_of[k] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  // Pass 3: each point into its cell's range, in order.
  points_.resize(points_W.size());
  ground_.resize(points_W.size());
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < points_W.size(); ++k) {
    const std::uint32_t slot = next[cell_of[k]]++;
    points_[slot] = points_W[k];
    ground_[slot] = g[k].cast<float>();
  }
}

}  // namespace foothold::internal
