// What the views draw from a foothold map (html_view.h describes the map JSON): patch meshes,
// soles and contact points, read leniently (missing or invalid entries are skipped).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "foothold/geometry/pose.h"
#include "foothold/patch/patch.h"

namespace foothold::internal {

/// The foot of map["foot"] as ParseFoot reads it (foot_factory.h): "rect:LxW" (a sole L m long,
/// W m wide) or "sphere:R".
struct FootSpec {
  enum class Type { kNone, kRectangle, kSphere };
  Type type = Type::kNone;
  double half_length_m = 0.0;  ///< Rectangle: L / 2.
  double half_width_m = 0.0;   ///< Rectangle: W / 2.
  double radius_m = 0.0;       ///< Sphere.
};
/// kNone when `foot` is missing or not understood.
FootSpec ParseFootSpec(const nlohmann::json& foot);

/// The patch of a map entry (PatchFromJson, patch_json.h), or nothing when its fields are
/// missing or invalid.
std::optional<Patch> PatchFromMapEntry(const nlohmann::json& entry);
/// The contact pose X_WF of a map entry ("contact": {"pose": {"r", "t"}}), if any.
std::optional<Pose> ContactPose(const nlohmann::json& entry);
/// The contact points of a map entry ("contact": {"points_world": [[x, y, z], ...]}).
std::vector<Eigen::Vector3d> ContactPoints(const nlohmann::json& entry);

/// A triangle mesh in W.
struct WorldMesh {
  std::vector<Eigen::Vector3d> vertices_W;
  std::vector<std::array<int, 3>> triangles;  ///< Counter-clockwise seen from the +z side.
  std::vector<int> outline;                   ///< The boundary loop, vertex indices.
};

/// The patch's drawing mesh (MakeMesh, sampling.h) with each vertex moved `lift_m` along the
/// surface normal (toward the sensor) so that the points under it do not show through, and the
/// boundary loop.
WorldMesh PatchMesh(const Patch& patch, double lift_m, int resolution = 12);

/// A rectangle sole: its four corners in the contact pose's xy plane, lifted along its z.
WorldMesh SoleMesh(const FootSpec& foot, const Pose& X_WF, double lift_m);

}  // namespace foothold::internal
