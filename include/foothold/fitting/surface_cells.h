// The cloud's surfaces in coarse cells: the points binned into cubes of one size, and each
// cube's points summarized by their centroid, normal and spread (a principal component analysis
// of their scatter). A cheap, sensor-agnostic look at where the surfaces are and which way they
// face, for finding up (gravity.h) and for seeding where a foot can go (seeds.h).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"

namespace foothold {

/// One cube's points, summarized. lambda_0 <= lambda_1 <= lambda_2 are the eigenvalues of their
/// scatter matrix sum (p - c)(p - c)^T (m^2), c the centroid.
struct SurfaceCell {
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();
  /// The least-spread direction (unit), turned to the side of the viewpoint: the surface normal.
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
  /// sqrt(lambda_0 / n), sqrt(lambda_1 / n), sqrt(lambda_2 / n) (m): the RMS spread across the
  /// surface (its thickness: noise and bending), and along its two axes.
  Eigen::Vector3d spread_m = Eigen::Vector3d::Zero();
  /// The points counted (after the stride, SurfaceCellOptions::max_points).
  std::size_t count = 0;
  /// The surface area the cell's points cover (m^2), 12 sqrt(lambda_1 lambda_2) / n: exact for
  /// points spread uniformly over a rectangle (whose side a has lambda / n = a^2 / 12).
  double area_m2() const { return 12.0 * spread_m.y() * spread_m.z(); }
};

struct SurfaceCellOptions {
  /// The cube side (m), > 0.
  double cell_size_m = 0.1;
  /// Use at most this many points: the valid ones among every s-th point of the cloud, s =
  /// ceil(points / max_points), >= 1; `count` is of the points used.
  std::size_t max_points = 60000;
  /// Cells with fewer points are left out, >= 3.
  std::size_t min_count = 6;
  /// Normals are turned to the side of this point (m, cloud frame).
  Eigen::Vector3d viewpoint_W = Eigen::Vector3d::Zero();

  /// @throws std::invalid_argument naming the option, its value and the rule it breaks.
  void Validate() const;
};

struct SurfaceCells {
  /// The cells that hold at least min_count points, in the order their first point appears in
  /// the cloud (deterministic).
  std::vector<SurfaceCell> cells;
  /// Every stride-th point was used (>= 1): a cell's points in the cloud are about
  /// stride x count.
  std::size_t stride = 1;
};

/// The cells of `cloud`. O(points) time.
/// @throws std::invalid_argument if the options are invalid.
SurfaceCells ComputeSurfaceCells(const PointCloud& cloud, const SurfaceCellOptions& options);

/// The cells of side cell_size_m (`fine`) and of twice that side (`coarse`, each the union of the
/// eight fine cubes in it), from one pass over the points: parent[i] indexes coarse.cells for
/// fine.cells[i], or is SIZE_MAX when that coarse cell holds fewer than min_count points.
struct SurfaceCellPair {
  SurfaceCells fine;
  SurfaceCells coarse;
  std::vector<std::size_t> parent;
};

/// @throws std::invalid_argument if the options are invalid.
SurfaceCellPair ComputeSurfaceCellPair(const PointCloud& cloud, const SurfaceCellOptions& options);

}  // namespace foothold
