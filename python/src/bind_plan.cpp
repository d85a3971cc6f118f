// Bindings of the footstep planner (C++ plan/): the robot model, the planner's options and
// plan_footsteps over a patch map or a cloud.
#include <memory>
#include <optional>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "foothold/common/error.h"
#include "foothold/contact/foot.h"
#include "foothold/map/patch_map.h"
#include "foothold/pipeline/foothold_finder.h"
#include "foothold/plan/footstep_planner.h"
#include "foothold/plan/plan_json.h"
#include "foothold/plan/robot_model.h"

namespace py = pybind11;

namespace foothold::python {

void BindPlan(py::module_& m) {
  py::class_<StepCost>(m, "StepCost",
                       "What a step costs (each weight >= 0): distance_weight x the swing foot's "
                       "ground distance (m) + step_cost + height_weight x |dz| (m) + yaw_weight x "
                       "|dyaw| (rad) + score_weight x (1 - the foothold's score).")
      .def(py::init<>())
      .def_readwrite("distance_weight", &StepCost::distance_weight)
      .def_readwrite("step_cost", &StepCost::step_cost)
      .def_readwrite("height_weight", &StepCost::height_weight)
      .def_readwrite("yaw_weight", &StepCost::yaw_weight)
      .def_readwrite("score_weight", &StepCost::score_weight);

  py::class_<RobotModel>(m, "RobotModel",
                         "A biped's feet, step limits (in the stance foot's frame: x along its "
                         "heading, y toward the swinging foot) and step costs; the default is "
                         "config/robot.yaml's (docs/planner.md). Lengths in m, angles in degrees.")
      .def(py::init<>())
      .def_readwrite("foot", &RobotModel::foot, "Both feet: 'rect:LxW' or 'sphere:R'.")
      .def_readwrite("stance_width_m", &RobotModel::stance_width_m)
      .def_readwrite("max_forward_m", &RobotModel::max_forward_m)
      .def_readwrite("max_backward_m", &RobotModel::max_backward_m)
      .def_readwrite("min_width_m", &RobotModel::min_width_m)
      .def_readwrite("max_width_m", &RobotModel::max_width_m)
      .def_readwrite("max_step_up_m", &RobotModel::max_step_up_m)
      .def_readwrite("max_step_down_m", &RobotModel::max_step_down_m)
      .def_readwrite("max_yaw_change_deg", &RobotModel::max_yaw_change_deg)
      .def_readwrite("min_sole_gap_m", &RobotModel::min_sole_gap_m)
      .def_readwrite("swing_clearance_m", &RobotModel::swing_clearance_m)
      .def_readwrite("cost", &RobotModel::cost)
      .def("validate", &RobotModel::Validate,
           "Raises ValueError naming the key, its value and the rule.")
      .def("to_yaml", &RobotModelToYaml, "The YAML text of every key.");
  m.def("parse_robot_model", &ParseRobotModel, py::arg("text"), py::arg("source") = "robot",
        "The robot of YAML text (keys left out keep their defaults). Raises ParseError naming "
        "the source, line and key.");
  m.def(
      "read_robot_model", [](const std::string& path) { return ReadRobotModel(path); },
      py::arg("path"), "The robot of a YAML file (config/robot.yaml lists every key).");

  py::class_<PlannerOptions>(m, "PlannerOptions", "How the footstep search runs.")
      .def(py::init<>())
      .def_readwrite("goal_tolerance_m", &PlannerOptions::goal_tolerance_m)
      .def_readwrite("goal_yaw_tolerance_deg", &PlannerOptions::goal_yaw_tolerance_deg)
      .def_readwrite("heuristic_weight", &PlannerOptions::heuristic_weight,
                     "w >= 1: the plan costs at most w times the cheapest.")
      .def_readwrite("max_expansions", &PlannerOptions::max_expansions)
      .def_readwrite("action_spacing_m", &PlannerOptions::action_spacing_m)
      .def_readwrite("action_yaw_step_deg", &PlannerOptions::action_yaw_step_deg)
      .def("validate", &PlannerOptions::Validate);

  m.def(
      "plan_footsteps",
      [](const py::object& terrain, const Foot& foot, const Eigen::Vector3d& start,
         const std::vector<double>& goal, std::optional<RobotModel> robot,
         const PlannerOptions& options, const PipelineOptions& pipeline_options,
         std::optional<double> start_z, double goal_z) {
        RequireValue(goal.size() == 2 || goal.size() == 3, "goal", goal.size(),
                     "must be (x, y) or (x, y, yaw)");
        RobotModel model = robot.value_or(RobotModel{});
        if (!robot.has_value()) model.foot = foot.Description();
        PlanRequest request;
        request.start_W = Eigen::Vector3d(start.x(), start.y(), start_z.value_or(0.0));
        request.start_yaw_rad = start.z();
        request.start_height_given = start_z.has_value();
        request.goal_W = Eigen::Vector3d(goal[0], goal[1], goal_z);
        if (goal.size() == 3) request.goal_yaw_rad = goal[2];
        nlohmann::json plan;
        PlanResult result;
        if (py::isinstance<PatchMap>(terrain)) {
          const PatchMap& map = terrain.cast<const PatchMap&>();
          const auto source = MakeMapFootholdSource(map, foot);
          py::gil_scoped_release release;
          result = PlanFootsteps(*source, model, request, options);
          plan = PlanToJson(result, *source, request);
        } else {
          PointCloud storage;
          const PointCloud& cloud = CloudArgument(terrain, "terrain", &storage);
          py::gil_scoped_release release;
          const FootholdFinder finder(cloud, foot, pipeline_options);
          const auto source = MakeCloudFootholdSource(finder);
          result = PlanFootsteps(*source, model, request, options);
          plan = PlanToJson(result, *source, request);
        }
        std::vector<Eigen::Vector3d> positions, headings;
        for (const Footstep& s : result.steps) {
          positions.push_back(s.foothold.X_WS.t());
          headings.push_back(s.foothold.X_WS.R().col(0));
        }
        py::dict out = ToPython(plan);
        out["positions_W"] = ToArray(std::move(positions));
        out["headings_W"] = ToArray(std::move(headings));
        return out;
      },
      py::arg("terrain"), py::arg("foot"), py::arg("start"), py::arg("goal"),
      py::arg("robot") = std::nullopt, py::arg("options") = PlannerOptions{},
      py::arg("pipeline_options") = PipelineOptions{}, py::arg("start_z") = std::nullopt,
      py::arg("goal_z") = 0.0,
      "Footsteps from start = (x, y, yaw) (the feet's midpoint, m, and heading, rad about up) to "
      "goal = (x, y) or (x, y, yaw) over `terrain`: a PatchMap (its footholds, re-analysed at "
      "the wanted headings) or a cloud (a PointCloud or an (N, 3) / (H, W, 3) array, fitted on "
      "demand with pipeline_options where the planner wants to step). `robot` defaults to the "
      "default robot with `foot`. start_z, when given, makes the start a point (x, y, start_z) "
      "whose footholds are taken near its height; goal_z likewise places the goal point. "
      "Returns the plan file's dict (docs/planner.md: status, reason, steps, cost, stats, ...) "
      "with 'positions_W' and 'headings_W', (N, 3) arrays of the soles' centres and x axes. "
      "Raises ValueError for invalid options, robot or request.");
}

}  // namespace foothold::python
