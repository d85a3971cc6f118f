#include "plan/height_grid.h"

#include <limits>
#include <numbers>
#include <string>

#include "foothold/common/error.h"

namespace foothold::internal {
namespace {

// The arguments of HighestIn and NearestIn.
void RequireWindowQuery(double radius_m, double lo_m, double hi_m) {
  RequireValue(std::isfinite(radius_m) && radius_m >= 0.0, "radius_m", radius_m,
               "must be a finite length >= 0 (m)");
  RequireValue(!std::isnan(lo_m) && !std::isnan(hi_m), "height window",
               std::to_string(lo_m) + ", " + std::to_string(hi_m), "must not be NaN (m)");
}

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
  RequireValue(static_cast<std::uint64_t>(points_W.size()) < (std::uint64_t{1} << 32),
               "points_W.size", points_W.size(),
               "must be < 2^32 (the grid keeps 32-bit point indices)");
  // Each point's cell once (clamped to +-2e9, so it fits 32 bits), with the bounding box of the
  // cells; then each point's slot and the slots' counts; then each entry written once into its
  // place (a counting sort). Memory first touched costs more than the arithmetic (the grid is
  // built afresh for each frame), so the passes keep 12 bytes a point besides the entries, and
  // the entries' coordinates are computed again in the last pass (the same expression).
  // A point's cell is that of the float ground point its entry keeps (the one the queries
  // test), so that a query visiting the cells of a square visits every entry inside it.
  const auto entry_of = [&](std::size_t k) {
    const Eigen::Vector3d p = points_W[k].cast<double>();
    return Entry{static_cast<float>(ground.Height(p)), static_cast<std::uint32_t>(k),
                 ground.Ground(p).cast<float>()};
  };
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::array<std::int32_t, 2>> cells(points_W.size());
  std::int64_t n = 0;
  std::int64_t i_lo = std::numeric_limits<std::int64_t>::max(), i_hi = -i_lo;
  std::int64_t j_lo = i_lo, j_hi = -i_lo;
  for (std::size_t k = 0; k < points_W.size(); ++k) {
    if (!points_W[k].allFinite()) continue;
    const Eigen::Vector2d g = entry_of(k).g.cast<double>();
    const std::int64_t ci = Coord(g.x()), cj = Coord(g.y());
    cells[k] = {static_cast<std::int32_t>(ci), static_cast<std::int32_t>(cj)};
    i_lo = std::min(i_lo, ci);
    i_hi = std::max(i_hi, ci);
    j_lo = std::min(j_lo, cj);
    j_hi = std::max(j_hi, cj);
    ++n;
  }
  std::vector<std::uint32_t> slot(points_W.size(), kNone);
  std::size_t slots = 0;
  // ni * nj <= kDenseCellsPerPoint n + 1024, tested without the product (which may overflow),
  // and slots that fit the 32-bit offsets.
  const std::int64_t dense_limit = kDenseCellsPerPoint * n + 1024;
  if (n > 0 && dense_limit < (std::int64_t{1} << 32) &&
      (i_hi - i_lo + 1) <= dense_limit / (j_hi - j_lo + 1)) {
    i0_ = i_lo;
    j0_ = j_lo;
    ni_ = i_hi - i_lo + 1;
    nj_ = j_hi - j_lo + 1;
    slots = static_cast<std::size_t>(ni_ * nj_);
    for (std::size_t k = 0; k < points_W.size(); ++k) {
      if (!points_W[k].allFinite()) continue;
      slot[k] = static_cast<std::uint32_t>((cells[k][0] - i0_) * nj_ + (cells[k][1] - j0_));
    }
  } else if (n > 0) {
    dense_ = false;
    for (std::size_t k = 0; k < points_W.size(); ++k) {
      if (!points_W[k].allFinite()) continue;
      slot[k] =
          sparse_.emplace(Key(cells[k][0], cells[k][1]), static_cast<std::uint32_t>(sparse_.size()))
              .first->second;
    }
    slots = sparse_.size();
  }
  begin_.assign(slots + 1, 0);
  for (const std::uint32_t s : slot) {
    if (s != kNone) ++begin_[s + 1];
  }
  for (std::size_t s = 0; s < slots; ++s) begin_[s + 1] += begin_[s];
  entries_.resize(static_cast<std::size_t>(n));
  std::vector<std::uint32_t> next(begin_.begin(), begin_.end() - 1);
  for (std::size_t k = 0; k < points_W.size(); ++k) {
    if (slot[k] == kNone) continue;
    entries_[next[slot[k]]++] = entry_of(k);
  }
  sorted_.assign(slots, 0);
}

std::optional<std::size_t> HeightGrid::HighestIn(const Eigen::Vector2d& g_G, double radius_m,
                                                 double lo_m, double hi_m) const {
  RequireWindowQuery(radius_m, lo_m, hi_m);
  std::optional<std::size_t> best;
  float best_height = -std::numeric_limits<float>::infinity();
  const double r2 = radius_m * radius_m;
  for (std::int64_t i = Coord(g_G.x() - radius_m); i <= Coord(g_G.x() + radius_m); ++i) {
    for (std::int64_t j = Coord(g_G.y() - radius_m); j <= Coord(g_G.y() + radius_m); ++j) {
      for (const Entry& e : Cell(i, j)) {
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

std::optional<std::size_t> HeightGrid::NearestIn(const Eigen::Vector2d& g_G, double radius_m,
                                                 double lo_m, double hi_m) const {
  RequireWindowQuery(radius_m, lo_m, hi_m);
  std::optional<std::size_t> best;
  double best_d2 = radius_m * radius_m;
  for (std::int64_t i = Coord(g_G.x() - radius_m); i <= Coord(g_G.x() + radius_m); ++i) {
    for (std::int64_t j = Coord(g_G.y() - radius_m); j <= Coord(g_G.y() + radius_m); ++j) {
      for (const Entry& e : Cell(i, j)) {
        if (e.height < lo_m) break;  // sorted highest first
        if (e.height > hi_m) continue;
        const double d2 = (e.g.cast<double>() - g_G).squaredNorm();
        if (d2 < best_d2 || (d2 == best_d2 && (!best || e.index < *best))) {
          best_d2 = d2;
          best = e.index;
        }
      }
    }
  }
  return best;
}

double HeightGrid::MaxAlong(const Eigen::Vector2d& a_G, const Eigen::Vector2d& b_G,
                            double half_width_m) const {
  RequireValue(std::isfinite(half_width_m) && half_width_m >= 0.0, "half_width_m", half_width_m,
               "must be a finite length >= 0 (m)");
  const Eigen::Vector2d lo = a_G.cwiseMin(b_G).array() - half_width_m;
  const Eigen::Vector2d hi = a_G.cwiseMax(b_G).array() + half_width_m;
  const double w2 = half_width_m * half_width_m;
  // A cell none of whose points can lie in the corridor: its centre farther from the segment
  // than the half width plus the cell's half diagonal (with a margin for the float ground
  // coordinates the entries keep).
  const double skip = half_width_m + cell_m_ * (0.5 * std::numbers::sqrt2 + 1e-6) +
                      1e-6 * (lo.cwiseAbs().sum() + hi.cwiseAbs().sum());
  // Cells at the clamp (+-2e9, Coord) hold every point beyond it, far from their centre.
  const auto clamped = [](std::int64_t c) { return c <= -2000000000 || c >= 2000000000; };
  double best = -std::numeric_limits<double>::infinity();
  for (std::int64_t i = Coord(lo.x()); i <= Coord(hi.x()); ++i) {
    for (std::int64_t j = Coord(lo.y()); j <= Coord(hi.y()); ++j) {
      const std::span<const Entry> cell = Cell(i, j);
      if (cell.empty() || cell.front().height <= best) continue;
      const Eigen::Vector2d centre((static_cast<double>(i) + 0.5) * cell_m_,
                                   (static_cast<double>(j) + 0.5) * cell_m_);
      if (!clamped(i) && !clamped(j) && SegmentDistance2(centre, a_G, b_G) > skip * skip) {
        continue;
      }
      for (const Entry& e : cell) {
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
