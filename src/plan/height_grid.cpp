#include "plan/height_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foothold/common/error.h"

namespace foothold::internal {
namespace {

// Squared distance from p to the segment [a, b].
double SegmentDistance2(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

}  // namespace

HeightGrid::HeightGrid(const GroundFrame& ground, std::span<const Eigen::Vector3f> points_W,
                       double cell_m)
    : cell_m_(cell_m) {
  RequireValue(std::isfinite(cell_m) && cell_m > 0.0, "cell_m", cell_m,
               "must be a finite length > 0 (m)");
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    const Eigen::Vector3d p = points_W[i].cast<double>();
    if (!p.allFinite()) continue;
    const Eigen::Vector2d g = ground.Ground(p);
    cells_[Key(Coord(g.x()), Coord(g.y()))].push_back(
        {static_cast<float>(ground.Height(p)), static_cast<std::uint32_t>(i), g.cast<float>()});
  }
  for (auto& [key, entries] : cells_) {
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return a.height != b.height ? a.height > b.height : a.index < b.index;
    });
  }
}

std::int64_t HeightGrid::Coord(double c) const {
  return static_cast<std::int64_t>(std::clamp(std::floor(c / cell_m_), -2.0e9, 2.0e9));
}

std::optional<std::size_t> HeightGrid::HighestIn(const Eigen::Vector2d& g_G, double radius_m,
                                                 double lo_m, double hi_m) const {
  std::optional<std::size_t> best;
  float best_height = -std::numeric_limits<float>::infinity();
  const double r2 = radius_m * radius_m;
  for (std::int64_t i = Coord(g_G.x() - radius_m); i <= Coord(g_G.x() + radius_m); ++i) {
    for (std::int64_t j = Coord(g_G.y() - radius_m); j <= Coord(g_G.y() + radius_m); ++j) {
      const auto it = cells_.find(Key(i, j));
      if (it == cells_.end()) continue;
      for (const Entry& e : it->second) {
        if (e.height < lo_m) break;  // sorted highest first
        if (e.height > hi_m || (e.g.cast<double>() - g_G).squaredNorm() > r2) continue;
        if (e.height > best_height || (e.height == best_height && e.index < *best)) {
          best_height = e.height;
          best = e.index;
        }
        break;  // the highest in the window of this cell
      }
    }
  }
  return best;
}

double HeightGrid::MaxAlong(const Eigen::Vector2d& a_G, const Eigen::Vector2d& b_G,
                            double half_width_m) const {
  const Eigen::Vector2d lo = a_G.cwiseMin(b_G).array() - half_width_m;
  const Eigen::Vector2d hi = a_G.cwiseMax(b_G).array() + half_width_m;
  const double w2 = half_width_m * half_width_m;
  double best = -std::numeric_limits<double>::infinity();
  for (std::int64_t i = Coord(lo.x()); i <= Coord(hi.x()); ++i) {
    for (std::int64_t j = Coord(lo.y()); j <= Coord(hi.y()); ++j) {
      const auto it = cells_.find(Key(i, j));
      if (it == cells_.end()) continue;
      for (const Entry& e : it->second) {
        if (e.height <= best) break;
        if (SegmentDistance2(e.g.cast<double>(), a_G, b_G) <= w2) {
          best = e.height;
          break;
        }
      }
    }
  }
  return best;
}

}  // namespace foothold::internal
