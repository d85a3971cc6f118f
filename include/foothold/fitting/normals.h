// Surface normals of point neighborhoods by principal component analysis.
#pragma once

#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"

namespace foothold {

struct NormalEstimate {
  /// Unit normal (cloud frame): the eigenvector of the smallest eigenvalue of the points'
  /// covariance, oriented so that normal . (viewpoint - centroid) >= 0.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// The points' centroid (m, cloud frame).
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  /// lambda_0 / (lambda_0 + lambda_1 + lambda_2) in [0, 1/3]: 0 for a plane (the surface
  /// variation of Pauly et al.).
  double surface_variation = 0.0;
  /// Whether the normal is determined: the two larger eigenvalues are positive and the middle
  /// one is not negligible (the points are not all on one line).
  bool well_defined = false;
};

/// The PCA normal of the cloud points at `indices`, oriented toward `viewpoint` (m, cloud frame).
/// @throws std::invalid_argument if fewer than 3 indices are given, an index is out of range, or
///     it names an invalid (non-finite) point.
NormalEstimate EstimateNormal(const PointCloud& cloud, std::span<const std::size_t> indices,
                              const Eigen::Vector3d& viewpoint);

}  // namespace foothold
