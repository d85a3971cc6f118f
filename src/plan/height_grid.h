// Terrain heights on the ground plane (internal to the planner): points binned into square
// ground cells, each cell's points kept sorted by height, for the two questions the planner
// asks: the highest point, or the nearest, within a height window near a ground point (a cloud
// source's seeds), and the highest point within a corridor about a ground segment (the swing
// check).
//
// Layout: every cell's entries lie contiguous in one array (highest first), found through a
// dense table over the bounding box of the occupied cells when that box holds at most
// kDenseCellsPerPoint cells per point (plus 1024) (a camera frame, a map), else through a hash map
// (a lidar's sparse far returns). One array and a table lookup per cell instead of a hash lookup
// and a separate allocation per cell: the planner asks these questions for every step it tries.
// A cell's entries are sorted when a query first reads them (a plan reads a small share of a
// frame's cells), so queries are not safe from several threads at once.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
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
  /// @throws std::invalid_argument unless cell_m is finite and > 0 and there are fewer than
  ///     2^32 points.
  HeightGrid(const GroundFrame& ground, std::span<const Eigen::Vector3f> points_W, double cell_m);

  /// The index (into points_W) of the highest point with height in [lo_m, hi_m] among the cells
  /// within radius_m (ground distance of the point) of g_G; absent when there is none.
  /// @throws std::invalid_argument unless radius_m is finite and >= 0 and neither bound is NaN.
  std::optional<std::size_t> HighestIn(const Eigen::Vector2d& g_G, double radius_m, double lo_m,
                                       double hi_m) const;

  /// The index of the point with height in [lo_m, hi_m] nearest g_G on the ground (ties: the
  /// lower index) among those within radius_m of it; absent when there is none.
  /// @throws std::invalid_argument as HighestIn.
  std::optional<std::size_t> NearestIn(const Eigen::Vector2d& g_G, double radius_m, double lo_m,
                                       double hi_m) const;

  /// The highest height of a point within half_width_m of the ground segment [a_G, b_G]
  /// (-infinity when there is none).
  /// @throws std::invalid_argument unless half_width_m is finite and >= 0.
  double MaxAlong(const Eigen::Vector2d& a_G, const Eigen::Vector2d& b_G,
                  double half_width_m) const;

  /// Calls visit(g_G, height_m) for the highest point of each cell within radius_m (ground
  /// distance of the point) of g_G.
  template <typename Visit>
  void ForEachCellTop(const Eigen::Vector2d& g_G, double radius_m, Visit visit) const {
    const double r2 = radius_m * radius_m;
    for (std::int64_t i = Coord(g_G.x() - radius_m); i <= Coord(g_G.x() + radius_m); ++i) {
      for (std::int64_t j = Coord(g_G.y() - radius_m); j <= Coord(g_G.y() + radius_m); ++j) {
        for (const Entry& e : Cell(i, j)) {
          const Eigen::Vector2d g = e.g.cast<double>();
          if ((g - g_G).squaredNorm() > r2) continue;
          visit(g, static_cast<double>(e.height));
          break;  // highest first
        }
      }
    }
  }

  double cell_m() const { return cell_m_; }

  /// At most this many cells per point in the bounding box for the dense table.
  static constexpr std::int64_t kDenseCellsPerPoint = 4;

 private:
  struct Entry {
    float height;
    std::uint32_t index;
    Eigen::Vector2f g;
  };
  std::int64_t Coord(double c) const {
    return static_cast<std::int64_t>(std::clamp(std::floor(c / cell_m_), -2.0e9, 2.0e9));
  }
  static std::int64_t Key(std::int64_t i, std::int64_t j) { return i * 4294967296LL + j; }
  // The entries of cell (i, j), highest first (empty where the cell holds no point).
  std::span<const Entry> Cell(std::int64_t i, std::int64_t j) const {
    std::size_t slot = 0;
    if (dense_) {
      if (i < i0_ || i >= i0_ + ni_ || j < j0_ || j >= j0_ + nj_) return {};
      slot = static_cast<std::size_t>((i - i0_) * nj_ + (j - j0_));
    } else {
      const auto it = sparse_.find(Key(i, j));
      if (it == sparse_.end()) return {};
      slot = it->second;
    }
    const auto first = entries_.begin() + begin_[slot], last = entries_.begin() + begin_[slot + 1];
    if (!sorted_[slot]) {
      std::sort(first, last, [](const Entry& a, const Entry& b) {
        return a.height != b.height ? a.height > b.height : a.index < b.index;
      });
      sorted_[slot] = 1;
    }
    return std::span<const Entry>(first, last);
  }

  double cell_m_;
  // Every cell's entries, contiguous; a cell's slot s holds entries_[begin_[s], begin_[s + 1]),
  // highest first (ties: lower index first) once sorted_[s].
  mutable std::vector<Entry> entries_;
  std::vector<std::uint32_t> begin_;
  mutable std::vector<char> sorted_;
  // Slots: dense over cells [i0_, i0_ + ni_) x [j0_, j0_ + nj_), row-major; else by hash.
  bool dense_ = true;
  std::int64_t i0_ = 0, j0_ = 0, ni_ = 0, nj_ = 0;
  std::unordered_map<std::int64_t, std::uint32_t> sparse_;
};

}  // namespace foothold::internal
