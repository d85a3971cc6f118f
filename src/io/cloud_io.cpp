#include "foothold/io/cloud_io.h"

#include <cmath>
#include <string>

#include "foothold/common/error.h"
#include "foothold/io/depth_image.h"
#include "foothold/io/pcd.h"
#include "foothold/io/ply.h"

namespace foothold {

std::string_view ToString(CloudFormat format) {
  switch (format) {
    case CloudFormat::kPcd:
      return "pcd";
    case CloudFormat::kPly:
      return "ply";
    case CloudFormat::kDepthPng:
      return "png";
  }
  return "pcd";
}

CloudFormat CloudFormatFromPath(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  if (ext == ".pcd") return CloudFormat::kPcd;
  if (ext == ".ply") return CloudFormat::kPly;
  if (ext == ".png") return CloudFormat::kDepthPng;
  throw ParseError(path.string() + ": unknown cloud format '" + path.extension().string() +
                   "' (expected .pcd, .ply or .png)");
}

PointCloud ReadCloud(const std::filesystem::path& path, const CloudReadOptions& options) {
  switch (CloudFormatFromPath(path)) {
    case CloudFormat::kPcd:
      return ReadPcd(path);
    case CloudFormat::kPly:
      return ReadPly(path);
    case CloudFormat::kDepthPng:
      break;
  }
  if (!options.intrinsics) {
    ThrowInvalid("CloudReadOptions.intrinsics", "none",
                 "required to read the depth image " + path.string());
  }
  options.intrinsics->Validate();
  RequireValue(std::isfinite(options.depth_units_per_meter) && options.depth_units_per_meter > 0,
               "CloudReadOptions.depth_units_per_meter", options.depth_units_per_meter,
               "must be finite and > 0 (depth units per meter)");
  return DepthImageToCloud(ReadDepthPng(path), *options.intrinsics, options.depth_units_per_meter);
}

void WriteCloud(const PointCloud& cloud, const std::filesystem::path& path) {
  switch (CloudFormatFromPath(path)) {
    case CloudFormat::kPcd:
      WritePcd(cloud, path);
      return;
    case CloudFormat::kPly:
      WritePly(cloud, path);
      return;
    case CloudFormat::kDepthPng:
      break;
  }
  throw ParseError(path.string() + ": cannot write a cloud as a depth image (use .pcd or .ply)");
}

}  // namespace foothold
