// Terrain heights on the ground plane (internal to the planner): points binned into square
// ground cells, each cell's points kept sorted by height, for the two questions the planner
// asks: the highest point within a height window near a ground point (a cloud source's seed),
// and the highest point within a corridor about a ground segment (the swing check).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "foothold/map/ground_frame.h"

namespace foothold::internal {

class HeightGrid {
 public:
  /// Bins the finite points of points_W (m) into cells of cell_m (> 0) of `ground`.
  HeightGrid(const GroundFrame& ground, std::span<const Eigen::Vector3f> points_W, double cell_m);

  /// The index (into points_W) of the highest point with height in [lo_m, hi_m] among the cells
  /// within radius_m (ground distance of the point) of g_G; absent when there is none.
  std::optional<std::size_t> HighestIn(const Eigen::Vector2d& g_G, double radius_m, double lo_m,
                                       double hi_m) const;

  /// The highest height of a point within half_width_m of the ground segment [a_G, b_G]
  /// (-infinity when there is none).
  double MaxAlong(const Eigen::Vector2d& a_G, const Eigen::Vector2d& b_G,
                  double half_width_m) const;

  /// Calls visit(g_G, height_m) for the highest point of each cell within radius_m (ground
  /// distance of the point) of g_G.
  template <typename Visit>
  void ForEachCellTop(const Eigen::Vector2d& g_G, double radius_m, Visit visit) const {
    const double r2 = radius_m * radius_m;
    for (std::int64_t i = Coord(g_G.x() - radius_m); i <= Coord(g_G.x() + radius_m); ++i) {
      for (std::int64_t j = Coord(g_G.y() - radius_m); j <= Coord(g_G.y() + radius_m); ++j) {
        const auto it = cells_.find(Key(i, j));
        if (it == cells_.end()) continue;
        for (const Entry& e : it->second) {
          const Eigen::Vector2d g = e.g.cast<double>();
          if ((g - g_G).squaredNorm() > r2) continue;
          visit(g, static_cast<double>(e.height));
          break;  // highest first
        }
      }
    }
  }

  double cell_m() const { return cell_m_; }

 private:
  struct Entry {
    float height;
    std::uint32_t index;
    Eigen::Vector2f g;
  };
  std::int64_t Key(std::int64_t i, std::int64_t j) const { return i * 4294967296LL + j; }
  std::int64_t Coord(double c) const;

  double cell_m_;
  // Each cell's entries, highest first.
  std::unordered_map<std::int64_t, std::vector<Entry>> cells_;
};

}  // namespace foothold::internal
