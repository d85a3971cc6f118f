// A foothold map (html_view.h describes its JSON) as markers for a 3D viewer such as RViz
// (visualization_msgs/Marker's TRIANGLE_LIST and SPHERE_LIST): the same content and colours as
// the HTML view and the PNG picture, in the map's frame W.
//
// MapMarkers always gives the same five markers, in this order, each possibly empty, so that a
// node publishing a map each frame replaces all of the previous frame's:
//   "patches"         each patch's surface (MakeMesh, sampling.h), red;
//   "soles"           each contact's sole, green: a flat sole's footprint in the contact pose's
//                     xy plane, or a spherical foot as a sphere resting on the pose's origin;
//   "left_soles"      a footstep plan's left-foot soles ("side": "left"), blue;
//   "right_soles"     its right-foot soles, orange;
//   "contact_points"  every contact point, yellow spheres.
// Patches and contacts whose fields are missing or invalid are left out, as in the views.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace foothold {

enum class MapMarkerShape {
  kTriangleList,  ///< points_W holds three vertices per triangle.
  kSphereList,    ///< points_W holds sphere centres, each of diameter_m.
};

struct MapMarker {
  std::string ns;  ///< "patches", "soles", "left_soles", "right_soles" or "contact_points".
  MapMarkerShape shape = MapMarkerShape::kTriangleList;
  std::vector<Eigen::Vector3d> points_W;  ///< Meters, in the map's frame.
  double diameter_m = 0.0;                ///< A sphere list's sphere diameter; 0 for triangles.
  std::array<float, 4> rgba{0.0f, 0.0f, 0.0f, 1.0f};  ///< Each in [0, 1].
};

struct MapMarkerOptions {
  /// How far patches are lifted along their normals (toward the sensor), and soles 1.5 times
  /// that along their z, so that the cloud's points under them do not show through (m, >= 0).
  double lift_m = 0.005;
  /// The contact points' sphere diameter (m, > 0).
  double point_diameter_m = 0.015;
  /// The patch mesh's rings (MakeMesh's resolution, in [1, 64]): 8 R (2 R - 1) triangles a
  /// patch. 6 (528 triangles) keeps a frame of 50 patches near 2 MB of marker points; the PNG
  /// picture draws 12.
  int patch_resolution = 6;

  /// @throws std::invalid_argument naming the field, its value and the rule.
  void Validate() const;
};

/// The five markers of the map (see the file comment).
/// @throws std::invalid_argument if `map` is neither null nor an object, its "patches" is
///     present but not an array, or the options break their rules.
std::vector<MapMarker> MapMarkers(const nlohmann::json& map, const MapMarkerOptions& options = {});

}  // namespace foothold
