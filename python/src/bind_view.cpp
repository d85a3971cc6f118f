#include <filesystem>

#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "convert.h"
#include "foothold/cloud/point_cloud.h"
#include "foothold/view/html_view.h"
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
}

}  // namespace foothold::python
