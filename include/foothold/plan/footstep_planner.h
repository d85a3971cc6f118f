// Footstep plans over foothold sources (foothold_source.h): where to put each foot, alternating,
// from a start stance to a goal (docs/planner.md).
//
// The search is weighted A* over stances. A stance is the foothold of the foot that stood last
// (the stance foot) and the foothold of the other foot, which swings next. An expansion tries
// each action of a lattice of steps in the stance foot's frame (RobotModel's limits, spaced by
// action_spacing_m and action_yaw_step_deg): the action proposes a nominal ground point and
// heading for the swing foot, the source finds the best stable foothold near it within the
// step-height window, and the step is kept when the foothold found (not the nominal one) is
// within every limit, its sole keeps min_sole_gap_m from the stance sole, and the terrain along
// the swing (from the swing foot's old foothold to the new one) rises at most swing_clearance_m
// above the higher of the two. A step costs as StepCost says.
//
// The heuristic: the goal is reached when the midpoint of the two soles is within
// goal_tolerance_m of the goal (and, if a goal yaw is given, the mean heading within
// goal_yaw_tolerance_deg). A step moves the midpoint by half the swing foot's ground distance, so
// from a midpoint D = max(0, |mid - goal| - goal_tolerance_m) away the feet still travel at least
// 2 D in all, and since a step's new and old swing footholds both lie within the reach
// R = |(max(max_forward, max_backward), max_width)| of the stance foot, a step moves the midpoint
// at most R: at least ceil(D / R) steps remain. So
//   h = distance_weight * 2 D + step_cost * ceil(D / R)
// never exceeds the cost still to pay (every other cost term is >= 0): h is admissible, and
// consistent (one step lowers 2 D by at most its swing distance and ceil(D / R) by at most 1).
// With heuristic_weight w >= 1 the search orders by g + w h, and the plan it returns costs at
// most w times the cheapest plan over the same lattice (w = 1: the cheapest).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/plan/foothold_source.h"
#include "foothold/plan/robot_model.h"

namespace foothold {

enum class FootSide { kLeft, kRight };
/// "left" or "right".
std::string_view ToString(FootSide side);

/// Where the walk starts and where it goes, in W.
struct PlanRequest {
  /// The robot's start: the midpoint of its feet (m, W; only its ground coordinates count unless
  /// start_height_given) and its heading (rad, about up from the ground frame's e1).
  Eigen::Vector3d start_W = Eigen::Vector3d::Zero();
  double start_yaw_rad = 0.0;
  /// Whether start_W's height along up is known: the start footholds are then taken within
  /// max(max_step_up_m, max_step_down_m) of it, else at any height.
  bool start_height_given = false;
  /// The goal (m, W; its ground coordinates) and, optionally, the heading wanted there (rad).
  Eigen::Vector3d goal_W = Eigen::Vector3d::Zero();
  std::optional<double> goal_yaw_rad;
};

struct PlannerOptions {
  /// The goal region (m), > 0, and the goal heading's tolerance (degrees), in (0, 180].
  double goal_tolerance_m = 0.15;
  double goal_yaw_tolerance_deg = 20.0;
  /// The search's weight w on the heuristic, >= 1 (the plan costs at most w times the best).
  double heuristic_weight = 2.0;
  /// The search stops after this many expansions, >= 1.
  std::size_t max_expansions = 20000;
  /// The action lattice: forward and sideways offsets every action_spacing_m (m, > 0) between
  /// the robot's limits (the limits themselves included), yaw changes every action_yaw_step_deg
  /// (degrees, > 0) within max_yaw_change_deg.
  double action_spacing_m = 0.15;
  double action_yaw_step_deg = 12.5;
  /// @throws std::invalid_argument naming the option, its value and the rule.
  void Validate() const;
};

enum class PlanStatus {
  kFound,          ///< A plan reaches the goal.
  kNoStart,        ///< No stable foothold for a foot at the start stance.
  kGoalCutOff,     ///< No stable foothold near the goal: no stance can reach it.
  kExhausted,      ///< Every stance reachable from the start was expanded; none reaches the goal.
  kExpansionLimit  ///< max_expansions reached first.
};
/// "found", "no_start", "goal_cut_off", "exhausted" or "expansion_limit".
std::string_view ToString(PlanStatus status);

/// One foot placement of a plan.
struct Footstep {
  FootSide side = FootSide::kLeft;
  StepFoothold foothold;
  /// The cost of this step (0 for the two start placements).
  double cost = 0.0;
};

struct PlanStats {
  std::size_t expansions = 0;  ///< Stances taken off the open list and expanded.
  /// Actions considered: the action lattice's size for each expansion (the footholds a stance
  /// foothold's actions reach are asked of the source once, the first time it stands).
  std::size_t steps_tried = 0;
  std::size_t source_queries = 0;  ///< FootholdSource::Find calls.
  double time_s = 0.0;             ///< Wall-clock seconds of the whole plan.
  double source_s = 0.0;           ///< Of it, in the source's Find (fitting and contact).
};

struct PlanResult {
  PlanStatus status = PlanStatus::kExhausted;
  /// Why there is no plan, in words (empty for kFound).
  std::string reason;
  /// The start placements (left then right), then each step in order; feet alternate after the
  /// start. Empty for kNoStart; for the other failures, the path to the stance closest to the goal.
  std::vector<Footstep> steps;
  /// The sum of the steps' costs.
  double cost = 0.0;
  /// The feet's midpoint at the stance closest to the goal (m, W) and its ground distance to the
  /// goal (m).
  Eigen::Vector3d closest_W = Eigen::Vector3d::Zero();
  double closest_distance_m = 0.0;
  PlanStats stats;
};

/// Plans footsteps for `robot` from request.start_W to request.goal_W over `source`, whose foot
/// must be robot.foot's.
/// @throws std::invalid_argument for invalid options or robot (naming the field), non-finite
///     request fields, or a source whose foot differs from robot.foot (naming both).
PlanResult PlanFootsteps(const FootholdSource& source, const RobotModel& robot,
                         const PlanRequest& request, const PlannerOptions& options = {});

}  // namespace foothold
