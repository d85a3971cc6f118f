// What the views draw from a foothold map (html_view.h describes the map JSON): patch meshes,
// soles and contact points, read leniently (missing or invalid entries are skipped).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "foothold/contact/foot.h"
#include "foothold/geometry/pose.h"
#include "foothold/patch/patch.h"

namespace foothold::internal {

/// The patch entries of a map file, map["patches"] (an empty array when the map is null or has
/// none). Throws std::invalid_argument when the map is not an object (or null) or its patches
/// are not an array.
const nlohmann::json& MapEntries(const nlohmann::json& map);

/// The foot of map["foot"] as ParseFoot reads it (foot_factory.h): "rect:LxW" (a sole L m long,
/// W m wide) or "sphere:R"; null when the map has none or it is not understood.
std::unique_ptr<Foot> ParseMapFoot(const nlohmann::json& map);

/// The patch of a map entry (PatchFromJson, patch_json.h), or nothing when its fields are
/// missing or invalid.
std::optional<Patch> PatchFromMapEntry(const nlohmann::json& entry);
/// The contact pose X_WS of a map entry ("contact": {"pose": {"r", "t"}}), if any.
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

/// A flat sole: the foot's own footprint outline (Foot::FootprintOutline, convex) in the contact
/// pose's xy plane, lifted along its z, as a triangle fan.
WorldMesh SoleMesh(const Foot& foot, const Pose& X_WS, double lift_m);

}  // namespace foothold::internal
