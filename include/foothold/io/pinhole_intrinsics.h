// Pinhole camera intrinsics for depth images.
//
// Camera frame C: x right, y down, z forward (along the optical axis), meters. Pixel (u, v) is
// column u, row v, with integer coordinates at pixel centers (the TUM/OpenNI convention, where
// cx = 319.5 is the center of a 640-pixel row). A pixel of depth z (m) back-projects to
//   p_C = ((u - cx) z / fx, (v - cy) z / fy, z).
#pragma once

namespace foothold {

struct PinholeIntrinsics {
  double fx = 0;  ///< Focal length along x (pixels), > 0.
  double fy = 0;  ///< Focal length along y (pixels), > 0.
  double cx = 0;  ///< Principal point column (pixels), finite.
  double cy = 0;  ///< Principal point row (pixels), finite.

  /// @throws std::invalid_argument naming the field, value and rule when fx or fy is not finite
  ///     and > 0, or cx or cy is not finite.
  void Validate() const;
};

}  // namespace foothold
