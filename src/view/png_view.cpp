#include "foothold/view/png_view.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "foothold/common/error.h"
#include "foothold/geometry/pose.h"
#include "foothold/scene/depth_camera.h"
#include "view/map_geometry.h"
#include "view/palette.h"
#include "view/raster.h"

namespace foothold {
namespace {

constexpr int kSupersample = 2;
constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kFieldOfView = 45.0 * kDegree;
constexpr internal::Rgb kBackground{243, 243, 239};
constexpr internal::Rgb kPatchEdge{110, 13, 7};
constexpr internal::Rgb kSoleEdge{11, 90, 25};
constexpr internal::Rgb kLabelWhite{255, 255, 255};
constexpr internal::Rgb kPointEdge{60, 50, 0};

// The digits 0-9 as 3 x 5 bitmaps, a row of 3 bits (most significant: left) each.
constexpr std::uint8_t kDigits[10][5] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}};

// A plan step's number, white on a disc of `color` centred at (x, y) px, over everything.
void DrawNumber(internal::Raster& raster, double x, double y, int number, double cell_px,
                internal::Rgb color) {
  const std::string text = std::to_string(number);
  const double w = (4.0 * static_cast<double>(text.size()) - 1.0) * cell_px;
  raster.Disc(x, y, 0.5 * w + 2.0 * cell_px, color);
  for (std::size_t k = 0; k < text.size(); ++k) {
    const int d = text[k] - '0';
    for (int row = 0; row < 5; ++row) {
      for (int col = 0; col < 3; ++col) {
        if (((kDigits[d][row] >> (2 - col)) & 1) == 0) continue;
        raster.Disc(x - 0.5 * w + (4.0 * static_cast<double>(k) + col + 0.5) * cell_px,
                    y + (row - 2.0) * cell_px, 0.62 * cell_px, kLabelWhite);
      }
    }
  }
}

/// The height ramp (dark blue to yellow, cividis-like), s in [0, 1].
internal::Rgb Ramp(double s) {
  static constexpr double kStops[5][3] = {
      {0, 34, 78}, {61, 77, 110}, {124, 123, 120}, {188, 175, 111}, {254, 232, 56}};
  const double x = std::clamp(s, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  auto channel = [&](int c) {
    return static_cast<std::uint8_t>(
        std::lround(kStops[i][c] + f * (kStops[i + 1][c] - kStops[i][c])));
  };
  return {channel(0), channel(1), channel(2)};
}

internal::Rgb Shade(internal::Rgb albedo, double lambert) {
  const double s = std::min(1.15, 0.55 + 0.6 * lambert);
  auto scale = [s](std::uint8_t c) {
    return static_cast<std::uint8_t>(std::min(255.0, std::round(c * s)));
  };
  return {scale(albedo.r), scale(albedo.g), scale(albedo.b)};
}

/// The view camera: the optical frame C (x right, y down, z forward) and pinhole intrinsics.
struct ViewCamera {
  Pose X_WC;
  double f = 1.0, cx = 0.0, cy = 0.0;

  /// (x, y, 1/z) in pixels, or nothing behind the near plane.
  std::optional<Eigen::Vector3d> Project(const Eigen::Vector3d& p_W, double near) const {
    const Eigen::Vector3d p_C = X_WC.ToLocal(p_W);
    if (!(p_C.z() > near)) return std::nullopt;
    return Eigen::Vector3d(cx + f * p_C.x() / p_C.z(), cy + f * p_C.y() / p_C.z(), 1.0 / p_C.z());
  }
};

ViewCamera FrameBounds(const Eigen::AlignedBox3d& bounds, const Eigen::Vector3d& up,
                       const std::optional<Eigen::Vector3d>& sensor, int width, int height) {
  const Eigen::Vector3d center = bounds.center();
  const double radius = std::max(1e-3, 0.5 * bounds.diagonal().norm());
  Eigen::Vector3d back = sensor ? Eigen::Vector3d(*sensor - center) : Eigen::Vector3d::UnitX();
  back -= back.dot(up) * up;
  if (back.squaredNorm() < 1e-12) back = Eigen::Vector3d::UnitX() - up.x() * up;
  if (back.squaredNorm() < 1e-12) back = Eigen::Vector3d::UnitY() - up.y() * up;
  back = Eigen::AngleAxisd(25.0 * kDegree, up) * back.normalized();
  const double elevation = 40.0 * kDegree;
  const Eigen::Vector3d direction = std::cos(elevation) * back + std::sin(elevation) * up;
  // The vertical field of view is kFieldOfView, or less when the picture is taller than wide.
  const double half_fov =
      std::atan(std::tan(0.5 * kFieldOfView) * std::min(1.0, 1.0 * width / height));
  const double distance = 0.8 * radius / std::sin(half_fov);
  ViewCamera camera;
  camera.X_WC = DepthCamera::LookAt(center + distance * direction, center, up);
  camera.f = 0.5 * height / std::tan(0.5 * kFieldOfView);
  camera.cx = 0.5 * width;
  camera.cy = 0.5 * height;
  return camera;
}

/// A UV sphere about `center` for a spherical foot.
internal::WorldMesh SphereMesh(const Eigen::Vector3d& center, double radius) {
  internal::WorldMesh mesh;
  const int stacks = 12, slices = 24;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = std::numbers::pi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / slices;
      mesh.vertices_W.push_back(center + radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                                  std::sin(theta) * std::sin(phi),
                                                                  std::cos(theta)));
    }
  }
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const int a = i * slices + j, b = i * slices + (j + 1) % slices;
      mesh.triangles.push_back({a, a + slices, b + slices});
      mesh.triangles.push_back({a, b + slices, b});
    }
  }
  return mesh;
}

class Painter {
 public:
  Painter(const ViewCamera& camera, double near, internal::Raster& raster)
      : camera_(camera), near_(near), raster_(raster) {
    // A light above and behind the camera, as in the HTML view.
    light_W_ = camera.X_WC.DirectionToWorld(Eigen::Vector3d(0.3, -1.0, -0.5)).normalized();
  }

  void Mesh(const internal::WorldMesh& mesh, internal::Rgb albedo, bool shaded) {
    std::vector<std::optional<Eigen::Vector3d>> projected;
    for (const Eigen::Vector3d& v : mesh.vertices_W) projected.push_back(camera_.Project(v, near_));
    for (const std::array<int, 3>& t : mesh.triangles) {
      const auto& a = projected[t[0]];
      const auto& b = projected[t[1]];
      const auto& c = projected[t[2]];
      if (!a || !b || !c) continue;
      internal::Rgb color = albedo;
      if (shaded) {
        const Eigen::Vector3d n = (mesh.vertices_W[t[1]] - mesh.vertices_W[t[0]])
                                      .cross(mesh.vertices_W[t[2]] - mesh.vertices_W[t[0]]);
        const double norm = n.norm();
        color = Shade(albedo, norm > 0 ? std::abs(n.dot(light_W_)) / norm : 0.0);
      }
      raster_.Triangle(*a, *b, *c, color);
    }
  }

  void Outline(const internal::WorldMesh& mesh, internal::Rgb color) {
    for (std::size_t i = 0; i < mesh.outline.size(); ++i) {
      const auto a = camera_.Project(mesh.vertices_W[mesh.outline[i]], near_);
      const auto b =
          camera_.Project(mesh.vertices_W[mesh.outline[(i + 1) % mesh.outline.size()]], near_);
      if (a && b) raster_.Line(*a, *b, kSupersample, color);
    }
  }

  void Dot(const Eigen::Vector3d& p_W, double radius_px) {
    if (const auto p = camera_.Project(p_W, near_)) {
      raster_.Disc(p->x(), p->y(), radius_px + kSupersample, kPointEdge);
      raster_.Disc(p->x(), p->y(), radius_px, internal::kPointYellow);
    }
  }

 private:
  const ViewCamera& camera_;
  double near_;
  internal::Raster& raster_;
  Eigen::Vector3d light_W_;
};

}  // namespace

void WritePngView(const std::filesystem::path& path, const PointCloud& cloud,
                  const nlohmann::json& map, int width, int height) {
  RequireValue(width >= 16 && width <= 8192, "width", width, "must be in [16, 8192] (px)");
  RequireValue(height >= 16 && height <= 8192, "height", height, "must be in [16, 8192] (px)");
  const nlohmann::json& entries = internal::MapEntries(map);

  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (map.is_object() && map.contains("up") && map["up"].is_array() && map["up"].size() == 3 &&
      std::all_of(map["up"].begin(), map["up"].end(),
                  [](const auto& x) { return x.is_number(); })) {
    const Eigen::Vector3d u(map["up"][0].get<double>(), map["up"][1].get<double>(),
                            map["up"][2].get<double>());
    if (u.allFinite() && u.norm() > 0.0) up = u.normalized();
  }
  const std::unique_ptr<Foot> foot = internal::ParseMapFoot(map);
  // A ball is drawn as a sphere of its footprint radius, a flat sole by its own outline.
  const bool ball = foot && foot->Kind() == "sphere";

  // Bounds of the valid points and the patches.
  Eigen::AlignedBox3d bounds;
  std::vector<Eigen::Vector3d> points;
  points.reserve(cloud.size());
  for (const Eigen::Vector3f& p : cloud.points) {
    if (!p.allFinite()) continue;
    points.push_back(p.cast<double>());
    bounds.extend(points.back());
  }
  std::vector<std::optional<Patch>> patches;
  for (const nlohmann::json& entry : entries) {
    patches.push_back(internal::PatchFromMapEntry(entry));
    if (patches.back()) {
      for (const Eigen::Vector3d& v : internal::PatchMesh(*patches.back(), 0.0, 2).vertices_W) {
        bounds.extend(v);
      }
    }
  }
  if (bounds.isEmpty())
    bounds = Eigen::AlignedBox3d(-Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones());
  const double size = bounds.diagonal().norm();
  const double lift = 0.008 * size;

  const int W = width * kSupersample, H = height * kSupersample;
  const std::optional<Eigen::Vector3d> sensor =
      cloud.has_viewpoint && cloud.sensor_origin.allFinite()
          ? std::optional<Eigen::Vector3d>(cloud.sensor_origin)
          : std::nullopt;
  const ViewCamera camera = FrameBounds(bounds, up, sensor, W, H);
  const double near = 1e-3 * size;
  internal::Raster raster(W, H, kBackground);
  Painter painter(camera, near, raster);

  // Points, coloured by height between the 2nd and 98th percentiles; square splats sized to
  // roughly fill the picture's share of each point.
  if (!points.empty()) {
    std::vector<double> heights;
    heights.reserve(points.size());
    for (const Eigen::Vector3d& p : points) heights.push_back(p.dot(up));
    std::vector<double> sorted = heights;
    const std::size_t lo_index = static_cast<std::size_t>(0.02 * (sorted.size() - 1));
    const std::size_t hi_index = static_cast<std::size_t>(0.98 * (sorted.size() - 1));
    std::nth_element(sorted.begin(), sorted.begin() + lo_index, sorted.end());
    const double lo = sorted[lo_index];
    std::nth_element(sorted.begin(), sorted.begin() + hi_index, sorted.end());
    const double hi = sorted[hi_index];
    const double share = std::sqrt(static_cast<double>(width) * height / points.size());
    const int splat = std::clamp(static_cast<int>(std::lround(kSupersample * share)), kSupersample,
                                 4 * kSupersample);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (const auto p = camera.Project(points[i], near)) {
        raster.Square(*p, splat, Ramp(hi > lo ? (heights[i] - lo) / (hi - lo) : 0.5));
      }
    }
  }

  // Patches, then soles, then (over everything) contact points and step numbers.
  std::vector<Eigen::Vector3d> contact_points;
  struct Label {
    Eigen::Vector3d p_W;
    int number;
    internal::Rgb color;
  };
  std::vector<Label> labels;
  for (std::size_t i = 0; i < patches.size(); ++i) {
    if (patches[i]) {
      const internal::WorldMesh mesh = internal::PatchMesh(*patches[i], lift);
      painter.Mesh(mesh, internal::kPatchRed, true);
      painter.Outline(mesh, kPatchEdge);
    }
    const std::optional<Pose> X_WS = internal::ContactPose(entries[i]);
    // A plan's steps carry their foot ("side") and number ("step").
    const nlohmann::json& entry = entries[i];
    const std::string side =
        entry.is_object() && entry.contains("side") && entry["side"].is_string()
            ? entry["side"].get<std::string>()
            : "";
    const internal::Rgb sole_color = side == "left"    ? internal::kLeftBlue
                                     : side == "right" ? internal::kRightOrange
                                                       : internal::kSoleGreen;
    if (X_WS && foot && !ball) {
      const internal::WorldMesh sole = internal::SoleMesh(*foot, *X_WS, 1.5 * lift);
      painter.Mesh(sole, sole_color, false);
      painter.Outline(sole, kSoleEdge);
    } else if (X_WS && foot) {
      const double radius = foot->FootprintRadius();
      const Eigen::Vector3d center = X_WS->ToWorld(Eigen::Vector3d(0.0, 0.0, radius + 1.5 * lift));
      painter.Mesh(SphereMesh(center, radius), sole_color, true);
    }
    if (X_WS && entry.is_object() && entry.contains("step") && entry["step"].is_number_integer() &&
        entry["step"].get<int>() >= 0) {
      labels.push_back({X_WS->ToWorld(Eigen::Vector3d(0.0, 0.0, 6.0 * lift)),
                        entry["step"].get<int>(), sole_color});
    }
    for (const Eigen::Vector3d& p : internal::ContactPoints(entries[i]))
      contact_points.push_back(p);
  }
  for (const Eigen::Vector3d& p : contact_points) painter.Dot(p, 2.5 * kSupersample);
  for (const Label& label : labels) {
    if (const auto p = camera.Project(label.p_W, near)) {
      DrawNumber(raster, p->x(), p->y(), label.number, 2.5 * kSupersample, label.color);
    }
  }

  internal::WritePngRgb(path, width, height, raster.Downsampled(kSupersample));
}

}  // namespace foothold
