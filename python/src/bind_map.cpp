#include <optional>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "foothold/io/patch_json.h"
#include "foothold/map/patch_map.h"

namespace foothold::python {

void BindMap(py::module_& m) {
  py::class_<MapPatch>(m, "MapPatch", "One foothold of a PatchMap.")
      .def(py::init([](const PatchRecord& record, const Eigen::Vector3d& p_W,
                       const Eigen::Vector3d& heading_W, double score) {
             return MapPatch{record, p_W, heading_W, score};
           }),
           py::arg("record"), py::arg("p_W"), py::arg("heading_W"), py::arg("score"))
      .def_readwrite("record", &MapPatch::record,
                     "The environment patch with its other fields (fit statistics, contact...).")
      .def_readwrite("p_W", &MapPatch::p_W,
                     "Where the foothold is in W (m): the sole centre, or the patch apex.")
      .def_readwrite("heading_W", &MapPatch::heading_W, "The sole's x axis in W (unit).")
      .def_readwrite("score", &MapPatch::score, "Higher is better.");
  py::class_<PatchMap>(m, "PatchMap",
                       "Footholds over ground-plane cells (the plane through the origin normal "
                       "to up_W), at most one per cell: the one with the highest score.")
      .def(py::init<const Eigen::Vector3d&, double>(), py::arg("up_W"), py::arg("cell_size_m"),
           "Raises ValueError unless up_W is finite and nonzero and 0 < cell_size_m < inf.")
      .def_property_readonly("up_W", &PatchMap::up_W)
      .def_property_readonly("cell_size_m", &PatchMap::cell_size_m)
      .def_property_readonly("patches", &PatchMap::patches,
                             "The footholds (a list copy), in the order their cells were filled.")
      .def("ground", &PatchMap::Ground, py::arg("p_W"), "Ground-plane coordinates of p_W (m).")
      .def("insert", &PatchMap::Insert, py::arg("patch"),
           "Adds the foothold unless its cell holds one with a score >= patch.score; returns "
           "whether it was kept.")
      .def("in_region", &PatchMap::InRegion, py::arg("lo_G"), py::arg("hi_G"),
           "Indices of the footholds whose ground coordinates lie in [lo_G, hi_G] (m), sorted.")
      .def("near", &PatchMap::Near, py::arg("p_W"), py::arg("radius_m"),
           "Indices of the footholds within radius_m (ground distance) of p_W, nearest first.")
      .def("best_near", &PatchMap::BestNear, py::arg("target_W"), py::arg("heading_W"),
           py::arg("radius_m"),
           "The index of the best foothold within radius_m of target_W for a robot facing "
           "heading_W (score weighted by distance and heading), or None.")
      .def(
          "to_json", [](const PatchMap& map) { return ToPython(map.ToJson()); },
          "{'up': [..], 'cell_size': m, 'patches': [...]} as a dict.")
      .def_static(
          "from_json",
          [](const py::object& json) { return PatchMap::FromJson(ToJson(json, "json")); },
          py::arg("json"), "The inverse of to_json. Raises ValueError naming the field.");
}

}  // namespace foothold::python
