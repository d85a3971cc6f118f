// Steps 1-2 of the surface fit (surface_fit.h): clean, subsample, fit the plane, move the points
// into the plane's frame P.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "foothold/fitting/fit_options.h"
#include "foothold/fitting/surface_fit.h"

namespace foothold::internal {

struct PreparedPoints {
  /// kConverged when the points are usable, else the degeneracy found.
  FitStatus status = FitStatus::kConverged;
  /// The points in P: p_P = R_WP^T (p_W - m_W).
  std::vector<Eigen::Vector3d> p_P;
  /// The centroid m (m, world) and the plane frame: columns x (main axis), y, z (the normal,
  /// toward the viewpoint), right-handed.
  Eigen::Vector3d m_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_WP = Eigen::Matrix3d::Identity();
  /// Scatter-matrix eigenvalues (m^2), ascending.
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
  int num_dropped = 0;
};

/// `options` must be valid. Fewer than `min_points` points left after cleaning and subsampling
/// give kTooFewPoints.
PreparedPoints PreparePoints(std::span<const Eigen::Vector3d> points_W, const FitOptions& options,
                             int min_points);

}  // namespace foothold::internal
