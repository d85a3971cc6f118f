#include <optional>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "foothold/io/patch_json.h"
#include "foothold/map/map_json.h"
#include "foothold/map/patch_map.h"
#include "foothold/map/score.h"

namespace foothold::python {

void BindMap(py::module_& m) {
  py::class_<FootholdScore>(m, "FootholdScore", "The four factors of a score and their product.")
      .def_readonly("positive_residual", &FootholdScore::positive_residual, "f_pr")
      .def_readonly("stability", &FootholdScore::stability, "f_stab")
      .def_readonly("slope", &FootholdScore::slope, "f_slope")
      .def_readonly("fit", &FootholdScore::fit, "f_fit")
      .def_readonly("score", &FootholdScore::score, "The product, in (0, 1].");
  py::class_<MapPatch>(m, "MapPatch", "One foothold of a PatchMap.")
      .def(py::init([](const Patch& patch, const Eigen::Vector3d& p_W,
                       const Eigen::Vector3d& heading_W, double score) {
             return MapPatch{patch, p_W, heading_W, score};
           }),
           py::arg("patch"), py::arg("p_W"), py::arg("heading_W"), py::arg("score"))
      .def(py::init([](const PatchRecord& record, const Eigen::Vector3d& p_W,
                       const Eigen::Vector3d& heading_W, double score) {
             MapPatch p{record.patch, p_W, heading_W, score};
             p.extra = record.extra;
             return p;
           }),
           py::arg("record"), py::arg("p_W"), py::arg("heading_W"), py::arg("score"),
           "A foothold of a patch record: its extra fields become the foothold's extra.")
      .def_readwrite("patch", &MapPatch::patch, "The environment patch.")
      .def_readwrite("p_W", &MapPatch::p_W,
                     "Where the foothold is in W (m): the sole centre, or the patch apex.")
      .def_readwrite("heading_W", &MapPatch::heading_W, "The sole's x axis in W (unit).")
      .def_readwrite("score", &MapPatch::score, "Higher is better.")
      .def_readonly("fit", &MapPatch::fit, "The fit that gave the patch (FitSummary), or None.")
      .def_readonly("contact", &MapPatch::contact,
                    "The contact analysis (its contact has the positive residual), or None.")
      .def_readonly("slope_rad", &MapPatch::slope_rad,
                    "The sole normal's angle to up (rad), or None.")
      .def_readonly("noise_sigma_m", &MapPatch::noise_sigma_m,
                    "The sensor's noise sigma at the seed (m), or None.")
      .def_readonly("footprint", &MapPatch::footprint, "The footprint check, or None.")
      .def_readonly("score_terms", &MapPatch::score_terms,
                    "The score's four factors (FootholdScore), or None.")
      .def_property(
          "extra", [](const MapPatch& p) { return ToPython(p.extra); },
          [](MapPatch& p, const py::object& extra) { p.extra = ToJson(extra, "extra"); },
          "Fields of a map entry read back that foothold does not know (a dict).")
      .def(
          "to_json", [](const MapPatch& p) { return ToPython(MapPatchToJson(p)); },
          "The map entry's JSON object (map_file.h) as a dict.");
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
