#include "foothold/view/map_markers.h"

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "foothold/common/error.h"
#include "view/map_geometry.h"
#include "view/palette.h"

namespace foothold {
namespace {

enum Slot { kPatches, kSoles, kLeftSoles, kRightSoles, kContactPoints, kSlots };

MapMarker Empty(std::string ns, MapMarkerShape shape, internal::Rgb color, double diameter_m) {
  MapMarker m;
  m.ns = std::move(ns);
  m.shape = shape;
  m.diameter_m = diameter_m;
  m.rgba = {color.r / 255.0f, color.g / 255.0f, color.b / 255.0f, 1.0f};
  return m;
}

void AppendTriangles(const internal::WorldMesh& mesh, std::vector<Eigen::Vector3d>* points_W) {
  for (const std::array<int, 3>& t : mesh.triangles) {
    for (const int i : t) points_W->push_back(mesh.vertices_W[static_cast<std::size_t>(i)]);
  }
}

}  // namespace

void MapMarkerOptions::Validate() const {
  RequireValue(std::isfinite(lift_m) && lift_m >= 0.0, "lift_m", lift_m,
               "must be finite and >= 0 (m)");
  RequireValue(std::isfinite(point_diameter_m) && point_diameter_m > 0.0, "point_diameter_m",
               point_diameter_m, "must be finite and > 0 (m)");
  RequireValue(patch_resolution >= 1 && patch_resolution <= 64, "patch_resolution",
               patch_resolution, "must be in [1, 64]");
}

std::vector<MapMarker> MapMarkers(const nlohmann::json& map, const MapMarkerOptions& options) {
  options.Validate();
  const nlohmann::json& entries = internal::MapEntries(map);
  const std::unique_ptr<Foot> foot = internal::ParseMapFoot(map);
  // A spherical foot is drawn as a sphere of its footprint radius, a flat sole by its outline.
  const bool ball = foot && foot->Kind() == "sphere";
  const MapMarkerShape sole_shape =
      ball ? MapMarkerShape::kSphereList : MapMarkerShape::kTriangleList;
  const double sole_diameter_m = ball ? 2.0 * foot->FootprintRadius() : 0.0;

  std::vector<MapMarker> markers;
  markers.reserve(kSlots);
  markers.push_back(Empty("patches", MapMarkerShape::kTriangleList, internal::kPatchRed, 0.0));
  markers.push_back(Empty("soles", sole_shape, internal::kSoleGreen, sole_diameter_m));
  markers.push_back(Empty("left_soles", sole_shape, internal::kLeftBlue, sole_diameter_m));
  markers.push_back(Empty("right_soles", sole_shape, internal::kRightOrange, sole_diameter_m));
  markers.push_back(Empty("contact_points", MapMarkerShape::kSphereList, internal::kPointYellow,
                          options.point_diameter_m));

  const double sole_lift_m = 1.5 * options.lift_m;
  for (const nlohmann::json& entry : entries) {
    if (const std::optional<Patch> patch = internal::PatchFromMapEntry(entry)) {
      AppendTriangles(internal::PatchMesh(*patch, options.lift_m, options.patch_resolution),
                      &markers[kPatches].points_W);
    }
    const std::optional<Pose> X_WS = internal::ContactPose(entry);
    if (X_WS && foot) {
      const std::string side =
          entry.is_object() && entry.contains("side") && entry["side"].is_string()
              ? entry["side"].get<std::string>()
              : "";
      MapMarker& sole = markers[side == "left"    ? kLeftSoles
                                : side == "right" ? kRightSoles
                                                  : kSoles];
      if (ball) {
        sole.points_W.push_back(
            X_WS->ToWorld(Eigen::Vector3d(0.0, 0.0, foot->FootprintRadius() + sole_lift_m)));
      } else {
        AppendTriangles(internal::SoleMesh(*foot, *X_WS, sole_lift_m), &sole.points_W);
      }
    }
    for (const Eigen::Vector3d& p : internal::ContactPoints(entry)) {
      markers[kContactPoints].points_W.push_back(p);
    }
  }
  return markers;
}

}  // namespace foothold
