#include <filesystem>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "convert.h"
#include "foothold/cloud/point_cloud.h"
#include "foothold/view/html_view.h"
#include "foothold/view/map_markers.h"
#include "foothold/view/png_view.h"

namespace foothold::python {

void BindView(py::module_& m) {
  m.def(
      "write_png_view",
      [](const std::filesystem::path& path, const PointCloud& cloud, const py::object& map,
         int width, int height) {
        const nlohmann::json json = ToJson(map, "map");
        py::gil_scoped_release release;
        WritePngView(path, cloud, json, width, height);
      },
      py::arg("path"), py::arg("cloud"), py::arg("map") = py::none(), py::arg("width") = 960,
      py::arg("height") = 720,
      "A width x height PNG of the cloud (coloured by height) and the map's patches (red) and "
      "contacts (green soles, yellow points) from a fixed oblique camera. `map`: a dict as the "
      "HTML view reads it ({'foot', 'up', 'patches': [patch JSON + 'contact']}) or None. Raises "
      "ValueError for a size outside [16, 8192] or a bad map; RuntimeError if the file cannot "
      "be written.");
  m.def(
      "write_html_view",
      [](const std::filesystem::path& path, const PointCloud& cloud, const py::object& map) {
        const nlohmann::json json = ToJson(map, "map");
        py::gil_scoped_release release;
        WriteHtmlView(path, cloud, json);
      },
      py::arg("path"), py::arg("cloud"), py::arg("map") = py::none(),
      "A self-contained HTML page showing the cloud and the map in 3D (three.js inlined).");

  py::enum_<MapMarkerShape>(m, "MapMarkerShape", "How a marker's points are drawn.")
      .value("triangle_list", MapMarkerShape::kTriangleList, "Three vertices a triangle.")
      .value("sphere_list", MapMarkerShape::kSphereList, "Sphere centres of diameter_m.");
  py::class_<MapMarker>(m, "MapMarker",
                        "One marker of a map, as RViz's TRIANGLE_LIST or SPHERE_LIST.")
      .def_readonly("ns", &MapMarker::ns,
                    "'patches', 'soles', 'left_soles', 'right_soles' or 'contact_points'.")
      .def_readonly("shape", &MapMarker::shape)
      .def_property_readonly(
          "points_W",
          [](const MapMarker& marker) {
            return ToArray(std::vector<Eigen::Vector3d>(marker.points_W));
          },
          "(N, 3) points (m, the map's frame).")
      .def_readonly("diameter_m", &MapMarker::diameter_m, "A sphere list's sphere diameter (m).")
      .def_readonly("rgba", &MapMarker::rgba, "The colour, each channel in [0, 1].");
  py::class_<MapMarkerOptions>(m, "MapMarkerOptions", "How map_markers draws a map.")
      .def(py::init<>())
      .def_readwrite("lift_m", &MapMarkerOptions::lift_m)
      .def_readwrite("point_diameter_m", &MapMarkerOptions::point_diameter_m)
      .def_readwrite("patch_resolution", &MapMarkerOptions::patch_resolution);
  m.def(
      "map_markers",
      [](const py::object& map, const MapMarkerOptions& options) {
        return MapMarkers(ToJson(map, "map"), options);
      },
      py::arg("map") = py::none(), py::arg("options") = MapMarkerOptions{},
      "The map's five markers (patches red, soles green, a plan's left and right soles blue and "
      "orange, contact points yellow), always in that order, for RViz or any 3D viewer. Raises "
      "ValueError for a bad map or options.");
}

}  // namespace foothold::python
