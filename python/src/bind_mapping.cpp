// Bindings of the multi-frame mapper (C++ mapping/) and of the pose files it reads (io/
// pose_file.h): Mapper, MapperOptions, MapUpdate, read_tum_trajectory, read_pose_matrix,
// transform_cloud.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "convert.h"
#include "foothold/cloud/transform_cloud.h"
#include "foothold/contact/foot.h"
#include "foothold/io/pose_file.h"
#include "foothold/mapping/mapper.h"
#include "foothold/mapping/mapper_json.h"

namespace py = pybind11;

namespace foothold::python {

void BindMapping(py::module_& m) {
  py::class_<StampedPose>(m, "StampedPose", "One pose of a trajectory: when (s) and X_WS.")
      .def_readonly("time_s", &StampedPose::time_s)
      .def_readonly("X_WS", &StampedPose::X_WS);
  m.def("read_tum_trajectory", &ReadTumTrajectory, py::arg("path"),
        "A TUM RGB-D trajectory file (timestamp tx ty tz qx qy qz qw per line: the sensor's pose "
        "in the world), as a list of StampedPose. Raises ParseError naming the file and line.");
  m.def("read_pose_matrix", &ReadPoseMatrix, py::arg("path"),
        "A 4x4 camera-to-world matrix file (7-Scenes, 3DMatch: frame-N.pose.txt) as a Pose, its "
        "rotation made exactly orthonormal. Raises ParseError naming the file.");
  m.def("pose_matrix_path_for", &PoseMatrixPathFor, py::arg("frame"),
        "The pose matrix file beside a frame: frame-000150.depth.png -> frame-000150.pose.txt.");
  m.def(
      "transform_cloud",
      [](const PointCloud& cloud, const Pose& X_BA) { return TransformCloud(cloud, X_BA); },
      py::arg("cloud"), py::arg("X_BA"),
      "The cloud of frame A in frame B: points moved, NaNs and the grid kept, the viewpoint "
      "composed (has_viewpoint set).");

  py::class_<MapperOptions>(m, "MapperOptions",
                            "Options of the multi-frame mapper (docs/mapping.md): the pipeline "
                            "each frame runs and the fusion's rules. Lengths in m, angles in "
                            "degrees.")
      .def(py::init([](const py::kwargs& kwargs) {
             return FromKeywords<MapperOptions>(kwargs, "MapperOptions",
                                                [](const MapperOptions& o) { o.Validate(); });
           }),
           "Defaults, overridden by the keyword arguments (field names, e.g. "
           "MapperOptions(region_radius_m=3.0)). Raises ValueError for an unknown field or "
           "options that fail validate().")
      .def_readwrite("pipeline", &MapperOptions::pipeline,
                     "The pipeline each frame runs in W; its up_W is the world's up (None: found "
                     "on the first frame).")
      .def_readwrite("region_radius_m", &MapperOptions::region_radius_m,
                     "Keep the footholds within this ground distance of the latest sensor (inf: "
                     "all).")
      .def_readwrite("same_surface_angle_deg", &MapperOptions::same_surface_angle_deg)
      .def_readwrite("surface_sigmas", &MapperOptions::surface_sigmas)
      .def_readwrite("pose_error_m", &MapperOptions::pose_error_m)
      .def_readwrite("pose_error_deg", &MapperOptions::pose_error_deg)
      .def_readwrite("merge_distance_m", &MapperOptions::merge_distance_m,
                     "0: half the map's cell size.")
      .def_readwrite("min_seen_points", &MapperOptions::min_seen_points)
      .def_readwrite("max_obstacle_points", &MapperOptions::max_obstacle_points)
      .def_readwrite("min_consistent_share", &MapperOptions::min_consistent_share)
      .def_readwrite("max_judge_points", &MapperOptions::max_judge_points)
      .def("validate", &MapperOptions::Validate,
           "Raises ValueError naming the option, its value and the rule.");

  py::class_<MapUpdate>(m, "MapUpdate", "What one frame did to the map.")
      .def_readonly("frame", &MapUpdate::frame)
      .def_readonly("seeds", &MapUpdate::seeds)
      .def_readonly("footholds", &MapUpdate::footholds, "Footholds in the frame's own map.")
      .def_readonly("added", &MapUpdate::added)
      .def_readonly("merged", &MapUpdate::merged)
      .def_readonly("replaced", &MapUpdate::replaced)
      .def_readonly("outranked", &MapUpdate::outranked)
      .def_readonly("changed", &MapUpdate::changed)
      .def_readonly("evicted", &MapUpdate::evicted)
      .def_readonly("map_size", &MapUpdate::map_size)
      .def_readonly("surface_offset_m", &MapUpdate::surface_offset_m,
                    "Median offset of the frame's surfaces from the map's (NaN without pairs).")
      .def_readonly("offset_samples", &MapUpdate::offset_samples)
      .def_readonly("pose_suspect", &MapUpdate::pose_suspect)
      .def_readonly("warning", &MapUpdate::warning)
      .def_readonly("pipeline_timings", &MapUpdate::pipeline_timings)
      .def_readonly("transform_s", &MapUpdate::transform_s)
      .def_readonly("fusion_s", &MapUpdate::fusion_s)
      .def(
          "to_json", [](const MapUpdate& u) { return ToPython(MapUpdateToJson(u)); },
          "The update as a dict (what `foothold map` writes under \"updates\").");

  py::class_<FrameAnalysis>(m, "FrameAnalysis",
                            "One frame analysed for the map (analyze_frame): what Mapper.fuse "
                            "needs of it. Picklable (as the CBOR of its JSON), so frames can be "
                            "analysed on other processes or machines (foothold.dask).")
      .def_readonly("footholds", &FrameAnalysis::footholds, "The frame's own map entries, in W.")
      .def_property_readonly("judge_points_W",
                             [](const FrameAnalysis& a) {
                               std::vector<Eigen::Vector3d> points;
                               for (const Eigen::Vector3f& p : a.judge_points_W) {
                                 points.push_back(p.cast<double>());
                               }
                               return ToArray(std::move(points));
                             })
      .def_readonly("sensor_W", &FrameAnalysis::sensor_W)
      .def_readonly("up_W", &FrameAnalysis::up_W)
      .def_readonly("cell_size_m", &FrameAnalysis::cell_size_m)
      .def_readonly("seeds", &FrameAnalysis::seeds)
      .def("to_json", [](const FrameAnalysis& a) { return ToPython(FrameAnalysisToJson(a)); })
      .def(py::pickle(
          [](const FrameAnalysis& a) {
            const std::vector<std::uint8_t> cbor = nlohmann::json::to_cbor(FrameAnalysisToJson(a));
            return py::bytes(reinterpret_cast<const char*>(cbor.data()), cbor.size());
          },
          [](const py::bytes& state) {
            const std::string bytes = state;
            return FrameAnalysisFromJson(nlohmann::json::from_cbor(bytes));
          }));
  m.def(
      "mapper_world_up",
      [](const py::object& cloud, const Pose& X_WS, const MapperOptions& options) {
        PointCloud storage;
        return MapperWorldUp(CloudArgument(cloud, "cloud_S", &storage), X_WS, options);
      },
      py::arg("cloud_S"), py::arg("X_WS"), py::arg("options") = MapperOptions{},
      "The world's up for a map whose first frame is cloud_S at X_WS: options.pipeline.up_W, "
      "else found on the frame in its sensor frame and carried into W.");
  m.def(
      "analyze_frame",
      [](const py::object& cloud, const Pose& X_WS, const Foot& foot, const MapperOptions& options,
         const Eigen::Vector3d& up_W) {
        PointCloud storage;
        const PointCloud& points = CloudArgument(cloud, "cloud_S", &storage);
        py::gil_scoped_release release;
        return AnalyzeFrame(points, X_WS, foot, options, up_W);
      },
      py::arg("cloud_S"), py::arg("X_WS"), py::arg("foot"), py::arg("options"), py::arg("up_W"),
      "The pipeline's part of Mapper.add for one frame (with the map's up): fuse the results in "
      "frame order with Mapper.fuse for the map Mapper.add gives.");

  py::class_<Mapper>(m, "Mapper",
                     "A world patch map grown from a sequence of clouds with their sensor poses "
                     "(docs/mapping.md); the same map as `foothold map` for the same frames.")
      .def(py::init<const Foot&, const MapperOptions&>(), py::arg("foot"),
           py::arg("options") = MapperOptions{})
      .def(
          "add",
          [](Mapper& mapper, const py::object& cloud, const Pose& X_WS) {
            PointCloud storage;
            const PointCloud& points = CloudArgument(cloud, "cloud", &storage);
            py::gil_scoped_release release;
            return mapper.Add(points, X_WS);
          },
          py::arg("cloud_S"), py::arg("X_WS"),
          "Adds a frame: the cloud in its sensor frame S (a PointCloud or an (N, 3) / (H, W, 3) "
          "array, m) and the pose of S in the world. Returns its MapUpdate.")
      .def(
          "fuse",
          [](Mapper& mapper, const FrameAnalysis& analysis) {
            py::gil_scoped_release release;
            return mapper.Fuse(analysis);
          },
          py::arg("analysis"),
          "Fuses a frame analysed by analyze_frame (frames in order): add(cloud, X) is "
          "fuse(analyze_frame(cloud, X, foot, options, up)).")
      .def("set_up", &Mapper::set_up, py::arg("up"),
           "Sets how the map's up was found (mapper_world_up), before the first fuse.")
      .def_property_readonly("map", &Mapper::map, py::return_value_policy::copy,
                             "The map now (a PatchMap copy). Raises RuntimeError before the "
                             "first frame.")
      .def_property_readonly("frames", &Mapper::frames)
      .def_property_readonly("up", &Mapper::up, "The world's up and how it was found.")
      .def_property_readonly("cell_size_m", &Mapper::cell_size_m)
      .def_property_readonly("radius_m", &Mapper::radius_m)
      .def_property_readonly("sensor_W", &Mapper::sensor_W, "The latest sensor position (m).")
      .def(
          "to_json", [](const Mapper& mapper) { return ToPython(MapperMapFileJson(mapper)); },
          "The map file's JSON as a dict (what `foothold map --out` writes, less \"updates\").");
}

}  // namespace foothold::python
