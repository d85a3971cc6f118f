#include "foothold/scene/scene_json.h"

#include <cmath>
#include <string>
#include <type_traits>

#include "foothold/common/error.h"
#include "io/file_bytes.h"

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

using json = nlohmann::json;

std::string Join(std::string_view path, std::string_view key) {
  return std::string(path) + "." + std::string(key);
}

std::string Show(const json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

const json& Field(const json& object, const char* key, std::string_view path) {
  if (!object.is_object()) ThrowInvalid(path, Show(object), "must be an object");
  const auto it = object.find(key);
  if (it == object.end()) ThrowInvalid(Join(path, key), "(missing)", "is required");
  return *it;
}

double Number(const json& object, const char* key, std::string_view path) {
  const json& value = Field(object, key, path);
  if (!value.is_number() || !std::isfinite(value.get<double>())) {
    ThrowInvalid(Join(path, key), Show(value), "must be a finite number");
  }
  return value.get<double>();
}

template <int N>
Eigen::Matrix<double, N, 1> Numbers(const json& object, const char* key, std::string_view path) {
  const json& value = Field(object, key, path);
  if (!value.is_array() || value.size() != N) {
    ThrowInvalid(Join(path, key), Show(value),
                 "must be an array of " + std::to_string(N) + " finite numbers");
  }
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) {
    const json& element = value[static_cast<std::size_t>(i)];
    if (!element.is_number() || !std::isfinite(element.get<double>())) {
      ThrowInvalid(Join(path, key) + "[" + std::to_string(i) + "]", Show(element),
                   "must be a finite number");
    }
    out(i) = element.get<double>();
  }
  return out;
}

Pose PoseOf(const json& object, std::string_view path) {
  return Pose(Numbers<3>(object, "r", path), Numbers<3>(object, "t", path));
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

Primitive PrimitiveFromJson(const json& j, std::string_view path) {
  const json& type = Field(j, "type", path);
  const std::string name = type.is_string() ? type.get<std::string>() : "";
  if (name == "ground_plane") {
    std::vector<Disc> holes;
    const json& list = Field(j, "holes", path);
    if (!list.is_array()) ThrowInvalid(Join(path, "holes"), Show(list), "must be an array");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string at = Join(path, "holes") + "[" + std::to_string(i) + "]";
      holes.push_back({Numbers<2>(list[i], "center", at), Number(list[i], "radius", at)});
    }
    return GroundPlane(Number(j, "height", path), std::move(holes));
  }
  if (name == "ellipsoid") return Ellipsoid(PoseOf(j, path), Numbers<3>(j, "semi_axes", path));
  if (name == "box") return Box(PoseOf(j, path), Numbers<3>(j, "half_extents", path));
  if (name == "cylinder") {
    return Cylinder(PoseOf(j, path), Number(j, "radius", path), Number(j, "half_length", path));
  }
  if (name == "paraboloid_bowl") {
    return ParaboloidBowl(Numbers<2>(j, "center", path), Number(j, "rim_height", path),
                          Number(j, "radius", path), Number(j, "depth", path));
  }
  ThrowInvalid(Join(path, "type"), Show(type),
               "must be ground_plane, ellipsoid, box, cylinder or paraboloid_bowl");
}

Terrain TerrainFromJson(const json& j, std::string_view path) {
  if (!j.is_array()) ThrowInvalid(path, Show(j), "must be an array of primitives");
  Terrain terrain;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string at = std::string(path) + "[" + std::to_string(i) + "]";
    const auto label = j[i].is_object() ? j[i].find("label") : j[i].end();
    terrain.Add(label != j[i].end() && label->is_string() ? label->get<std::string>() : "",
                PrimitiveFromJson(j[i], at));
  }
  return terrain;
}

DepthCamera DepthCameraFromJson(const json& j, std::string_view path) {
  DepthCamera camera;
  CameraIntrinsics& K = camera.intrinsics;
  const auto size = [&](const char* key) {
    const double value = Number(j, key, path);
    if (value != std::floor(value) || value < 1 || value > 16384) {
      ThrowInvalid(Join(path, key), value, "must be a whole number in [1, 16384] (px)");
    }
    return static_cast<int>(value);
  };
  K.width = size("width");
  K.height = size("height");
  K.fx = Number(j, "fx", path);
  K.fy = Number(j, "fy", path);
  K.cx = Number(j, "cx", path);
  K.cy = Number(j, "cy", path);
  K.Validate();
  camera.X_WC = PoseOf(Field(j, "pose", path), Join(path, "pose"));
  const std::string noise_path = Join(path, "noise");
  const json& noise = Field(j, "noise", path);
  DepthNoiseModel& n = camera.noise;
  n.sigma_coefficient_per_m = Number(noise, "sigma_coefficient_per_m", noise_path);
  n.disparity_focal_px = Number(noise, "disparity_focal_px", noise_path);
  n.baseline_m = Number(noise, "baseline_m", noise_path);
  const double steps = Number(noise, "subpixel_steps", noise_path);
  if (steps != std::floor(steps) || steps < 0 || steps > 1e6) {
    ThrowInvalid(Join(noise_path, "subpixel_steps"), steps, "must be a whole number >= 0");
  }
  n.subpixel_steps = static_cast<int>(steps);
  n.min_depth_m = Number(noise, "min_depth_m", noise_path);
  n.max_depth_m = Number(noise, "max_depth_m", noise_path);
  n.max_incidence_rad = Number(noise, "max_incidence_rad", noise_path);
  n.dropout_rate = Number(noise, "dropout_rate", noise_path);
  const json& shadows = Field(noise, "projector_shadows", noise_path);
  if (!shadows.is_boolean()) {
    ThrowInvalid(Join(noise_path, "projector_shadows"), Show(shadows), "must be true or false");
  }
  n.projector_shadows = shadows.get<bool>();
  n.Validate();
  return camera;
}

ScanTruth ScanTruthFromJson(const json& j) {
  ScanTruth truth{TerrainFromJson(Field(j, "primitives", "truth"), "primitives"),
                  DepthCameraFromJson(Field(j, "camera", "truth"), "camera"), 0};
  const json& seed = Field(j, "seed", "truth");
  if (!seed.is_number_unsigned()) ThrowInvalid("seed", Show(seed), "must be a whole number >= 0");
  truth.seed = seed.get<std::uint64_t>();
  return truth;
}

ScanTruth ReadScanTruth(const std::filesystem::path& path) {
  const std::string text = internal::ReadFileText(path);
  try {
    return ScanTruthFromJson(nlohmann::json::parse(text));
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(path.string() + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw ParseError(path.string() + ": " + e.what());
  }
}

}  // namespace foothold
