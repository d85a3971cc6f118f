// Type conversions shared by the binding files: numpy arrays to and from the library's point
// spans and vectors, and nlohmann::json to and from Python objects. Conversions only: no logic
// of the library lives in the binding layer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "foothold/cloud/point_cloud.h"
#include "foothold/common/error.h"

namespace foothold::python {

namespace py = pybind11;

/// A C-contiguous float64 array; pybind11 converts other dtypes and layouts (copying only then).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
/// A C-contiguous float32 array, likewise.
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

/// A C-contiguous uint32 array, likewise (colours packed 0xAARRGGBB).
using ColourArray = py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>;

/// The points of an (N, 3) or (H, W, 3) array (any shape whose last axis is 3) as a span over
/// the array's own memory: no copy. The span is valid while `array` lives.
/// @throws std::invalid_argument naming `name` for another shape.
std::span<const Eigen::Vector3d> PointsView(const DoubleArray& array, std::string_view name);
std::span<const Eigen::Vector3f> PointsView(const FloatArray& array, std::string_view name);

/// A cloud of a copy of an (N, 3) array (unorganized: width N, height 1) or an (H, W, 3) array
/// (organized: width W, height H), with optional (N,) colours; fields x y z (and rgba), no
/// viewpoint. @throws std::invalid_argument naming `name` for another shape, or colours that
///     are not one per point.
PointCloud CloudFromArray(const FloatArray& points, const std::optional<ColourArray>& rgba,
                          std::string_view name);

/// The cloud a Python argument names: a foothold.PointCloud itself (no copy), or the cloud of
/// an (N, 3) or (H, W, 3) array-like (CloudFromArray, stored in `storage`). The reference is
/// valid while `cloud` and `storage` live.
/// @throws std::invalid_argument naming `name` for anything else.
const PointCloud& CloudArgument(const py::object& cloud, std::string_view name,
                                PointCloud* storage);

/// An (N, 3) float64 array that takes over `points` (moved to the heap, freed with the array):
/// no copy of the points.
py::array_t<double> ToArray(std::vector<Eigen::Vector3d>&& points);
/// An (N, 2) float64 array that takes over `points`.
py::array_t<double> ToArray(std::vector<Eigen::Vector2d>&& points);

/// A 1-D array that takes over `values`.
template <typename T>
py::array_t<T> ToArray(std::vector<T>&& values) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({static_cast<py::ssize_t>(owned->size())}, {sizeof(T)}, owned->data(),
                        free);
}

/// A Python object (dict, list, str, float, int, bool, None) equal to `json`.
py::object ToPython(const nlohmann::json& json);
/// The JSON value of a Python object that json.dumps accepts (dict, list, str, numbers, bools,
/// None). @throws std::invalid_argument naming `name` for anything else.
nlohmann::json ToJson(const py::handle& object, std::string_view name);

/// An options struct `T` built from keyword arguments: each keyword is set as the attribute of
/// that name (converted as its setter converts it), then `validate` checks the whole.
template <typename T, typename Validate>
T FromKeywords(const py::kwargs& kwargs, const char* type_name, Validate validate) {
  py::object object = py::cast(T{});
  const py::object property = py::module_::import("builtins").attr("property");
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key);
    const py::object member = py::getattr(py::type::of(object), key, py::none());
    RequireValue(py::isinstance(member, property), std::string(type_name) + "." + name,
                 std::string(py::repr(value)), std::string("is not a field of ") + type_name);
    object.attr(key) = value;
  }
  T options = object.cast<T>();
  validate(options);
  return options;
}

}  // namespace foothold::python
