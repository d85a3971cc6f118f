#include "foothold/fitting/normals.h"

#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "foothold/common/error.h"

namespace foothold {

NormalEstimate EstimateNormal(const PointCloud& cloud, std::span<const std::size_t> indices,
                              const Eigen::Vector3d& viewpoint) {
  RequireValue(indices.size() >= 3, "indices.size", indices.size(),
               "a normal needs at least 3 points");
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const std::size_t i = indices[k];
    RequireValue(i < cloud.points.size(), "indices[" + std::to_string(k) + "]", i,
                 "must be < the cloud size " + std::to_string(cloud.points.size()));
    const Eigen::Vector3f& p = cloud.points[i];
    RequireValue(p.allFinite(), "indices[" + std::to_string(k) + "]", i,
                 "must name a valid (finite) point");
    mean += p.cast<double>();
  }
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (std::size_t i : indices) {
    const Eigen::Vector3d d = cloud.points[i].cast<double>() - mean;
    C += d * d.transpose();
  }
  C /= static_cast<double>(indices.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
  const Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0.0);
  NormalEstimate out;
  out.centroid = mean;
  out.normal = eig.eigenvectors().col(0).normalized();
  if (out.normal.dot(viewpoint - mean) < 0.0) out.normal = -out.normal;
  const double total = lambda.sum();
  out.surface_variation = total > 0.0 ? lambda(0) / total : 0.0;
  out.well_defined = lambda(2) > 0.0 && lambda(1) > 1e-9 * lambda(2);
  return out;
}

}  // namespace foothold
