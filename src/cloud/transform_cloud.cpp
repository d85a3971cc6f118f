#include "foothold/cloud/transform_cloud.h"

#include <Eigen/Geometry>

namespace foothold {

PointCloud TransformCloud(const PointCloud& cloud_A, const Pose& X_BA) {
  ValidatePointCloud(cloud_A);
  PointCloud cloud_B = cloud_A;
  const Eigen::Matrix3d& R = X_BA.R();
  const Eigen::Vector3d& t = X_BA.t();
  for (Eigen::Vector3f& p : cloud_B.points) {
    if (!IsValidPoint(p)) continue;
    p = (R * p.cast<double>() + t).cast<float>();
  }
  cloud_B.sensor_origin = R * cloud_A.sensor_origin + t;
  cloud_B.sensor_orientation =
      (Eigen::Quaterniond(R) * cloud_A.sensor_orientation.normalized()).normalized();
  // q and -q are one rotation; the one with w >= 0 is written.
  if (cloud_B.sensor_orientation.w() < 0.0) {
    cloud_B.sensor_orientation.coeffs() = -cloud_B.sensor_orientation.coeffs();
  }
  cloud_B.has_viewpoint = true;
  return cloud_B;
}

}  // namespace foothold
