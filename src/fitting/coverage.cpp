#include "foothold/fitting/coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "fitting/cell_overlap.h"
#include "foothold/common/error.h"

namespace foothold {
namespace {

using internal::CellOverlapArea;

constexpr double kMaxCells = 1e7;

void Validate(const CoverageOptions& o) {
  RequireValue(std::isfinite(o.cell_size_m) && o.cell_size_m >= 0.0, "CoverageOptions.cell_size_m",
               o.cell_size_m, "must be finite and >= 0 (m; 0 picks it from target_cells)");
  RequireValue(o.target_cells >= 1, "CoverageOptions.target_cells", o.target_cells, "must be >= 1");
  RequireValue(std::isfinite(o.inside_threshold) && o.inside_threshold >= 0.0,
               "CoverageOptions.inside_threshold", o.inside_threshold, "must be finite and >= 0");
  RequireValue(std::isfinite(o.outside_threshold) && o.outside_threshold >= 0.0,
               "CoverageOptions.outside_threshold", o.outside_threshold, "must be finite and >= 0");
  RequireValue(o.ball_center_W.allFinite(), "CoverageOptions.ball_center_W",
               o.ball_center_W.transpose(), "must be finite (m)");
  RequireValue(o.ball_radius_m >= 0.0, "CoverageOptions.ball_radius_m", o.ball_radius_m,
               "must be >= 0 (m; infinity: no ball)");
}

}  // namespace

CoverageResult ComputeCoverage(const Patch& patch, std::span<const Eigen::Vector3d> points_W,
                               const CoverageOptions& options) {
  Validate(options);
  RequireValue(!points_W.empty(), "points_W.size", 0, "the coverage test needs points");
  const Boundary& boundary = patch.boundary();
  const auto [box_lo, box_hi] = boundary.BoundingBox();
  const double box_area = (box_hi - box_lo).prod();
  const double w =
      options.cell_size_m > 0.0 ? options.cell_size_m : std::sqrt(box_area / options.target_cells);
  const double ni_d = std::floor(box_hi.x() / w) - std::floor(box_lo.x() / w) + 1.0;
  const double nj_d = std::floor(box_hi.y() / w) - std::floor(box_lo.y() / w) + 1.0;
  RequireValue(ni_d * nj_d <= kMaxCells, "CoverageOptions.cell_size_m", w,
               "gives more than 1e7 cells over the boundary");
  const auto i0 = static_cast<std::int64_t>(std::floor(box_lo.x() / w));
  const auto j0 = static_cast<std::int64_t>(std::floor(box_lo.y() / w));
  const auto ni = static_cast<std::int64_t>(ni_d);
  const auto nj = static_cast<std::int64_t>(nj_d);

  // Count the points per cell: a dense grid over the boundary's box, a sorted list outside it
  // (those cells lie entirely outside the boundary).
  std::vector<int> inside_count(static_cast<std::size_t>(ni * nj), 0);
  std::vector<int> outside_count(inside_count.size(), 0);
  std::vector<std::int64_t> far_cells;
  // u = (R^T (p - t)).xy, with scalars in the order Eigen's product sums (vector code here
  // reloads values just stored one by one, which stalls on store forwarding).
  const Eigen::Matrix3d& R = patch.pose().R();
  const Eigen::Vector3d& t = patch.pose().t();
  for (std::size_t n = 0; n < points_W.size(); ++n) {
    const Eigen::Vector3d& p = points_W[n];
    if (!p.allFinite()) {
      ThrowInvalid("points_W[" + std::to_string(n) + "]", "non-finite", "must be finite (m)");
    }
    const double dx = p.x() - t.x();
    const double dy = p.y() - t.y();
    const double dz = p.z() - t.z();
    const Eigen::Vector2d u(R(0, 0) * dx + R(1, 0) * dy + R(2, 0) * dz,
                            R(0, 1) * dx + R(1, 1) * dy + R(2, 1) * dz);
    const double fi = std::floor(u.x() / w) - static_cast<double>(i0);
    const double fj = std::floor(u.y() / w) - static_cast<double>(j0);
    if (fi >= 0.0 && fi < ni_d && fj >= 0.0 && fj < nj_d) {
      const std::size_t c = static_cast<std::size_t>(fj) * static_cast<std::size_t>(ni) +
                            static_cast<std::size_t>(fi);
      if (boundary.Contains(u)) {
        ++inside_count[c];
      } else {
        ++outside_count[c];
      }
    } else {
      // Far cells: key the cell by its clamped indices (a point this far is outside anyway).
      const double ci = std::clamp(fi, -2e9, 2e9);
      const double cj = std::clamp(fj, -2e9, 2e9);
      far_cells.push_back((static_cast<std::int64_t>(ci) << 32) ^
                          (static_cast<std::int64_t>(cj) & 0xffffffffLL));
    }
  }

  // Rules 7 and 8: the ball's centre in the local xy plane.
  const bool has_ball = std::isfinite(options.ball_radius_m);
  const Eigen::Vector2d ball_L = (R.transpose() * (options.ball_center_W - t)).head<2>();
  const double ball_r2 = options.ball_radius_m * options.ball_radius_m;
  CoverageResult result;
  result.cell_size_m = w;
  const double cell_area = w * w;
  result.expected_per_cell = static_cast<double>(points_W.size()) * cell_area / boundary.Area();
  const double t_in = options.inside_threshold * result.expected_per_cell;
  const double t_out = options.outside_threshold * result.expected_per_cell;
  for (std::int64_t j = 0; j < nj; ++j) {
    for (std::int64_t i = 0; i < ni; ++i) {
      const Eigen::Vector2d lo(static_cast<double>(i0 + i) * w, static_cast<double>(j0 + j) * w);
      const Eigen::Vector2d hi = lo + Eigen::Vector2d(w, w);
      const double overlap = CellOverlapArea(boundary, lo, hi);
      const double a_in = std::min(overlap / cell_area, 1.0);
      const double a_out = 1.0 - a_in;
      // The cell's nearest and farthest points to the ball's centre (rules 7 and 8).
      const double gx = std::max({lo.x() - ball_L.x(), 0.0, ball_L.x() - hi.x()});
      const double gy = std::max({lo.y() - ball_L.y(), 0.0, ball_L.y() - hi.y()});
      const double fx = std::max(std::abs(lo.x() - ball_L.x()), std::abs(hi.x() - ball_L.x()));
      const double fy = std::max(std::abs(lo.y() - ball_L.y()), std::abs(hi.y() - ball_L.y()));
      const bool beyond = has_ball && gx * gx + gy * gy > ball_r2;
      // Rule 8: a cell the disc's edge crosses expects points over its part within the disc.
      double reach_in = a_in;
      if (has_ball && !beyond && fx * fx + fy * fy > ball_r2 && options.ball_radius_m > 0.0) {
        const double r = options.ball_radius_m;
        const double disc =
            r * r *
            internal::DiskRectangleArea((lo.x() - ball_L.x()) / r, (hi.x() - ball_L.x()) / r,
                                        (lo.y() - ball_L.y()) / r, (hi.y() - ball_L.y()) / r);
        if (disc > 0.0) reach_in = std::min(std::min(overlap, disc) / cell_area, 1.0);
      }
      const std::size_t c = static_cast<std::size_t>(j * ni + i);
      const int ic = inside_count[c];
      const int oc = outside_count[c];
      ++result.cells;
      const bool good = ic >= std::lround(reach_in * t_in) && oc <= std::lround(a_out * t_out);
      if (good) ++result.good_cells;
      if (overlap <= 0.0 && ic == 0 && oc == 0) ++result.empty_outside_cells;
      // Rule 7: an empty bad cell wholly beyond the ball's reach.
      if (!good && beyond && ic == 0 && oc == 0) ++result.unreachable_cells;
    }
  }
  std::sort(far_cells.begin(), far_cells.end());
  const long far_limit = std::lround(t_out);
  for (std::size_t a = 0; a < far_cells.size();) {
    std::size_t b = a;
    while (b < far_cells.size() && far_cells[b] == far_cells[a]) ++b;
    ++result.cells;
    if (static_cast<long>(b - a) <= far_limit) ++result.good_cells;
    a = b;
  }
  const int denominator = result.cells - result.empty_outside_cells - result.unreachable_cells;
  result.coverage = denominator > 0
                        ? static_cast<double>(result.good_cells - result.empty_outside_cells) /
                              static_cast<double>(denominator)
                        : 0.0;
  return result;
}

double Coverage(const Patch& patch, std::span<const Eigen::Vector3d> points_W,
                const CoverageOptions& options) {
  return ComputeCoverage(patch, points_W, options).coverage;
}

}  // namespace foothold
