// Renders a terrain through the simulated depth camera (depth_camera.h) into an organized cloud
// with per-pixel ground truth.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"
#include "foothold/scene/depth_camera.h"
#include "foothold/scene/terrain.h"

namespace foothold {

/// Why a pixel has, or has no, return (checked in this order; see depth_camera.h).
enum class ReturnStatus : std::uint8_t {
  kValid,       ///< A measured point.
  kNoHit,       ///< The ray hits nothing.
  kGrazing,     ///< Incidence angle above max_incidence_rad.
  kShadow,      ///< The projector cannot see the point.
  kDropout,     ///< Random dropout.
  kOutOfRange,  ///< Measured depth outside [min_depth_m, max_depth_m].
};

/// The scan and its ground truth; every per-pixel vector has width x height entries, row-major
/// (index = row * width + col), like the cloud.
struct SimulatedScan {
  /// The organized cloud in the WORLD frame W (m, z up), NaN where status != kValid, with
  /// sensor_origin = the camera position in W and sensor_orientation = R_WC (the optical frame
  /// C's orientation in W); has_viewpoint = true; fields x y z (float).
  PointCloud cloud;
  /// The terrain element the pixel's ray hits first (index into Terrain::elements()), or -1.
  /// Set whether or not the pixel has a return.
  std::vector<int> element;
  /// The true unit surface normal (W) at that hit (outward, see primitives.h); zero for no hit.
  std::vector<Eigen::Vector3f> normal_W;
  /// The true (noise-free) hit point (W, m); NaN for no hit.
  std::vector<Eigen::Vector3f> true_point_W;
  std::vector<ReturnStatus> status;
};

/// Casts one ray per pixel from the camera into `terrain` and applies the depth model.
/// Deterministic: the same inputs and seed give the same scan (see depth_camera.h).
/// @throws std::invalid_argument if the camera's intrinsics or noise model are invalid.
SimulatedScan SimulateScan(const Terrain& terrain, const DepthCamera& camera, std::uint64_t seed);

}  // namespace foothold
