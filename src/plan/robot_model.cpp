#include "foothold/plan/robot_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/yaml_reader.h"
#include "foothold/common/error.h"
#include "foothold/contact/foot_factory.h"
#include "io/file_bytes.h"

namespace foothold {
namespace {

void RequireNonNegative(double value, std::string_view key) {
  RequireValue(std::isfinite(value) && value >= 0.0, key, value, "must be a finite number >= 0");
}

}  // namespace

void RobotModel::Validate() const {
  try {
    ParseFoot(foot);
  } catch (const std::invalid_argument& e) {
    ThrowInvalid("foot", foot, e.what());
  }
  RequireValue(std::isfinite(stance_width_m) && stance_width_m > 0.0, "stance_width_m",
               stance_width_m, "must be a finite length > 0 (m)");
  RequireNonNegative(max_forward_m, "max_forward_m");
  RequireNonNegative(max_backward_m, "max_backward_m");
  RequireValue(std::isfinite(min_width_m) && min_width_m > 0.0, "min_width_m", min_width_m,
               "must be a finite length > 0 (m): the swing foot stays on its own side");
  RequireValue(std::isfinite(max_width_m) && max_width_m >= min_width_m, "max_width_m", max_width_m,
               "must be finite and >= min_width_m = " + internal::ToText(min_width_m));
  RequireValue(stance_width_m >= min_width_m && stance_width_m <= max_width_m, "stance_width_m",
               stance_width_m,
               "must be in [min_width_m, max_width_m] = [" + internal::ToText(min_width_m) + ", " +
                   internal::ToText(max_width_m) + "]");
  RequireNonNegative(max_step_up_m, "max_step_up_m");
  RequireNonNegative(max_step_down_m, "max_step_down_m");
  RequireValue(
      std::isfinite(max_yaw_change_deg) && max_yaw_change_deg >= 0.0 && max_yaw_change_deg <= 90.0,
      "max_yaw_change_deg", max_yaw_change_deg, "must be in [0, 90] (degrees)");
  RequireNonNegative(min_sole_gap_m, "min_sole_gap_m");
  RequireNonNegative(swing_clearance_m, "swing_clearance_m");
  RequireNonNegative(cost.distance_weight, "cost.distance_weight");
  RequireNonNegative(cost.step_cost, "cost.step_cost");
  RequireNonNegative(cost.height_weight, "cost.height_weight");
  RequireNonNegative(cost.yaw_weight, "cost.yaw_weight");
  RequireNonNegative(cost.score_weight, "cost.score_weight");
}

RobotModel ParseRobotModel(std::string_view text, std::string_view source) {
  const internal::YamlReader r(source);
  const YAML::Node root = r.Load(text);
  RobotModel robot;
  const auto number = [&](double* field) {
    return [&r, field](const YAML::Node& n, const std::string& k) { *field = r.Number(n, k); };
  };
  StepCost& c = robot.cost;
  r.Section(
      root, "",
      {{"foot", [&](const YAML::Node& n, const std::string& k) { robot.foot = r.String(n, k); }},
       {"stance_width_m", number(&robot.stance_width_m)},
       {"max_forward_m", number(&robot.max_forward_m)},
       {"max_backward_m", number(&robot.max_backward_m)},
       {"min_width_m", number(&robot.min_width_m)},
       {"max_width_m", number(&robot.max_width_m)},
       {"max_step_up_m", number(&robot.max_step_up_m)},
       {"max_step_down_m", number(&robot.max_step_down_m)},
       {"max_yaw_change_deg", number(&robot.max_yaw_change_deg)},
       {"min_sole_gap_m", number(&robot.min_sole_gap_m)},
       {"swing_clearance_m", number(&robot.swing_clearance_m)},
       {"cost", [&](const YAML::Node& n, const std::string&) {
          r.Section(n, "cost",
                    {{"distance_weight", number(&c.distance_weight)},
                     {"step_cost", number(&c.step_cost)},
                     {"height_weight", number(&c.height_weight)},
                     {"yaw_weight", number(&c.yaw_weight)},
                     {"score_weight", number(&c.score_weight)}});
        }}});
  try {
    robot.Validate();
  } catch (const std::invalid_argument& e) {
    throw ParseError(std::string(source) + ": " + e.what());
  }
  return robot;
}

RobotModel ReadRobotModel(const std::filesystem::path& path) {
  return ParseRobotModel(internal::ReadFileText(path), path.string());
}

std::string RobotModelToYaml(const RobotModel& robot) {
  const auto n = [](double v) { return internal::ToText(v); };
  std::ostringstream out;
  out << "# The robot of `foothold plan --robot` (docs/planner.md). Lengths in m, angles in "
         "degrees.\n"
      << "foot: " << robot.foot << "\n"
      << "stance_width_m: " << n(robot.stance_width_m) << "\n"
      << "max_forward_m: " << n(robot.max_forward_m) << "\n"
      << "max_backward_m: " << n(robot.max_backward_m) << "\n"
      << "min_width_m: " << n(robot.min_width_m) << "\n"
      << "max_width_m: " << n(robot.max_width_m) << "\n"
      << "max_step_up_m: " << n(robot.max_step_up_m) << "\n"
      << "max_step_down_m: " << n(robot.max_step_down_m) << "\n"
      << "max_yaw_change_deg: " << n(robot.max_yaw_change_deg) << "\n"
      << "min_sole_gap_m: " << n(robot.min_sole_gap_m) << "\n"
      << "swing_clearance_m: " << n(robot.swing_clearance_m) << "\n"
      << "cost:\n"
      << "  distance_weight: " << n(robot.cost.distance_weight) << "\n"
      << "  step_cost: " << n(robot.cost.step_cost) << "\n"
      << "  height_weight: " << n(robot.cost.height_weight) << "\n"
      << "  yaw_weight: " << n(robot.cost.yaw_weight) << "\n"
      << "  score_weight: " << n(robot.cost.score_weight) << "\n";
  return out.str();
}

}  // namespace foothold
