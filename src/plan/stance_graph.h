// The graph the footstep planner searches (internal; footstep_planner.h documents the rules): a
// node is a stance, an edge a step of the action lattice that the source and the robot's limits
// allow, with its cost. The search (PlanFootsteps) and the tests' exhaustive search both walk it.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "foothold/plan/footstep_planner.h"

namespace foothold::internal {

/// A stance: the foothold of the foot that stood last and the foothold of the other foot (ids
/// into StanceGraph::foothold), and which foot stood last.
struct Stance {
  int stance = -1;
  int swing = -1;
  FootSide stance_side = FootSide::kLeft;
  bool operator==(const Stance&) const = default;
};

struct StanceHash {
  std::size_t operator()(const Stance& s) const {
    return std::hash<std::int64_t>()((static_cast<std::int64_t>(s.stance) << 33) ^
                                     (static_cast<std::int64_t>(s.swing) << 1) ^
                                     static_cast<std::int64_t>(s.stance_side));
  }
};

struct Edge {
  Stance to;
  double cost = 0.0;
};

class StanceGraph {
 public:
  /// @throws std::invalid_argument as PlanFootsteps.
  StanceGraph(const FootholdSource& source, const RobotModel& robot, const PlanRequest& request,
              const PlannerOptions& options);

  /// The start footholds (left, right) as ids, or absent (then `reason` says which foot).
  std::optional<std::array<int, 2>> StartFootholds(std::string* reason);
  /// Whether some stable foothold lies near the goal and, when the source knows all its
  /// footholds, whether a chain of them joins the start footholds to it (else the goal is cut
  /// off); `reason` says why not. Call after StartFootholds.
  bool GoalReachable(const std::array<int, 2>& start, std::string* reason);

  /// The steps out of `s`, in the lattice's order.
  void Successors(const Stance& s, std::vector<Edge>* edges, PlanStats* stats);

  bool AtGoal(const Stance& s) const;
  /// The admissible lower bound of the cost from `s` to the goal (footstep_planner.h).
  double Heuristic(const Stance& s) const;
  /// The feet's ground midpoint and its ground distance to the goal.
  Eigen::Vector2d Midpoint(const Stance& s) const;
  double GoalDistance(const Stance& s) const;

  const StepFoothold& foothold(int id) const { return footholds_[static_cast<std::size_t>(id)]; }
  const GroundFrame& ground() const { return source_.ground(); }

 private:
  struct Action {
    double dx, dy, dyaw;
  };
  int Intern(const StepFoothold& f);
  // The source's foothold near g_G (interned), or absent; `accept` as FootholdSource::Find's.
  std::optional<int> Query(const Eigen::Vector2d& g_G, double lo, double hi, double yaw,
                           PlanStats* stats, const SolePoseFilter& accept = {});
  const std::vector<int>& Targets(int stance, FootSide stance_side, PlanStats* stats);
  bool SwingClear(int from, int to);
  bool ChainReachesGoal(const std::vector<Eigen::Vector3d>& all, const std::array<int, 2>& start);

  const FootholdSource& source_;
  RobotModel robot_;
  PlanRequest request_;
  PlannerOptions options_;
  std::vector<Action> actions_;
  std::vector<StepFoothold> footholds_;
  std::vector<double> yaw_;     // each foothold's heading (rad)
  std::vector<double> height_;  // each foothold's height (m)
  std::vector<Eigen::Vector2d> g_;
  std::vector<std::vector<Eigen::Vector2d>> outline_;
  std::map<std::array<std::int64_t, 4>, int> ids_;  // a foothold's rounded pose -> its id
  // Per stance foothold and side (id * 2 + side): the footholds the actions reach within the
  // limits and the least sole gap, once each, in the actions' order (they depend on the stance
  // foothold alone, so a foothold that stands in several stances is queried once).
  std::unordered_map<std::int64_t, std::vector<int>> targets_;
  std::unordered_map<std::int64_t, bool> swings_;
  Eigen::Vector2d goal_G_;
  double reach_m_ = 0.0;
  double swing_half_width_m_ = 0.0;
};

/// A length in messages: two decimals ("0.33").
std::string FormatMetres(double length_m);

/// The angle a - b wrapped into (-pi, pi].
double SignedAngle(double a);

}  // namespace foothold::internal
