// The plan file of `foothold plan` (docs/planner.md):
//
//   {"status": "found" | "no_start" | "goal_cut_off" | "exhausted" | "expansion_limit",
//    "reason": "..." ("" when found),
//    "foot": "rect:0.2x0.1", "up": [x, y, z],
//    "start": {"p": [x, y, z], "yaw": rad}, "goal": {"p": [x, y, z], "yaw": rad | null},
//    "cost": c, "closest": [x, y, z] (m, the feet's midpoint nearest the goal),
//    "closest_distance": m,
//    "stats": {"expansions", "steps_tried", "source_queries", "time_s", "source_s"},
//    "steps": [{"index": i, "side": "left" | "right", "start": bool (the two start placements),
//               "pose": {"r": [..] (rad), "t": [..] (m)}   X_WS, the sole frame,
//               "type": "points" | "line" | "surface", "points_world": [[x, y, z], ...],
//               "positive_residual": m | null, "risky": bool, "score": s, "cost": c,
//               "map_index": i | null, "patch": {patch JSON (patch_json.h)}}, ...]}
#pragma once

#include <nlohmann/json.hpp>

#include "foothold/plan/footstep_planner.h"

namespace foothold {

/// The plan file's JSON for `result` of PlanFootsteps(source, robot, request).
nlohmann::json PlanToJson(const PlanResult& result, const FootholdSource& source,
                          const PlanRequest& request);

/// The map JSON of the HTML and PNG views (html_view.h) for a plan file's JSON `plan`: its foot
/// and up, the patches of `map_patches` (a map file's "patches", or an empty array) drawn
/// without their contacts, then each step's patch with its sole ("contact": pose, points,
/// type), its "side" and its number "step".
/// @throws std::invalid_argument if plan has no "steps" array or map_patches is not an array.
nlohmann::json PlanViewJson(const nlohmann::json& plan, const nlohmann::json& map_patches);

}  // namespace foothold
