#include <pybind11/eigen.h>
#include <pybind11/operators.h>

#include "bindings.h"
#include "foothold/common/error.h"
#include "foothold/geometry/pose.h"
#include "foothold/geometry/so3.h"

namespace foothold::python {

namespace py = pybind11;

void BindGeometry(py::module_& m) {
  m.def("hat", &Hat, py::arg("v"), "[v]x, the skew-symmetric matrix with [v]x w = v x w.");
  m.def("exp_so3", &Exp, py::arg("r"),
        "The rotation matrix of rotation vector r (axis * angle, rad). Any finite r is accepted.");
  m.def("log_so3", &Log, py::arg("R"),
        "The rotation vector (rad) of rotation matrix R, with |r| in [0, pi]. R must be a "
        "rotation (orthonormal, det +1) to about 1e-9.");
  m.def("normalize_rotation_vector", &NormalizeRotationVector, py::arg("r"),
        "The rotation vector of the same rotation as r with |result| <= pi.");

  py::class_<Pose>(m, "Pose",
                   "A rigid pose X_WL: frame L expressed in frame W. p_W = R p_L + t with R = "
                   "exp_so3(r), r the rotation vector (rad), t the translation (m).")
      .def(py::init<>(), "The identity pose.")
      .def(py::init<const Eigen::Vector3d&, const Eigen::Vector3d&>(), py::arg("r"), py::arg("t"),
           "Pose with rotation vector r (rad) and translation t (m). Raises ValueError if a "
           "component is not finite.")
      .def_static("from_rotation", &Pose::FromRotation, py::arg("R_WL"), py::arg("t_WL"),
                  "Pose from a rotation matrix (orthonormal to ~1e-9) and a translation (m). "
                  "Raises ValueError if an entry is not finite.")
      .def(py::pickle([](const Pose& X) { return py::make_tuple(X.r(), X.t()); },
                      [](const py::tuple& state) {
                        RequireValue(state.size() == 2, "Pose state size", state.size(),
                                     "must be 2 (r, t)");
                        return Pose(state[0].cast<Eigen::Vector3d>(),
                                    state[1].cast<Eigen::Vector3d>());
                      }),
           "Pickled as (r, t), its exact state.")
      .def_property_readonly("r", &Pose::r, "Rotation vector (rad).")
      .def_property_readonly("t", &Pose::t, "Translation (m).")
      .def_property_readonly("R", &Pose::R, "Rotation matrix.")
      .def("to_world", &Pose::ToWorld, py::arg("p_L"), "p_W = R p_L + t.")
      .def("to_local", &Pose::ToLocal, py::arg("p_W"), "p_L = R^T (p_W - t).")
      .def("direction_to_world", &Pose::DirectionToWorld, py::arg("v_L"),
           "A direction (no translation) from L to W.")
      .def("direction_to_local", &Pose::DirectionToLocal, py::arg("v_W"),
           "A direction (no translation) from W to L.")
      .def(py::self * py::self, "X_WL * X_LB = X_WB.")
      .def("inverse", &Pose::Inverse, "X_LW.")
      .def("__repr__", [](const Pose& X) {
        return "Pose(r=" + py::repr(py::cast(X.r())).cast<std::string>() +
               ", t=" + py::repr(py::cast(X.t())).cast<std::string>() + ")";
      });
}

}  // namespace foothold::python
