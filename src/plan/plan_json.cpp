#include "foothold/plan/plan_json.h"

#include <cmath>

#include "foothold/io/patch_json.h"

namespace foothold {
namespace {

nlohmann::json Vector(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

nlohmann::json PlanToJson(const PlanResult& result, const FootholdSource& source,
                          const PlanRequest& request) {
  nlohmann::json steps = nlohmann::json::array();
  for (std::size_t i = 0; i < result.steps.size(); ++i) {
    const Footstep& s = result.steps[i];
    nlohmann::json points = nlohmann::json::array();
    for (const Eigen::Vector3d& p : s.foothold.points_W) points.push_back(Vector(p));
    steps.push_back(
        {{"index", i},
         {"side", ToString(s.side)},
         {"start", i < 2},
         {"pose", {{"r", Vector(s.foothold.X_WS.r())}, {"t", Vector(s.foothold.X_WS.t())}}},
         {"type", ToString(s.foothold.type)},
         {"points_world", points},
         {"positive_residual", Number(s.foothold.positive_residual_m)},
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
          {"up", Vector(source.ground().up_W())},
          {"start", {{"p", Vector(request.start_W)}, {"yaw", request.start_yaw_rad}}},
          {"goal",
           {{"p", Vector(request.goal_W)},
            {"yaw", request.goal_yaw_rad.has_value() ? nlohmann::json(*request.goal_yaw_rad)
                                                     : nlohmann::json()}}},
          {"cost", result.cost},
          {"closest", Vector(result.closest_W)},
          {"closest_distance", result.closest_distance_m},
          {"stats",
           {{"expansions", result.stats.expansions},
            {"steps_tried", result.stats.steps_tried},
            {"source_queries", result.stats.source_queries},
            {"time_s", result.stats.time_s},
            {"source_s", result.stats.source_s}}},
          {"steps", steps}};
}

}  // namespace foothold
