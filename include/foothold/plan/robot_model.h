// The robot a footstep plan is for: two feet (left and right), how far one step may reach from
// the foot that stands, and what a step costs. Read from YAML (docs/planner.md; every key named
// with its unit; config/robot.yaml holds the default robot with every key).
//
// Step limits are expressed in the stance foot's sole frame projected onto the ground plane:
// x along the stance sole's heading, y toward the side of the swinging foot (to the left when
// the right foot stands). The swing foot's new centre is at (dx, dy) there, its heading turned by
// dyaw, and its height differs by dz (along up):
//   -max_backward_m <= dx <= max_forward_m,   min_width_m <= dy <= max_width_m,
//   -max_step_down_m <= dz <= max_step_up_m,  |dyaw| <= max_yaw_change_deg,
// and the two soles' footprints are at least min_sole_gap_m apart on the ground plane.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace foothold {

/// What a step costs (>= 0 each): the sum of
///   distance_weight * the swing foot's ground distance (m),
///   step_cost (per step),
///   height_weight * |dz| (m),
///   yaw_weight * |dyaw| (rad),
///   score_weight * (1 - the foothold's score, clamped to [0, 1]).
struct StepCost {
  double distance_weight = 1.0;
  double step_cost = 0.1;
  double height_weight = 1.0;
  double yaw_weight = 0.1;
  double score_weight = 0.2;
};

/// A biped's feet and step limits. The default is a small biped of the paper's size: a 0.20 x
/// 0.10 m sole (its Fig. 1), feet 0.20 m apart, steps up to 0.35 m forward and 0.18 m up.
struct RobotModel {
  /// The foot (foot_factory.h text form: "rect:0.2x0.1" or "sphere:0.03"); both feet alike.
  std::string foot = "rect:0.2x0.1";
  /// The nominal distance between the two feet's centres (m), across the heading, > 0.
  double stance_width_m = 0.20;
  double max_forward_m = 0.35;       ///< >= 0
  double max_backward_m = 0.10;      ///< >= 0
  double min_width_m = 0.12;         ///< > 0 (the swing foot stays on its own side)
  double max_width_m = 0.36;         ///< >= min_width_m
  double max_step_up_m = 0.18;       ///< >= 0
  double max_step_down_m = 0.18;     ///< >= 0
  double max_yaw_change_deg = 25.0;  ///< in [0, 90]
  /// The least ground-plane distance between the two soles' footprints (m), >= 0.
  double min_sole_gap_m = 0.02;
  /// How far terrain between two footholds of a swing may rise above the higher of the two (m),
  /// >= 0: the swing foot's clearance.
  double swing_clearance_m = 0.18;
  StepCost cost;

  /// @throws std::invalid_argument naming the key (as in the YAML file), its value and the rule;
  ///     also for a foot text that ParseFoot rejects, and for a stance width outside
  ///     [min_width_m, max_width_m].
  void Validate() const;
};

/// Parses robot YAML; keys left out keep their defaults. `source` (a file name) starts every
/// error message. @throws foothold::ParseError naming the source, line and key for bad YAML,
/// unknown keys, wrong types, or values Validate rejects.
RobotModel ParseRobotModel(std::string_view text, std::string_view source);

/// Reads and parses a robot file. @throws foothold::ParseError as ParseRobotModel, or naming the
///     file if it cannot be read.
RobotModel ReadRobotModel(const std::filesystem::path& path);

/// The YAML text of `robot`, every key (what config/robot.yaml holds for the default).
std::string RobotModelToYaml(const RobotModel& robot);

}  // namespace foothold
