// foothold info CLOUD: what a cloud file holds (points, validity, grid, bounds, fields, viewpoint).
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bag_input.h"
#include "cloud_input.h"
#include "commands.h"
#include "foothold/cloud/point_cloud.h"
#include "foothold/common/error.h"
#include "foothold/io/cloud_io.h"

namespace foothold::cli {
namespace {

struct InfoArgs {
  CloudInput cloud;
  bool json = false;
};

template <typename Vector>
std::string Triple(const Vector& v) {
  std::ostringstream out;
  out.precision(6);
  out << "(" << v(0) << ", " << v(1) << ", " << v(2) << ")";
  return out.str();
}

nlohmann::ordered_json Array(const Eigen::Vector3f& v) {
  return {static_cast<double>(v.x()), static_cast<double>(v.y()), static_cast<double>(v.z())};
}

nlohmann::ordered_json ToJson(const InfoArgs& args, CloudFormat format, const PointCloud& cloud,
                              std::size_t valid, const Eigen::AlignedBox3f& box) {
  nlohmann::ordered_json j;
  j["file"] = args.cloud.path;
  j["format"] = std::string(ToString(format));
  j["points"] = cloud.size();
  j["valid_points"] = valid;
  j["organized"] = cloud.IsOrganized();
  j["width"] = cloud.width;
  j["height"] = cloud.height;
  j["bounds"] = box.isEmpty()
                    ? nlohmann::ordered_json(nullptr)
                    : nlohmann::ordered_json{{"min", Array(box.min())}, {"max", Array(box.max())}};
  j["fields"] = nlohmann::ordered_json::array();
  for (const FieldInfo& f : cloud.fields) {
    j["fields"].push_back({{"name", f.name},
                           {"type", std::string(1, f.type)},
                           {"size", f.size_bytes},
                           {"count", f.count}});
  }
  j["colour"] = cloud.HasColour();
  if (cloud.has_viewpoint) {
    const Eigen::Quaterniond& q = cloud.sensor_orientation;
    j["viewpoint"] = {
        {"origin", {cloud.sensor_origin.x(), cloud.sensor_origin.y(), cloud.sensor_origin.z()}},
        {"orientation_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
  } else {
    j["viewpoint"] = nullptr;
  }
  return j;
}

void PrintText(const InfoArgs& args, CloudFormat format, const PointCloud& cloud, std::size_t valid,
               const Eigen::AlignedBox3f& box) {
  std::ostream& out = std::cout;
  out.precision(6);
  out << "file:         " << args.cloud.path << "\n";
  out << "format:       " << ToString(format) << "\n";
  out << "points:       " << cloud.size() << "\n";
  out << "valid points: " << valid << "\n";
  out << "organization: ";
  if (cloud.IsOrganized()) {
    out << cloud.width << "x" << cloud.height << "\n";
  } else {
    out << "unorganized\n";
  }
  if (box.isEmpty()) {
    out << "bounds (m):   none (no valid point)\n";
  } else {
    out << "bounds (m):   x [" << box.min().x() << ", " << box.max().x() << "]  y ["
        << box.min().y() << ", " << box.max().y() << "]  z [" << box.min().z() << ", "
        << box.max().z() << "]\n";
  }
  out << "fields:       ";
  for (std::size_t i = 0; i < cloud.fields.size(); ++i) {
    const FieldInfo& f = cloud.fields[i];
    out << (i ? ", " : "") << f.name << " (" << f.type << " " << f.size_bytes << " "
        << (f.count == 0 ? std::string("list") : std::to_string(f.count)) << ")";
  }
  out << "\ncolour:       " << (cloud.HasColour() ? "yes" : "no") << "\n";
  out << "viewpoint:    ";
  if (cloud.has_viewpoint) {
    const Eigen::Quaterniond& q = cloud.sensor_orientation;
    out << "origin " << Triple(cloud.sensor_origin) << " m, orientation (w x y z) (" << q.w()
        << ", " << q.x() << ", " << q.y() << ", " << q.z() << ")\n";
  } else {
    out << "none (sensor at the origin)\n";
  }
}

void RunInfo(const InfoArgs& args) {
  if (IsBagPath(args.cloud.path)) return PrintBagInfo(args.cloud.path, args.json);
  const CloudFormat format = CloudFormatFromPath(args.cloud.path);
  const PointCloud cloud = ReadCloudInput(args.cloud);
  const std::size_t valid = CountValidPoints(cloud);
  const Eigen::AlignedBox3f box = ValidBounds(cloud);
  if (args.json) {
    std::cout << ToJson(args, format, cloud, valid, box).dump(2) << "\n";
  } else {
    PrintText(args, format, cloud, valid, box);
  }
}

}  // namespace

void RegisterInfo(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* info = app.add_subcommand(
      "info",
      "Print what a cloud holds: points, valid points, grid, bounds, fields, viewpoint; for a "
      "ROS 1 bag, its topics, transforms and cloud layouts");
  AddCloudInput(info, &args->cloud);
  info->add_flag("--json", args->json, "Print JSON instead of text");
  info->callback([args] { RunInfo(*args); });
}

}  // namespace foothold::cli
