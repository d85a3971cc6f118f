// The `foothold` Python module (package foothold, extension foothold._foothold).
#include <string>

#include <pybind11/pybind11.h>

#include "bindings.h"
#include "foothold/common/error.h"
#include "foothold/common/version.h"

PYBIND11_MODULE(_foothold, m) {
  namespace py = pybind11;
  m.doc() =
      "foothold: bounded curved surface patches fitted to point clouds, and the contact of a "
      "robot foot with them (Kanoulas et al., Humanoids 2017). Units: meters, radians; frames "
      "in names (p_W, X_WL): docs/conventions.md.\n\n"
      "Errors: a value that breaks a documented rule raises ValueError with the library's "
      "message '<field> = <value>: <rule>'; a file that cannot be parsed raises "
      "foothold.ParseError (a ValueError) naming the file and where in it.";
  m.attr("__version__") = std::string(foothold::Version());
  // std::invalid_argument already becomes ValueError (pybind11's default translation).
  py::register_exception<foothold::ParseError>(m, "ParseError", PyExc_ValueError);
  foothold::python::BindGeometry(m);
  foothold::python::BindPatch(m);
  foothold::python::BindIo(m);
  foothold::python::BindFitting(m);
  foothold::python::BindContact(m);
  foothold::python::BindMap(m);
  foothold::python::BindPipeline(m);
  foothold::python::BindView(m);
  foothold::python::BindPlan(m);
  foothold::python::BindMapping(m);
}
