#include "foothold/fitting/surface_cells.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "foothold/common/error.h"

namespace foothold {
namespace {

// The running sums of one cell, about its first point (so that far-off coordinates lose no
// precision to cancellation).
struct Moments {
  Eigen::Vector3d origin_W;
  std::size_t n = 0;
  double sx = 0, sy = 0, sz = 0;
  double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
};

// Cube coordinates packed into 63 bits, 21 a coordinate (cells up to 2^20 from the origin).
std::int64_t Key(const Eigen::Vector3f& p, double inverse_size) {
  constexpr std::int64_t kHalf = std::int64_t{1} << 20;
  constexpr std::int64_t kMask = (std::int64_t{1} << 21) - 1;
  std::int64_t key = 0;
  for (int a = 0; a < 3; ++a) {
    const auto c = static_cast<std::int64_t>(std::floor(p(a) * inverse_size)) + kHalf;
    key = (key << 21) | (c & kMask);
  }
  return key;
}

}  // namespace

void SurfaceCellOptions::Validate() const {
  RequireValue(cell_size_m > 0.0 && std::isfinite(cell_size_m), "SurfaceCellOptions.cell_size_m",
               cell_size_m, "must be finite and > 0 (m)");
  RequireValue(max_points >= 1, "SurfaceCellOptions.max_points", max_points, "must be >= 1");
  RequireValue(min_count >= 3, "SurfaceCellOptions.min_count", min_count, "must be >= 3");
  RequireValue(viewpoint_W.allFinite(), "SurfaceCellOptions.viewpoint_W", viewpoint_W.transpose(),
               "must be finite (m)");
}

SurfaceCells ComputeSurfaceCells(const PointCloud& cloud, const SurfaceCellOptions& options) {
  options.Validate();
  std::size_t valid = 0;
  for (const Eigen::Vector3f& p : cloud.points) valid += IsValidPoint(p);
  const std::size_t stride =
      std::max<std::size_t>(1, (valid + options.max_points - 1) / options.max_points);
  const double inverse_size = 1.0 / options.cell_size_m;
  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(2 * std::min(valid, options.max_points) / options.min_count + 16);
  std::vector<Moments> moments;
  std::size_t k = 0;
  for (const Eigen::Vector3f& p : cloud.points) {
    if (!IsValidPoint(p) || k++ % stride != 0) continue;
    const auto [it, added] = index.try_emplace(Key(p, inverse_size), moments.size());
    if (added) moments.push_back({p.cast<double>(), 0});
    Moments& m = moments[it->second];
    const Eigen::Vector3d d = p.cast<double>() - m.origin_W;
    ++m.n;
    m.sx += d.x();
    m.sy += d.y();
    m.sz += d.z();
    m.sxx += d.x() * d.x();
    m.sxy += d.x() * d.y();
    m.sxz += d.x() * d.z();
    m.syy += d.y() * d.y();
    m.syz += d.y() * d.z();
    m.szz += d.z() * d.z();
  }
  SurfaceCells out;
  out.stride = stride;
  std::vector<SurfaceCell>& cells = out.cells;
  for (const Moments& m : moments) {
    if (m.n < options.min_count) continue;
    const double n = static_cast<double>(m.n);
    const Eigen::Vector3d mean(m.sx / n, m.sy / n, m.sz / n);
    Eigen::Matrix3d scatter;
    scatter << m.sxx, m.sxy, m.sxz, m.sxy, m.syy, m.syz, m.sxz, m.syz, m.szz;
    scatter = scatter / n - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(scatter);
    SurfaceCell cell;
    cell.centroid_W = m.origin_W + mean;
    cell.normal_W = eigen.eigenvectors().col(0).normalized();
    if (cell.normal_W.dot(options.viewpoint_W - cell.centroid_W) < 0.0) cell.normal_W *= -1.0;
    cell.spread_m = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    cell.count = m.n;
    cells.push_back(cell);
  }
  return out;
}

}  // namespace foothold
