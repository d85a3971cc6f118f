// The binding files of the `foothold` Python module, one per area of the library. Each adds its
// classes and functions to the module; module.cpp calls them in dependency order.
#pragma once

#include <pybind11/pybind11.h>

namespace foothold::python {

void BindGeometry(pybind11::module_& m);  // bind_geometry.cpp: Pose, exp/log of SO(3)
void BindPatch(pybind11::module_& m);     // bind_patch.cpp: Boundary, Patch, distance, sampling
void BindIo(pybind11::module_& m);        // bind_io.cpp: PointCloud, cloud and patch files
void BindFitting(pybind11::module_& m);   // bind_fitting.cpp: options, fits, neighborhoods
void BindContact(pybind11::module_& m);   // bind_contact.cpp: feet and the contact analysis
void BindMap(pybind11::module_& m);       // bind_map.cpp: PatchMap
void BindPipeline(pybind11::module_& m);  // bind_pipeline.cpp: options, config, seed fits, runs
void BindView(pybind11::module_& m);      // bind_view.cpp: PNG and HTML pictures
void BindPlan(pybind11::module_& m);      // bind_plan.cpp: robot model, footstep plans
void BindMapping(pybind11::module_& m);   // bind_mapping.cpp: the multi-frame mapper, poses

}  // namespace foothold::python
