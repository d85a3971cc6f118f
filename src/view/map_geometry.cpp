#include "view/map_geometry.h"

#include "foothold/contact/foot_factory.h"
#include "foothold/contact/rectangular_foot.h"
#include "foothold/contact/spherical_foot.h"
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

FootSpec ParseFootSpec(const nlohmann::json& foot) {
  FootSpec spec;
  if (!foot.is_string()) return spec;
  std::unique_ptr<Foot> parsed;
  try {
    parsed = ParseFoot(foot.get_ref<const std::string&>());
  } catch (const std::invalid_argument&) {
    return spec;  // not understood: no sole drawn
  }
  if (const auto* rect = dynamic_cast<const RectangularFoot*>(parsed.get())) {
    spec.type = FootSpec::Type::kRectangle;
    spec.half_length_m = 0.5 * rect->length_m();
    spec.half_width_m = 0.5 * rect->width_m();
  } else if (const auto* sphere = dynamic_cast<const SphericalFoot*>(parsed.get())) {
    spec.type = FootSpec::Type::kSphere;
    spec.radius_m = sphere->radius_m();
  }
  return spec;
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

WorldMesh SoleMesh(const FootSpec& foot, const Pose& X_WF, double lift_m) {
  WorldMesh mesh;
  const double hx = foot.half_length_m, hy = foot.half_width_m;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(hx, hy), Eigen::Vector2d(-hx, hy),
                                   Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy)}) {
    mesh.vertices_W.push_back(X_WF.ToWorld(Eigen::Vector3d(c.x(), c.y(), lift_m)));
  }
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.outline = {0, 1, 2, 3};
  return mesh;
}

}  // namespace foothold::internal
