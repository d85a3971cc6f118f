// A cloud moved into another frame: the points and the sensor's viewpoint, with the grid, the
// fields and the colours kept.
#pragma once

#include "foothold/cloud/point_cloud.h"
#include "foothold/geometry/pose.h"

namespace foothold {

/// The cloud of frame A expressed in frame B by X_BA (p_B = R_BA p_A + t_BA): every valid point
/// is moved (in double precision, rounded to float), invalid points stay NaN so an organized
/// cloud keeps its grid, and the viewpoint becomes the sensor's pose in B, X_BA * X_A(sensor),
/// with has_viewpoint set (B knows where the sensor was, even when A had it at its origin); the
/// orientation's quaternion is the one with w >= 0.
/// @throws std::invalid_argument if the cloud breaks ValidatePointCloud.
PointCloud TransformCloud(const PointCloud& cloud_A, const Pose& X_BA);

}  // namespace foothold
