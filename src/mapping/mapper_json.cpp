#include "foothold/mapping/mapper_json.h"

#include <cmath>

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

}  // namespace foothold
