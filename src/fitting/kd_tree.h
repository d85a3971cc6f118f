// A 3-D k-d tree (nanoflann) over the valid points of a cloud. Private: nanoflann stays out of
// the public headers.
#pragma once

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace foothold::internal {

class KdTree {
 public:
  /// Indexes the valid (finite) entries of `points`; results are indices into `points`.
  /// The tree copies what it needs: `points` may be destroyed afterwards.
  /// @throws std::invalid_argument if `points` has 2^32 entries or more.
  explicit KdTree(const std::vector<Eigen::Vector3f>& points);
  ~KdTree();
  KdTree(KdTree&&) noexcept;
  KdTree& operator=(KdTree&&) noexcept;

  /// Appends to `out`, in no particular order, the index of every valid point p with
  /// |p - center|^2 <= radius^2 (internal::WithinRadius).
  void Radius(const Eigen::Vector3d& center, double radius_m, std::vector<std::size_t>* out) const;

  /// Radius into `out`, and into `over_box`, in no particular order, those of its points with
  /// internal::WithinBox(p, center, axes, half_m).
  void RadiusOverBox(const Eigen::Vector3d& center, double radius_m,
                     const Eigen::Matrix<double, 2, 3>& axes, const Eigen::Vector2d& half_m,
                     std::vector<std::size_t>* out, std::vector<std::size_t>* over_box) const;

  /// The index of a nearest valid point and its squared distance (m^2); ties are broken
  /// arbitrarily. Requires size() > 0.
  std::pair<std::size_t, double> Nearest(const Eigen::Vector3d& center) const;

  /// The number of valid points indexed.
  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foothold::internal
