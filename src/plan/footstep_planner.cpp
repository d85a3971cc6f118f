#include "foothold/plan/footstep_planner.h"

#include <chrono>
#include <cmath>
#include <queue>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "foothold/common/error.h"
#include "plan/stance_graph.h"

namespace foothold {
namespace {

using internal::Edge;
using internal::Stance;
using internal::StanceHash;

struct OpenEntry {
  double f;
  double g;
  std::size_t order;  // insertion order: ties go to the earlier entry, so plans are deterministic
  Stance stance;
  bool operator>(const OpenEntry& o) const { return f != o.f ? f > o.f : order > o.order; }
};

}  // namespace

std::string_view ToString(FootSide side) { return side == FootSide::kLeft ? "left" : "right"; }

std::string_view ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound:
      return "found";
    case PlanStatus::kNoStart:
      return "no_start";
    case PlanStatus::kGoalCutOff:
      return "goal_cut_off";
    case PlanStatus::kExhausted:
      return "exhausted";
    case PlanStatus::kExpansionLimit:
      return "expansion_limit";
  }
  return "unknown";
}

void PlannerOptions::Validate() const {
  RequireValue(std::isfinite(goal_tolerance_m) && goal_tolerance_m > 0.0, "goal_tolerance_m",
               goal_tolerance_m, "must be a finite length > 0 (m)");
  RequireValue(std::isfinite(goal_yaw_tolerance_deg) && goal_yaw_tolerance_deg > 0.0 &&
                   goal_yaw_tolerance_deg <= 180.0,
               "goal_yaw_tolerance_deg", goal_yaw_tolerance_deg, "must be in (0, 180] (degrees)");
  RequireValue(std::isfinite(heuristic_weight) && heuristic_weight >= 1.0, "heuristic_weight",
               heuristic_weight, "must be finite and >= 1");
  RequireValue(max_expansions >= 1, "max_expansions", max_expansions, "must be >= 1");
  RequireValue(std::isfinite(action_spacing_m) && action_spacing_m > 0.0, "action_spacing_m",
               action_spacing_m, "must be a finite length > 0 (m)");
  RequireValue(std::isfinite(action_yaw_step_deg) && action_yaw_step_deg > 0.0,
               "action_yaw_step_deg", action_yaw_step_deg, "must be a finite angle > 0 (degrees)");
}

PlanResult PlanFootsteps(const FootholdSource& source, const RobotModel& robot,
                         const PlanRequest& request, const PlannerOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  internal::StanceGraph graph(source, robot, request, options);
  PlanResult result;
  const auto finish = [&]() -> PlanResult& {
    result.stats.time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    return result;
  };
  std::string reason;
  const std::optional<std::array<int, 2>> start = graph.StartFootholds(&reason);
  if (!start.has_value()) {
    result.status = PlanStatus::kNoStart;
    result.reason = reason;
    result.closest_W = request.start_W;
    result.closest_distance_m =
        (graph.ground().Ground(request.start_W) - graph.ground().Ground(request.goal_W)).norm();
    return finish();
  }
  if (!graph.GoalReachable(*start, &reason)) {
    result.status = PlanStatus::kGoalCutOff;
    result.reason = reason;
  }

  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open;
  std::unordered_map<Stance, double, StanceHash> best_g;
  std::unordered_map<Stance, Stance, StanceHash> parent;
  std::unordered_set<Stance, StanceHash> closed;
  std::size_t order = 0;
  const Stance starts[2] = {{(*start)[0], (*start)[1], FootSide::kLeft},
                            {(*start)[1], (*start)[0], FootSide::kRight}};
  for (const Stance& s : starts) {
    best_g[s] = 0.0;
    open.push({options.heuristic_weight * graph.Heuristic(s), 0.0, order++, s});
  }
  Stance closest = starts[0];
  std::optional<Stance> goal;
  std::vector<Edge> edges;
  bool limit = false;
  if (result.status != PlanStatus::kGoalCutOff) {
    while (!open.empty()) {
      const OpenEntry top = open.top();
      open.pop();
      if (!closed.insert(top.stance).second) continue;
      if (graph.GoalDistance(top.stance) < graph.GoalDistance(closest)) closest = top.stance;
      if (graph.AtGoal(top.stance)) {
        goal = top.stance;
        break;
      }
      if (result.stats.expansions == options.max_expansions) {
        limit = true;
        break;
      }
      ++result.stats.expansions;
      graph.Successors(top.stance, &edges, &result.stats);
      for (const Edge& e : edges) {
        if (closed.count(e.to) != 0) continue;
        const double g = top.g + e.cost;
        const auto it = best_g.find(e.to);
        if (it != best_g.end() && it->second <= g) continue;
        best_g[e.to] = g;
        parent[e.to] = top.stance;
        open.push({g + options.heuristic_weight * graph.Heuristic(e.to), g, order++, e.to});
      }
    }
  }
  const Stance end = goal.value_or(closest);
  // The steps: the start placements, then the foot placed at each stance after the start.
  std::vector<Stance> chain{end};
  while (parent.count(chain.back()) != 0) chain.push_back(parent.at(chain.back()));
  const auto step = [&](int id, FootSide side, double cost) {
    result.steps.push_back({side, graph.foothold(id), cost});
  };
  step((*start)[0], FootSide::kLeft, 0.0);
  step((*start)[1], FootSide::kRight, 0.0);
  for (std::size_t i = chain.size() - 1; i-- > 0;) {
    const Stance& s = chain[i];
    const double cost = best_g.at(s) - best_g.at(chain[i + 1]);
    step(s.stance, s.stance_side, cost);
    result.cost += cost;
  }
  const Eigen::Vector2d mid = graph.Midpoint(end);
  const double mid_height = 0.5 * (graph.ground().Height(graph.foothold(end.stance).X_WS.t()) +
                                   graph.ground().Height(graph.foothold(end.swing).X_WS.t()));
  result.closest_W = graph.ground().Point(mid, mid_height);
  result.closest_distance_m = graph.GoalDistance(end);
  if (goal.has_value()) {
    result.status = PlanStatus::kFound;
  } else if (result.status != PlanStatus::kGoalCutOff) {
    result.status = limit ? PlanStatus::kExpansionLimit : PlanStatus::kExhausted;
    result.reason = std::string(limit ? "the search reached max_expansions = "
                                      : "every reachable stance was expanded (") +
                    std::to_string(result.stats.expansions) +
                    (limit ? " expansions" : " expansions)") +
                    " without reaching the goal; the closest stance is " +
                    internal::FormatMetres(result.closest_distance_m) + " m from it";
  }
  return finish();
}

}  // namespace foothold
