#include "cloud_input.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "foothold/common/error.h"

namespace foothold::cli {

namespace {

void AddDepthImageOptions(CLI::App* cmd, CloudInput* input) {
  cmd->add_option("--depth-scale", input->depth_scale,
                  "Depth units per meter of a .png (5000 for TUM RGB-D, 1000 for most sensors)")
      ->default_val(1000);
  cmd->add_option("--intrinsics", input->intrinsics,
                  "Pinhole intrinsics of a .png, in pixels: fx,fy,cx,cy")
      ->delimiter(',')
      ->expected(4);
}

}  // namespace

void AddCloudInput(CLI::App* cmd, CloudInput* input) {
  cmd->add_option("cloud", input->path, "Cloud file: .pcd, .ply, or .png (16-bit depth image)")
      ->required();
  AddDepthImageOptions(cmd, input);
}

void AddCloudInputs(CLI::App* cmd, std::vector<std::string>* paths, CloudInput* input) {
  cmd->add_option("clouds", *paths,
                  "Cloud files: .pcd, .ply, or .png (16-bit depth image); several make a batch")
      ->required();
  AddDepthImageOptions(cmd, input);
}

PointCloud ReadCloudInput(const CloudInput& input) {
  CloudReadOptions options;
  options.depth_units_per_meter = input.depth_scale;
  if (CloudFormatFromPath(input.path) == CloudFormat::kDepthPng && input.intrinsics.empty()) {
    ThrowInvalid("--intrinsics", "none",
                 "a depth image (" + input.path + ") needs fx,fy,cx,cy in pixels");
  }
  if (!input.intrinsics.empty()) {
    options.intrinsics = PinholeIntrinsics{input.intrinsics[0], input.intrinsics[1],
                                           input.intrinsics[2], input.intrinsics[3]};
  }
  return ReadCloud(input.path, options);
}

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << text;
  if (!file.flush()) throw std::runtime_error(path + ": cannot be written");
}

CLI::Option* AddVector3Option(CLI::App* cmd, const std::string& name, std::vector<double>* value,
                              const std::string& description) {
  return cmd->add_option(name, *value, description)->delimiter(',')->expected(3);
}

Eigen::Vector3d ParseVector3(std::string_view text, std::string_view option) {
  Eigen::Vector3d v;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t end = i < 2 ? text.find(',', start) : text.size();
    const std::string_view part =
        end == std::string_view::npos ? std::string_view() : text.substr(start, end - start);
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v[i]);
    if (part.empty() || ec != std::errc() || ptr != part.data() + part.size() ||
        !std::isfinite(v[i])) {
      throw CLI::ValidationError(std::string(option),
                                 "\"" + std::string(text) + "\" is not x,y,z (three numbers)");
    }
    start = end + 1;
  }
  return v;
}

void AddPngSizeOption(CLI::App* cmd, std::vector<int>* size) {
  cmd->add_option("--png-size", *size, "The picture's size in pixels: W,H")
      ->delimiter(',')
      ->expected(2)
      ->default_str("1280,960");
}

}  // namespace foothold::cli
