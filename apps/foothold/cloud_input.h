// Command-line helpers shared by the subcommands: the cloud file argument with its depth-image
// options, output files, and x,y,z vectors.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"
#include "foothold/io/cloud_io.h"

namespace foothold::cli {

/// A cloud file named on the command line, with what a depth image needs.
struct CloudInput {
  std::string path;
  double depth_scale = 1000;       ///< depth units per meter of a .png
  std::vector<double> intrinsics;  ///< fx, fy, cx, cy (pixels) of a .png
};

/// Adds the positional `cloud` argument and --depth-scale, --intrinsics to `cmd`.
void AddCloudInput(CLI::App* cmd, CloudInput* input);

/// Adds the positional `clouds` argument (one or more files) into `paths`, and --depth-scale,
/// --intrinsics into `input` (its `path` is left for the caller to set per file).
void AddCloudInputs(CLI::App* cmd, std::vector<std::string>* paths, CloudInput* input);

/// Reads the cloud (cloud_io.h).
/// @throws std::invalid_argument for a .png without --intrinsics; as ReadCloud otherwise.
PointCloud ReadCloudInput(const CloudInput& input);

/// Writes `text` to the file at `path`, replacing it.
/// @throws std::runtime_error naming the file if it cannot be written.
void WriteTextFile(const std::string& path, const std::string& text);

/// Adds --png-size W,H (pixels, default 1280,960) into `size` (two values).
void AddPngSizeOption(CLI::App* cmd, std::vector<int>* size);

/// Adds an option `name` taking x,y,z (three comma-separated numbers) into `value`.
CLI::Option* AddVector3Option(CLI::App* cmd, const std::string& name, std::vector<double>* value,
                              const std::string& description);

/// The vector of an option added by AddVector3Option (three values).
inline Eigen::Vector3d ToVector3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

/// Parses "x,y,z" (three finite numbers).
/// @throws CLI::ValidationError naming `option` for anything else (a usage error).
Eigen::Vector3d ParseVector3(std::string_view text, std::string_view option);

}  // namespace foothold::cli
