#include "foothold/fitting/surface_cells.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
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

// Cube coordinates packed into 63 bits, 21 a coordinate: cells up to 2^20 from the origin
// (105 km for 0.1 m cells); farther points share the outermost cells (clamped before the
// conversion, which would overflow for a float as large as 1e30).
std::int64_t Key(const Eigen::Vector3f& p, double inverse_size) {
  constexpr double kHalf = 1048576.0;  // 2^20
  std::int64_t key = 0;
  for (int a = 0; a < 3; ++a) {
    const double c = std::clamp(std::floor(p(a) * inverse_size), -kHalf, kHalf - 1.0) + kHalf;
    key = (key << 21) | static_cast<std::int64_t>(c);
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

namespace {

// Every stride-th valid point's moments in its cube, the cubes in order of their first point.
struct CubeMoments {
  std::vector<Moments> moments;
  std::vector<std::int64_t> keys;
  std::size_t stride = 1;
};

CubeMoments Accumulate(const PointCloud& cloud, const SurfaceCellOptions& options) {
  const std::size_t size = cloud.points.size();
  CubeMoments out;
  out.stride = std::max<std::size_t>(1, (size + options.max_points - 1) / options.max_points);
  const double inverse_size = 1.0 / options.cell_size_m;
  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(2 * std::min(size, options.max_points) / options.min_count + 16);
  for (std::size_t i = 0; i < size; i += out.stride) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!IsValidPoint(p)) continue;
    const std::int64_t key = Key(p, inverse_size);
    const auto [it, added] = index.try_emplace(key, out.moments.size());
    if (added) {
      out.moments.push_back({p.cast<double>(), 0});
      out.keys.push_back(key);
    }
    Moments& m = out.moments[it->second];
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
  return out;
}

// Adds `child`'s sums to `parent`'s, moved from the child's origin to the parent's: with
// d = o_child - o_parent, sum (q + d) = s + n d and sum (q + d)(q + d)^T = S + d s^T + s d^T +
// n d d^T.
void Merge(const Moments& child, Moments* parent) {
  const Eigen::Vector3d d = child.origin_W - parent->origin_W;
  const double n = static_cast<double>(child.n);
  parent->n += child.n;
  parent->sxx += child.sxx + 2.0 * d.x() * child.sx + n * d.x() * d.x();
  parent->syy += child.syy + 2.0 * d.y() * child.sy + n * d.y() * d.y();
  parent->szz += child.szz + 2.0 * d.z() * child.sz + n * d.z() * d.z();
  parent->sxy += child.sxy + d.x() * child.sy + d.y() * child.sx + n * d.x() * d.y();
  parent->sxz += child.sxz + d.x() * child.sz + d.z() * child.sx + n * d.x() * d.z();
  parent->syz += child.syz + d.y() * child.sz + d.z() * child.sy + n * d.y() * d.z();
  parent->sx += child.sx + n * d.x();
  parent->sy += child.sy + n * d.y();
  parent->sz += child.sz + n * d.z();
}

// The cell of a cube's moments, normal turned to the viewpoint.
SurfaceCell CellOf(const Moments& m, const Eigen::Vector3d& viewpoint_W) {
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
  if (cell.normal_W.dot(viewpoint_W - cell.centroid_W) < 0.0) cell.normal_W *= -1.0;
  cell.spread_m = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  cell.count = m.n;
  return cell;
}

}  // namespace

SurfaceCells ComputeSurfaceCells(const PointCloud& cloud, const SurfaceCellOptions& options) {
  options.Validate();
  const CubeMoments cubes = Accumulate(cloud, options);
  SurfaceCells out;
  out.stride = cubes.stride;
  for (const Moments& m : cubes.moments) {
    if (m.n >= options.min_count) out.cells.push_back(CellOf(m, options.viewpoint_W));
  }
  return out;
}

SurfaceCellPair ComputeSurfaceCellPair(const PointCloud& cloud, const SurfaceCellOptions& options) {
  options.Validate();
  const CubeMoments fine = Accumulate(cloud, options);
  // A fine cube's coordinates halved (an arithmetic shift: floor(floor(p / c) / 2) =
  // floor(p / 2c)) name its coarse cube.
  constexpr std::int64_t kMask = (std::int64_t{1} << 21) - 1;
  const auto coarse_key = [](std::int64_t key) {
    std::int64_t out = 0;
    for (int a = 2; a >= 0; --a) out = (out << 21) | (((key >> (21 * a)) & kMask) >> 1);
    return out;
  };
  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(fine.moments.size());
  std::vector<Moments> coarse;
  std::vector<std::size_t> parent_moments(fine.moments.size());
  for (std::size_t i = 0; i < fine.moments.size(); ++i) {
    const auto [it, added] = index.try_emplace(coarse_key(fine.keys[i]), coarse.size());
    if (added) coarse.push_back({fine.moments[i].origin_W, 0});
    Merge(fine.moments[i], &coarse[it->second]);
    parent_moments[i] = it->second;
  }
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  SurfaceCellPair out;
  out.fine.stride = out.coarse.stride = fine.stride;
  std::vector<std::size_t> coarse_cell(coarse.size(), kNone);
  for (std::size_t j = 0; j < coarse.size(); ++j) {
    if (coarse[j].n < options.min_count) continue;
    coarse_cell[j] = out.coarse.cells.size();
    out.coarse.cells.push_back(CellOf(coarse[j], options.viewpoint_W));
  }
  for (std::size_t i = 0; i < fine.moments.size(); ++i) {
    if (fine.moments[i].n < options.min_count) continue;
    out.fine.cells.push_back(CellOf(fine.moments[i], options.viewpoint_W));
    out.parent.push_back(coarse_cell[parent_moments[i]]);
  }
  return out;
}

}  // namespace foothold
