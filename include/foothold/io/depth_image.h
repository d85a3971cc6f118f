// Depth images: 16-bit grayscale PNG files of depth in sensor units, and their back-projection
// into an organized point cloud in the camera frame (see io/pinhole_intrinsics.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "foothold/cloud/point_cloud.h"
#include "foothold/io/pinhole_intrinsics.h"

namespace foothold {

/// The depth code some sensors and datasets write for a saturated or invalid pixel (7-Scenes'
/// Kinect frames hold it beside 0); at 1000 units per metre it would be 65.5 m, beyond any depth
/// camera's range, so it is never a measurement.
inline constexpr std::uint16_t kSaturatedDepth = 65535;

/// A depth image: row-major (index = row * width + col) depths in sensor units, 0 = no return.
struct DepthImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint16_t> depth;
};

/// Reads a 16-bit grayscale PNG (no alpha). At most kMaxCloudPoints pixels (io/read_limits.h),
/// and no more than the compressed data can hold.
/// @throws foothold::ParseError naming the file: missing or unreadable, not a PNG, corrupt, not
///     16-bit grayscale, or too large.
DepthImage ReadDepthPng(const std::filesystem::path& path);

/// Reads a PNG held in memory; `name` names the source in error messages.
/// @throws foothold::ParseError as ReadDepthPng(path) does.
DepthImage ReadDepthPng(std::span<const std::byte> data, std::string_view name);

/// Back-projects a depth image into an organized width x height cloud in the camera frame C (m):
/// depth d gives z = d / units_per_meter and p_C as in io/pinhole_intrinsics.h; d = 0 and
/// d = kSaturatedDepth give a NaN point. Computed in double and rounded to float. No viewpoint (the
/// sensor is at the origin).
/// @param units_per_meter depth units per meter (e.g. 5000 for TUM RGB-D, 1000 for most
///     OpenNI/RealSense images), finite and > 0.
/// @throws std::invalid_argument if the intrinsics are invalid, units_per_meter is not finite
///     and > 0, or depth.size() != width * height.
PointCloud DepthImageToCloud(const DepthImage& image, const PinholeIntrinsics& intrinsics,
                             double units_per_meter);

}  // namespace foothold
