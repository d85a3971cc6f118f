#include "foothold/scene/depth_camera.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "foothold/common/error.h"

namespace foothold {
namespace {

constexpr int kMaxImageSize = 16384;

void RequireImageSize(int size, const char* field) {
  RequireValue(size >= 1 && size <= kMaxImageSize, field, size, "must be in [1, 16384] (px)");
}

}  // namespace

CameraIntrinsics CameraIntrinsics::Scaled(int width, int height) {
  RequireImageSize(width, "CameraIntrinsics.width");
  RequireImageSize(height, "CameraIntrinsics.height");
  CameraIntrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  intrinsics.fx = 525.0 * width / 640.0;
  intrinsics.fy = 525.0 * height / 480.0;
  intrinsics.cx = 0.5 * (width - 1);
  intrinsics.cy = 0.5 * (height - 1);
  return intrinsics;
}

void CameraIntrinsics::Validate() const {
  RequireImageSize(width, "CameraIntrinsics.width");
  RequireImageSize(height, "CameraIntrinsics.height");
  RequireValue(std::isfinite(fx) && fx > 0.0, "CameraIntrinsics.fx", fx,
               "must be > 0 and finite (px)");
  RequireValue(std::isfinite(fy) && fy > 0.0, "CameraIntrinsics.fy", fy,
               "must be > 0 and finite (px)");
  RequireValue(std::isfinite(cx), "CameraIntrinsics.cx", cx, "must be finite (px)");
  RequireValue(std::isfinite(cy), "CameraIntrinsics.cy", cy, "must be finite (px)");
}

DepthNoiseModel DepthNoiseModel::Exact() {
  DepthNoiseModel model;
  model.sigma_coefficient_per_m = 0.0;
  model.subpixel_steps = 0;
  model.dropout_rate = 0.0;
  model.projector_shadows = false;
  return model;
}

double DepthNoiseModel::DepthStep(double depth_m) const {
  if (subpixel_steps == 0) return 0.0;
  return depth_m * depth_m / (subpixel_steps * disparity_focal_px * baseline_m);
}

void DepthNoiseModel::Validate() const {
  RequireValue(std::isfinite(sigma_coefficient_per_m) && sigma_coefficient_per_m >= 0.0,
               "DepthNoiseModel.sigma_coefficient_per_m", sigma_coefficient_per_m,
               "must be >= 0 and finite (1/m)");
  RequireValue(std::isfinite(disparity_focal_px) && disparity_focal_px > 0.0,
               "DepthNoiseModel.disparity_focal_px", disparity_focal_px,
               "must be > 0 and finite (px)");
  RequireValue(std::isfinite(baseline_m) && baseline_m > 0.0, "DepthNoiseModel.baseline_m",
               baseline_m, "must be > 0 and finite (m)");
  RequireValue(subpixel_steps >= 0 && subpixel_steps <= 1024, "DepthNoiseModel.subpixel_steps",
               subpixel_steps, "must be in [0, 1024] (0: no quantization)");
  RequireValue(std::isfinite(min_depth_m) && min_depth_m >= 0.0, "DepthNoiseModel.min_depth_m",
               min_depth_m, "must be >= 0 and finite (m)");
  RequireValue(std::isfinite(max_depth_m) && max_depth_m > min_depth_m,
               "DepthNoiseModel.max_depth_m", max_depth_m, "must be finite and > min_depth_m (m)");
  RequireValue(max_incidence_rad > 0.0 && max_incidence_rad <= 0.5 * std::numbers::pi,
               "DepthNoiseModel.max_incidence_rad", max_incidence_rad,
               "must be in (0, pi/2] (rad)");
  RequireValue(dropout_rate >= 0.0 && dropout_rate <= 1.0, "DepthNoiseModel.dropout_rate",
               dropout_rate, "must be in [0, 1]");
}

Pose DepthCamera::DefaultCameraPose() {
  return LookAt(Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(1.0, 0.0, 0.0));
}

Pose DepthCamera::LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                         const Eigen::Vector3d& up_W) {
  RequireValue(eye_W.allFinite(), "LookAt.eye_W", eye_W.transpose(), "must be finite (m)");
  RequireValue(target_W.allFinite(), "LookAt.target_W", target_W.transpose(), "must be finite (m)");
  RequireValue(up_W.allFinite(), "LookAt.up_W", up_W.transpose(), "must be finite");
  const Eigen::Vector3d forward = target_W - eye_W;
  RequireValue(forward.norm() > 1e-12, "LookAt.target_W", target_W.transpose(),
               "must differ from eye_W");
  const Eigen::Vector3d z_C = forward.normalized();
  const Eigen::Vector3d right = z_C.cross(up_W);
  RequireValue(right.norm() > 1e-9 * up_W.norm() && up_W.norm() > 0.0, "LookAt.up_W",
               up_W.transpose(), "must not be zero or parallel to the view direction");
  const Eigen::Vector3d x_C = right.normalized();
  const Eigen::Vector3d y_C = z_C.cross(x_C);
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = x_C;
  R_WC.col(1) = y_C;
  R_WC.col(2) = z_C;
  return Pose::FromRotation(R_WC, eye_W);
}

}  // namespace foothold
