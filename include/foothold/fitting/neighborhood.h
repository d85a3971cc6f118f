// Radius neighborhoods of a point cloud: the point sets that patches are fitted to.
//
// A neighborhood N(c, r) is the set of indices i of valid points p_i of the cloud (all three
// coordinates finite; NaN marks an invalid return) with
//     |p_i - c|^2 <= r^2,
// computed in double from the cloud's float coordinates, summed in the order x, y, z. Every
// search method returns exactly this set, as indices into PointCloud::points, in increasing
// order, so the methods are interchangeable.
//
// Methods:
//  - k-d tree (nanoflann) over the valid points: any cloud.
//  - image window: organized clouds from a pinhole camera (a depth camera or a stereo rig).
//    The cloud's camera is estimated once (its optical axes and inverse intrinsics, see
//    src/fitting/pinhole_window.h); a query scans only the pixel window that provably holds
//    every point of the ball (derived from the ball's tangent planes through the camera centre,
//    the smallest depth in the cloud and the model error measured over the whole cloud), plus a
//    short list of valid points the model does not fit (such as (0, 0, 0) returns). It costs
//    O(window area) instead of a tree walk.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"

namespace foothold {

enum class NeighborhoodSearch {
  kAuto,         ///< The image window when the cloud is an organized pinhole image, else k-d tree.
  kKdTree,       ///< Always the k-d tree.
  kImageWindow,  ///< Always the image window; the cloud must be an organized pinhole image.
};

/// A radius-search index over one cloud, built once and queried many times.
/// The index copies what it needs: the cloud may change or be destroyed afterwards (the indices
/// it returns refer to the cloud as it was). Queries are const and safe from several threads.
/// A moved-from index may only be assigned to or destroyed.
class NeighborhoodIndex {
 public:
  /// Builds the index with `method`.
  /// @throws std::invalid_argument for kImageWindow on a cloud that is not organized, whose
  ///     width x height is not its size, or that is not a pinhole image (the message says
  ///     which), and for a cloud of 2^32 points or more.
  explicit NeighborhoodIndex(const PointCloud& cloud,
                             NeighborhoodSearch method = NeighborhoodSearch::kAuto);
  ~NeighborhoodIndex();
  NeighborhoodIndex(NeighborhoodIndex&&) noexcept;
  NeighborhoodIndex& operator=(NeighborhoodIndex&&) noexcept;

  /// N(center_W, radius_m): indices of the valid points within radius_m (m) of center_W (m, in
  /// the cloud's frame), increasing.
  /// @throws std::invalid_argument unless center_W is finite and 0 <= radius_m < inf.
  std::vector<std::size_t> Radius(const Eigen::Vector3d& center_W, double radius_m) const;

  /// The same into `indices` (cleared first; its capacity is reused, so a caller that keeps the
  /// vector between queries allocates nothing once it is large enough).
  /// @throws std::invalid_argument as above, or if `indices` is null.
  void Radius(const Eigen::Vector3d& center_W, double radius_m,
              std::vector<std::size_t>* indices) const;

  /// At most max_points points of N(center_W, radius_m) spread over it, for a fit: into
  /// `indices` (cleared first), increasing, min(n, max_points) of them (n = |N|). The k-d tree
  /// takes N's points floor(i n / m), i = 0 .. m - 1; the image window keeps only the points at
  /// a lattice of its window's pixels (every s-th row and column of the image, points off the
  /// camera model included by their pixel, s in [1, 64] chosen so that the lattice holds about
  /// twice max_points of the ball's points; every pixel where it holds fewer than max_points)
  /// and takes the lattice hits' floor(i L / m)-th: it reads only every s-th row of the window.
  /// Returns n, exact for the k-d tree and for the window at s = 1, else estimated as the
  /// lattice's hits times s^2.
  /// @throws std::invalid_argument as Radius does, or unless max_points > 0.
  std::size_t RadiusSample(const Eigen::Vector3d& center_W, double radius_m, std::size_t max_points,
                           std::vector<std::size_t>* indices) const;

  /// The neighborhood and the part of it that may lie over a box across it, in one search (what
  /// a sole's positive residual reads: ComputePositiveResidual over `over_box` equals it over
  /// `indices`). `indices` (cleared first) gets N(center_W, radius_m) as Radius gives it;
  /// `over_box` (cleared first) a subsequence of it that holds every point p with
  ///     |axes_W.row(k) . (p - center_W)| <= half_m(k),  k = 0, 1,
  /// computed in double, and possibly points outside that slab by at most
  /// 1e-6 (|center_W|_1 + radius_m) (m): the image window tests the box in float with that
  /// margin, proven from float rounding in src/fitting/pinhole_window.cpp.
  /// @throws std::invalid_argument as Radius does, if a pointer is null or both are the same
  ///     vector, unless each row of axes_W is finite with norm <= 1 + 1e-6 and half_m is finite
  ///     and >= 0 (m).
  void RadiusOverBox(const Eigen::Vector3d& center_W, double radius_m,
                     const Eigen::Matrix<double, 2, 3>& axes_W, const Eigen::Vector2d& half_m,
                     std::vector<std::size_t>* indices, std::vector<std::size_t>* over_box) const;

  /// The method in use: kKdTree or kImageWindow (never kAuto).
  NeighborhoodSearch method() const;
  /// The number of valid points (searchable).
  std::size_t valid_count() const;
  /// The number of points of the cloud (valid or not).
  std::size_t cloud_size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foothold
