#include "point_preparation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace foothold::internal {

PreparedPoints PreparePoints(std::span<const Eigen::Vector3d> points_W, const FitOptions& options,
                             int min_points) {
  PreparedPoints out;
  // The working copy becomes p_P in place (one allocation; the input is never modified).
  // Without subsampling the centroid's sum is taken in the same pass (the same sum, in the same
  // order, as below).
  std::vector<Eigen::Vector3d>& kept = out.p_P;
  kept.reserve(points_W.size());
  const std::size_t max_points = static_cast<std::size_t>(options.max_points);
  const bool subsample = max_points > 0 && points_W.size() > max_points;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points_W) {
    if (p.allFinite()) {
      kept.push_back(p);
      if (!subsample) sum += p;
    } else {
      ++out.num_dropped;
    }
  }
  if (out.num_dropped > 0 && !options.drop_non_finite) {
    out.status = FitStatus::kNonFinitePoints;
    return out;
  }
  if (max_points > 0 && kept.size() > max_points) {
    // Deterministic, evenly spread over the input order: floor(i n / max_points).
    const std::uint64_t n = kept.size();
    for (std::size_t i = 0; i < max_points; ++i) {
      kept[i] = kept[static_cast<std::size_t>(static_cast<std::uint64_t>(i) * n / max_points)];
    }
    kept.resize(max_points);
  }
  if (kept.empty() || kept.size() < static_cast<std::size_t>(std::max(min_points, 1))) {
    kept.clear();
    out.status = FitStatus::kTooFewPoints;
    return out;
  }

  const double n = static_cast<double>(kept.size());
  Eigen::Vector3d m = sum;
  if (subsample) {
    m.setZero();
    for (const Eigen::Vector3d& p : kept) m += p;
  }
  m /= n;
  // The scatter matrix in six scalar sums (the products and order of AddOuterLower): an Eigen
  // vector p - m here is stored and reloaded across two stores, which stalls store forwarding
  // (perf: 60% of this function at 500 points).
  double sxx = 0.0;
  double syx = 0.0;
  double szx = 0.0;
  double syy = 0.0;
  double szy = 0.0;
  double szz = 0.0;
  for (const Eigen::Vector3d& p : kept) {
    const double dx = p.x() - m.x();
    const double dy = p.y() - m.y();
    const double dz = p.z() - m.z();
    sxx += dx * dx;
    syx += dx * dy;
    szx += dx * dz;
    syy += dy * dy;
    szy += dy * dz;
    szz += dz * dz;
  }
  Eigen::Matrix3d S;
  S << sxx, syx, szx, syx, syy, szy, szx, szy, szz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(S);
  const Eigen::Vector3d lambda = eigen.eigenvalues().cwiseMax(0.0);
  out.eigenvalues = lambda;
  out.m_W = m;
  if (!(std::sqrt(lambda(2) / n) > options.coincident_tolerance_m)) {
    out.status = FitStatus::kCoincidentPoints;
    return out;
  }
  if (!(std::sqrt(lambda(1) / lambda(2)) > options.collinear_tolerance)) {
    out.status = FitStatus::kCollinearPoints;
    return out;
  }
  Eigen::Vector3d normal = eigen.eigenvectors().col(0).normalized();
  if (normal.dot(options.viewpoint_W - m) < 0.0) normal = -normal;
  const Eigen::Vector3d x =
      (eigen.eigenvectors().col(2) - eigen.eigenvectors().col(2).dot(normal) * normal).normalized();
  out.R_WP.col(0) = x;
  out.R_WP.col(1) = normal.cross(x);
  out.R_WP.col(2) = normal;

  const Eigen::Matrix3d R_PW = out.R_WP.transpose();
  for (Eigen::Vector3d& p : kept) p = R_PW * (p - m);
  return out;
}

}  // namespace foothold::internal
