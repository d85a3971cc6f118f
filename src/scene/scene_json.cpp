#include "foothold/scene/scene_json.h"

#include <cmath>
#include <type_traits>

namespace foothold {
namespace {

nlohmann::json Array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json Array(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

void AddPose(const Pose& X, nlohmann::json& out) {
  out["r"] = Array(X.r());
  out["t"] = Array(X.t());
}

const char* StatusName(ReturnStatus status) {
  switch (status) {
    case ReturnStatus::kValid:
      return "valid";
    case ReturnStatus::kNoHit:
      return "no_hit";
    case ReturnStatus::kGrazing:
      return "grazing";
    case ReturnStatus::kShadow:
      return "shadow";
    case ReturnStatus::kDropout:
      return "dropout";
    case ReturnStatus::kOutOfRange:
      return "out_of_range";
  }
  return "unknown";
}

}  // namespace

nlohmann::json ToJson(const Primitive& primitive) {
  nlohmann::json out;
  out["type"] = std::string(TypeName(primitive));
  std::visit(
      [&out](const auto& shape) {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, GroundPlane>) {
          out["height"] = shape.height_m();
          out["holes"] = nlohmann::json::array();
          for (const Disc& hole : shape.holes()) {
            out["holes"].push_back({{"center", Array(hole.center_xy)}, {"radius", hole.radius_m}});
          }
        } else if constexpr (std::is_same_v<T, Ellipsoid>) {
          AddPose(shape.pose(), out);
          out["semi_axes"] = Array(shape.semi_axes_m());
        } else if constexpr (std::is_same_v<T, Box>) {
          AddPose(shape.pose(), out);
          out["half_extents"] = Array(shape.half_extents_m());
        } else if constexpr (std::is_same_v<T, Cylinder>) {
          AddPose(shape.pose(), out);
          out["radius"] = shape.radius_m();
          out["half_length"] = shape.half_length_m();
        } else if constexpr (std::is_same_v<T, ParaboloidBowl>) {
          out["center"] = Array(shape.center_xy());
          out["rim_height"] = shape.rim_height_m();
          out["radius"] = shape.radius_m();
          out["depth"] = shape.depth_m();
          out["curvature"] = shape.curvature();
        }
      },
      primitive);
  return out;
}

nlohmann::json ToJson(const Terrain& terrain) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < terrain.elements().size(); ++i) {
    nlohmann::json element = ToJson(terrain.elements()[i].shape);
    element["id"] = i;
    element["label"] = terrain.elements()[i].label;
    out.push_back(std::move(element));
  }
  return out;
}

nlohmann::json ToJson(const DepthCamera& camera) {
  const CameraIntrinsics& K = camera.intrinsics;
  const DepthNoiseModel& n = camera.noise;
  nlohmann::json pose;
  AddPose(camera.X_WC, pose);
  return {{"width", K.width},
          {"height", K.height},
          {"fx", K.fx},
          {"fy", K.fy},
          {"cx", K.cx},
          {"cy", K.cy},
          {"pose", pose},
          {"noise",
           {{"model", "kinect-like structured light"},
            {"sigma_coefficient_per_m", n.sigma_coefficient_per_m},
            {"disparity_focal_px", n.disparity_focal_px},
            {"baseline_m", n.baseline_m},
            {"subpixel_steps", n.subpixel_steps},
            {"min_depth_m", n.min_depth_m},
            {"max_depth_m", n.max_depth_m},
            {"max_incidence_rad", n.max_incidence_rad},
            {"dropout_rate", n.dropout_rate},
            {"projector_shadows", n.projector_shadows}}}};
}

nlohmann::json ScanTruthToJson(const Terrain& terrain, const DepthCamera& camera,
                               std::uint64_t seed, const SimulatedScan& scan) {
  nlohmann::json counts = nlohmann::json::object();
  for (ReturnStatus s :
       {ReturnStatus::kValid, ReturnStatus::kNoHit, ReturnStatus::kGrazing, ReturnStatus::kShadow,
        ReturnStatus::kDropout, ReturnStatus::kOutOfRange}) {
    counts[StatusName(s)] = 0;
  }
  for (ReturnStatus s : scan.status) counts[StatusName(s)] = counts[StatusName(s)].get<int>() + 1;

  nlohmann::json normals = nlohmann::json::array();
  normals.get_ref<nlohmann::json::array_t&>().reserve(3 * scan.normal_W.size());
  for (const Eigen::Vector3f& n : scan.normal_W) {
    // Rounded to 1e-6 to keep the file small (about 9 characters a component).
    for (int i = 0; i < 3; ++i) normals.push_back(std::round(1e6 * n(i)) / 1e6);
  }
  return {{"frame", "world"},
          {"up", {0.0, 0.0, 1.0}},
          {"units", "m"},
          {"primitives", ToJson(terrain)},
          {"camera", ToJson(camera)},
          {"seed", seed},
          {"status_counts", counts},
          {"pixels",
           {{"width", scan.cloud.width},
            {"height", scan.cloud.height},
            {"primitive_id", scan.element},
            {"normal", normals}}}};
}

}  // namespace foothold
