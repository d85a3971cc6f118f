#include "foothold/mapping/mapper_json.h"

#include <cmath>
#include <string>

#include "foothold/common/error.h"
#include "foothold/map/map_json.h"

namespace foothold {

nlohmann::json MapperMapFileJson(const Mapper& mapper) {
  nlohmann::json file = mapper.map().ToJson();
  file["foot"] = mapper.foot().Description();
  file["radius"] = mapper.radius_m();
  file["frames"] = mapper.frames();
  file["up_source"] = ToString(mapper.up().source);
  const double region = mapper.options().region_radius_m;
  file["region_radius"] = std::isfinite(region) ? nlohmann::json(region) : nlohmann::json(nullptr);
  return file;
}

nlohmann::json MapUpdateToJson(const MapUpdate& u) {
  const double ms = 1e3 * (u.transform_s + u.pipeline_timings.total_s + u.fusion_s);
  return {{"frame", u.frame},
          {"seeds", u.seeds},
          {"footholds", u.footholds},
          {"added", u.added},
          {"merged", u.merged},
          {"replaced", u.replaced},
          {"outranked", u.outranked},
          {"changed", u.changed},
          {"evicted", u.evicted},
          {"map_size", u.map_size},
          {"surface_offset", std::isfinite(u.surface_offset_m) ? nlohmann::json(u.surface_offset_m)
                                                               : nlohmann::json(nullptr)},
          {"offset_samples", u.offset_samples},
          {"pose_suspect", u.pose_suspect},
          {"warning", u.warning},
          {"ms", ms},
          {"fusion_ms", 1e3 * u.fusion_s}};
}

namespace {

const nlohmann::json& Field(const nlohmann::json& json, const char* key) {
  RequireValue(json.is_object(), "FrameAnalysis", json.type_name(), "must be an object");
  const auto it = json.find(key);
  RequireValue(it != json.end(), std::string("FrameAnalysis.") + key, "(missing)", "is required");
  return *it;
}

double Number(const nlohmann::json& json, const char* key) {
  const nlohmann::json& v = Field(json, key);
  RequireValue(v.is_number(), std::string("FrameAnalysis.") + key, v.dump(), "must be a number");
  return v.get<double>();
}

Eigen::Vector3d Vector(const nlohmann::json& json, const char* key) {
  const nlohmann::json& v = Field(json, key);
  RequireValue(
      v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number(),
      std::string("FrameAnalysis.") + key, v.dump(), "must be 3 numbers");
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

}  // namespace

nlohmann::json FrameAnalysisToJson(const FrameAnalysis& a) {
  nlohmann::json footholds = nlohmann::json::array();
  for (const MapPatch& p : a.footholds) footholds.push_back(MapPatchToJson(p));
  std::vector<float> points;
  points.reserve(3 * a.judge_points_W.size());
  for (const Eigen::Vector3f& p : a.judge_points_W)
    points.insert(points.end(), {p.x(), p.y(), p.z()});
  return {{"footholds", footholds},
          {"judge_points", points},
          {"sensor", {a.sensor_W.x(), a.sensor_W.y(), a.sensor_W.z()}},
          {"noise_floor", a.noise_floor_m},
          {"noise_quadratic", a.noise_quadratic_per_m},
          {"up", {a.up_W.x(), a.up_W.y(), a.up_W.z()}},
          {"radius", a.radius_m},
          {"cell_size", a.cell_size_m},
          {"seeds", a.seeds},
          {"transform_s", a.transform_s},
          {"pipeline_s", a.pipeline_timings.total_s}};
}

FrameAnalysis FrameAnalysisFromJson(const nlohmann::json& json) {
  FrameAnalysis a;
  const nlohmann::json& footholds = Field(json, "footholds");
  RequireValue(footholds.is_array(), "FrameAnalysis.footholds", footholds.type_name(),
               "must be an array");
  for (std::size_t i = 0; i < footholds.size(); ++i) {
    a.footholds.push_back(MapPatchFromJson(footholds[i], "footholds[" + std::to_string(i) + "]"));
  }
  const nlohmann::json& points = Field(json, "judge_points");
  RequireValue(points.is_array() && points.size() % 3 == 0, "FrameAnalysis.judge_points.size()",
               points.is_array() ? points.size() : 0, "must be a multiple of 3 (x y z ...)");
  a.judge_points_W.reserve(points.size() / 3);
  for (std::size_t i = 0; i < points.size(); i += 3) {
    RequireValue(points[i].is_number() && points[i + 1].is_number() && points[i + 2].is_number(),
                 "FrameAnalysis.judge_points[" + std::to_string(i) + "]", points[i].dump(),
                 "must be a number");
    a.judge_points_W.emplace_back(points[i].get<float>(), points[i + 1].get<float>(),
                                  points[i + 2].get<float>());
  }
  a.sensor_W = Vector(json, "sensor");
  a.noise_floor_m = Number(json, "noise_floor");
  a.noise_quadratic_per_m = Number(json, "noise_quadratic");
  a.up_W = Vector(json, "up");
  a.radius_m = Number(json, "radius");
  a.cell_size_m = Number(json, "cell_size");
  const nlohmann::json& seeds = Field(json, "seeds");
  RequireValue(seeds.is_number_unsigned(), "FrameAnalysis.seeds", seeds.dump(),
               "must be a whole number >= 0");
  a.seeds = seeds.get<std::size_t>();
  a.transform_s = Number(json, "transform_s");
  a.pipeline_timings.total_s = Number(json, "pipeline_s");
  return a;
}

}  // namespace foothold
