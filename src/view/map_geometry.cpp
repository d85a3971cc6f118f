#include "view/map_geometry.h"

#include "foothold/common/error.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/io/patch_json.h"
#include "foothold/patch/sampling.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace foothold::internal {
namespace {

std::optional<Eigen::Vector3d> Vector3(const nlohmann::json& value) {
  if (!value.is_array() || value.size() != 3) return std::nullopt;
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number()) return std::nullopt;
    v(i) = value[i].get<double>();
  }
  if (!v.allFinite()) return std::nullopt;
  return v;
}

std::optional<Pose> PoseOf(const nlohmann::json& object) {
  if (!object.is_object() || !object.contains("r") || !object.contains("t")) return std::nullopt;
  const std::optional<Eigen::Vector3d> r = Vector3(object["r"]);
  const std::optional<Eigen::Vector3d> t = Vector3(object["t"]);
  if (!r || !t) return std::nullopt;
  return Pose(*r, *t);
}

}  // namespace

const nlohmann::json& MapEntries(const nlohmann::json& map) {
  RequireValue(map.is_null() || map.is_object(), "map", map.type_name(),
               "must be a JSON object (or null)");
  static const nlohmann::json kNone = nlohmann::json::array();
  const nlohmann::json& entries =
      map.is_object() && map.contains("patches") ? map["patches"] : kNone;
  RequireValue(entries.is_array(), "map.patches", entries.type_name(),
               "must be an array of patch objects");
  return entries;
}

std::unique_ptr<Foot> ParseMapFoot(const nlohmann::json& map) {
  if (!map.is_object() || !map.contains("foot")) return nullptr;
  const nlohmann::json& foot = map["foot"];
  if (!foot.is_string()) return nullptr;
  try {
    return ParseFoot(foot.get_ref<const std::string&>());
  } catch (const std::invalid_argument&) {
    return nullptr;  // not understood: no sole drawn
  }
}

std::optional<Patch> PatchFromMapEntry(const nlohmann::json& entry) {
  try {
    return PatchFromJson(entry);
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // the view leaves out what the library rejects
  }
}

std::optional<Pose> ContactPose(const nlohmann::json& entry) {
  if (!entry.is_object() || !entry.contains("contact") || !entry["contact"].is_object()) {
    return std::nullopt;
  }
  const nlohmann::json& contact = entry["contact"];
  if (!contact.contains("pose")) return std::nullopt;
  return PoseOf(contact["pose"]);
}

std::vector<Eigen::Vector3d> ContactPoints(const nlohmann::json& entry) {
  std::vector<Eigen::Vector3d> points;
  if (!entry.is_object() || !entry.contains("contact") || !entry["contact"].is_object()) {
    return points;
  }
  const nlohmann::json& contact = entry["contact"];
  if (!contact.contains("points_world") || !contact["points_world"].is_array()) return points;
  for (const nlohmann::json& p : contact["points_world"]) {
    if (const std::optional<Eigen::Vector3d> v = Vector3(p)) points.push_back(*v);
  }
  return points;
}

WorldMesh PatchMesh(const Patch& patch, double lift_m, int resolution) {
  const TriangleMesh mesh = MakeMesh(patch, resolution);
  WorldMesh out;
  out.triangles = mesh.triangles;
  out.vertices_W.reserve(mesh.vertices_W.size());
  for (const Eigen::Vector3d& v_W : mesh.vertices_W) {
    const Eigen::Vector2d u_L = patch.pose().ToLocal(v_W).head<2>();
    out.vertices_W.push_back(v_W + lift_m * patch.NormalWorld(u_L));
  }
  // MakeMesh's outer ring (sampling.h): vertices 1 + (R - 1) M + j, j = 0..M-1, M = 8 R.
  const int m = 8 * resolution;
  for (int j = 0; j < m; ++j) out.outline.push_back(1 + (resolution - 1) * m + j);
  return out;
}

WorldMesh SoleMesh(const Foot& foot, const Pose& X_WS, double lift_m) {
  WorldMesh mesh;
  const std::vector<Eigen::Vector2d> outline_S = foot.FootprintOutline();
  for (const Eigen::Vector2d& c : outline_S) {
    mesh.vertices_W.push_back(X_WS.ToWorld(Eigen::Vector3d(c.x(), c.y(), lift_m)));
  }
  const int n = static_cast<int>(outline_S.size());
  for (int i = 1; i + 1 < n; ++i) mesh.triangles.push_back({0, i, i + 1});
  for (int i = 0; i < n; ++i) mesh.outline.push_back(i);
  return mesh;
}

}  // namespace foothold::internal
