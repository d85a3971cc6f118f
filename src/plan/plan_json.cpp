#include "foothold/plan/plan_json.h"

#include "common/json_fields.h"
#include "foothold/common/error.h"
#include "foothold/patch/patch_json.h"

namespace foothold {
namespace {}  // namespace

nlohmann::json PlanToJson(const PlanResult& result, const FootholdSource& source,
                          const PlanRequest& request) {
  nlohmann::json steps = nlohmann::json::array();
  for (std::size_t i = 0; i < result.steps.size(); ++i) {
    const Footstep& s = result.steps[i];
    steps.push_back(
        {{"index", i},
         {"side", ToString(s.side)},
         {"start", i < 2},
         {"pose",
          {{"r", internal::JsonArray(s.foothold.X_WS.r())},
           {"t", internal::JsonArray(s.foothold.X_WS.t())}}},
         {"type", ToString(s.foothold.type)},
         {"points_world", internal::JsonArray(s.foothold.points_W)},
         {"positive_residual", internal::NumberOrNull(s.foothold.positive_residual_m)},
         {"risky", s.foothold.risky},
         {"score", s.foothold.score},
         {"cost", s.cost},
         {"map_index", s.foothold.map_index.has_value() ? nlohmann::json(*s.foothold.map_index)
                                                        : nlohmann::json()},
         {"patch", PatchToJson(s.foothold.patch)}});
  }
  return {{"status", ToString(result.status)},
          {"reason", result.reason},
          {"foot", source.foot().Description()},
          {"up", internal::JsonArray(source.ground().up_W())},
          {"start", {{"p", internal::JsonArray(request.start_W)}, {"yaw", request.start_yaw_rad}}},
          {"goal",
           {{"p", internal::JsonArray(request.goal_W)},
            {"yaw", request.goal_yaw_rad.has_value() ? nlohmann::json(*request.goal_yaw_rad)
                                                     : nlohmann::json()}}},
          {"cost", result.cost},
          {"closest", internal::JsonArray(result.closest_W)},
          {"closest_distance", result.closest_distance_m},
          {"stats",
           {{"expansions", result.stats.expansions},
            {"steps_tried", result.stats.steps_tried},
            {"source_queries", result.stats.source_queries},
            {"time_s", result.stats.time_s},
            {"source_s", result.stats.source_s}}},
          {"steps", steps}};
}

nlohmann::json PlanViewJson(const nlohmann::json& plan, const nlohmann::json& map_patches) {
  RequireValue(plan.is_object() && plan.contains("steps") && plan["steps"].is_array(), "plan",
               plan.type_name(), "must be a plan file's object with a \"steps\" array");
  RequireValue(map_patches.is_array(), "map_patches", map_patches.type_name(),
               "must be an array of patch objects");
  nlohmann::json patches = nlohmann::json::array();
  for (nlohmann::json patch : map_patches) {
    if (patch.is_object()) patch.erase("contact");
    patches.push_back(std::move(patch));
  }
  for (const nlohmann::json& step : plan["steps"]) {
    nlohmann::json entry = step.value("patch", nlohmann::json::object());
    entry["contact"] = {{"pose", step.value("pose", nlohmann::json())},
                        {"points_world", step.value("points_world", nlohmann::json::array())},
                        {"type", step.value("type", nlohmann::json())}};
    entry["side"] = step.value("side", nlohmann::json());
    entry["step"] = step.value("index", nlohmann::json());
    for (const char* key : {"start", "score", "cost", "positive_residual", "risky"}) {
      if (step.contains(key)) entry[key] = step[key];
    }
    patches.push_back(std::move(entry));
  }
  return {{"foot", plan.value("foot", nlohmann::json())},
          {"up", plan.value("up", nlohmann::json())},
          {"patches", patches}};
}

}  // namespace foothold
