// A simulated structured-light depth camera (Kinect-like).
//
// Camera frame C (the optical frame): origin at the centre of projection, z forward along the
// optical axis, x to the right of the image, y down. Pixel (col, row) looks along the ray
// d_C = ((col - cx)/fx, (row - cy)/fy, 1); a point at depth z (its C z coordinate, m) on that
// ray is p_C = z d_C.
//
// Depth model, per pixel, Kinect-like: the random error and the depth resolution follow
// Khoshelham and Oude Elberink, "Accuracy and resolution of Kinect depth data for indoor
// mapping applications", Sensors 12(2), 2012 (random error growing with the square of the
// depth, about 1.5 mm at 1 m; disparity measured in 1/8 pixel steps with f = 580 px and
// b = 7.5 cm, i.e. depth steps of z^2 / (8 f b), about 7 cm at 5 m).
//  1. The true depth z is that of the nearest surface on the pixel's ray (terrain.h).
//  2. Noise: z_n = z + sigma(z) n, n ~ N(0, 1), sigma(z) = sigma_coefficient z^2.
//  3. Quantization: disparity delta = f b / z_n (px) is rounded to the nearest 1/subpixel_steps
//     px, and z_q = f b / delta_q. So measured depths lie on the lattice f b subpixel_steps / i,
//     i = 1, 2, ..., spaced about z^2 / (subpixel_steps f b) apart.
//  4. The point is p_C = z_q d_C, returned in the world frame.
// A pixel has no return (NaN) when, in this order:
//  - its ray hits nothing;
//  - the incidence angle, between the ray and the surface normal, exceeds max_incidence_rad
//    (grazing surfaces return no speckle);
//  - the projector, at baseline_m along C's +x, cannot see the point (the point is in the
//    structured-light shadow of another surface; when projector_shadows is on);
//  - a random dropout, with probability dropout_rate, independently per pixel;
//  - the measured depth z_q lies outside [min_depth_m, max_depth_m], or quantization leaves no
//    positive disparity.
// Randomness is a pure function of (seed, pixel index): a scan is the same for the same seed, in
// any pixel order (bit for bit with the same math library).
#pragma once

#include <Eigen/Core>

#include "foothold/geometry/pose.h"

namespace foothold {

/// Pinhole intrinsics (pixels).
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;

  /// The default 640x480 intrinsics scaled to width x height (same field of view):
  /// fx = 525 width / 640, fy = 525 height / 480, cx = (width - 1)/2, cy = (height - 1)/2.
  /// @throws std::invalid_argument unless both sizes are in [1, 16384].
  static CameraIntrinsics Scaled(int width, int height);

  /// The unnormalized ray direction d_C of pixel (col, row), with z = 1.
  Eigen::Vector3d PixelRay(double col, double row) const {
    return {(col - cx) / fx, (row - cy) / fy, 1.0};
  }

  /// @throws std::invalid_argument unless the sizes are in [1, 16384] and fx, fy > 0 and every
  ///     value is finite.
  void Validate() const;
};

/// The Kinect-like depth error and dropout model described in the file comment.
struct DepthNoiseModel {
  double sigma_coefficient_per_m = 1.5e-3;  ///< sigma(z) = sigma_coefficient z^2 (1/m), >= 0.
  double disparity_focal_px = 580.0;        ///< f of the disparity (IR) camera (px), > 0.
  double baseline_m = 0.075;                ///< Projector-camera baseline b (m), > 0.
  int subpixel_steps = 8;                   ///< Disparity resolution 1/steps px; 0: no rounding.
  double min_depth_m = 0.5;                 ///< Nearer returns are missing (m), >= 0.
  double max_depth_m = 4.0;                 ///< Farther returns are missing (m), > min.
  double max_incidence_rad = 1.3089969389957472;  ///< 75 degrees, in (0, pi/2].
  double dropout_rate = 0.01;                     ///< Random missing returns, in [0, 1].
  bool projector_shadows = true;                  ///< Structured-light shadows (see file comment).

  /// No noise, no quantization, no dropouts, no shadows; range and incidence limits kept.
  static DepthNoiseModel Exact();

  /// sigma(z) (m) at depth z (m).
  double Sigma(double depth_m) const { return sigma_coefficient_per_m * depth_m * depth_m; }
  /// The quantization step of the depth (m) near depth z (m): z^2 / (steps f b); 0 without
  /// quantization.
  double DepthStep(double depth_m) const;

  /// @throws std::invalid_argument naming the field whose value breaks its rule (see above).
  void Validate() const;
};

/// The simulated sensor: intrinsics, pose X_WC of the optical frame C in W, and depth model.
struct DepthCamera {
  CameraIntrinsics intrinsics;
  Pose X_WC = DefaultCameraPose();
  DepthNoiseModel noise;

  /// The default pose: 1.0 m above the ground at the world origin, looking along world +x and
  /// pitched 45 degrees down, image rows horizontal (C's x = world -y). The optical axis meets
  /// the ground at (1, 0, 0); the 640x480 image covers the ground from x = 0.37 m to 2.68 m.
  static Pose DefaultCameraPose();
  /// The optical-frame pose at `eye_W` looking at `target_W`, with C's -y (image up) as close
  /// to `up_W` as possible.
  /// @throws std::invalid_argument if eye and target coincide, the view direction is parallel
  ///     to up, or any value is not finite.
  static Pose LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                     const Eigen::Vector3d& up_W = Eigen::Vector3d::UnitZ());
};

}  // namespace foothold
