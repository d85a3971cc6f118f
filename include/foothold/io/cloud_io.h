// Reading and writing clouds by file extension: .pcd (io/pcd.h), .ply (io/ply.h) and .png depth
// images (io/depth_image.h), case-insensitively.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include "foothold/cloud/point_cloud.h"
#include "foothold/io/pinhole_intrinsics.h"

namespace foothold {

/// The cloud file formats foothold reads (PLY and PCD also written).
enum class CloudFormat { kPcd, kPly, kDepthPng };

/// "pcd", "ply" or "png".
std::string_view ToString(CloudFormat format);

/// The format named by the path's extension (.pcd, .ply, .png; any case).
/// @throws foothold::ParseError naming the file for any other extension.
CloudFormat CloudFormatFromPath(const std::filesystem::path& path);

/// What a depth image needs to become a cloud.
struct CloudReadOptions {
  /// Depth units per meter (5000 for TUM RGB-D, 1000 for most sensors), finite and > 0.
  double depth_units_per_meter = 1000;
  /// The depth camera's intrinsics; required for a .png.
  std::optional<PinholeIntrinsics> intrinsics;
};

/// Reads a .pcd, .ply or .png (depth image, back-projected with `options`) file.
/// @throws foothold::ParseError naming the file if it cannot be read or parsed, or has an unknown
///     extension; std::invalid_argument for a .png without intrinsics or with invalid options.
PointCloud ReadCloud(const std::filesystem::path& path, const CloudReadOptions& options = {});

/// Writes a .pcd (binary) or .ply (binary little endian) file.
/// @throws foothold::ParseError for another extension (.png included: depth images are not
///     written); std::invalid_argument if the cloud breaks ValidatePointCloud;
///     std::runtime_error naming the file if it cannot be written.
void WriteCloud(const PointCloud& cloud, const std::filesystem::path& path);

}  // namespace foothold
