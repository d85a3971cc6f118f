#include "convert.h"

#include <stdexcept>
#include <string>

#include "foothold/common/error.h"

namespace foothold::python {
namespace {

template <typename Scalar, typename Array>
std::span<const Eigen::Matrix<Scalar, 3, 1>> View(const Array& array, std::string_view name) {
  std::string shape = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i) {
    shape += (i ? ", " : "") + std::to_string(array.shape(i));
  }
  shape += array.ndim() == 1 ? ",)" : ")";
  RequireValue(array.ndim() >= 2 && array.shape(array.ndim() - 1) == 3,
               std::string(name) + ".shape", shape, "must be (N, 3) or (H, W, 3)");
  // Eigen's fixed 3-vectors are three packed scalars (no padding), so the array's rows are
  // read in place.
  static_assert(sizeof(Eigen::Matrix<Scalar, 3, 1>) == 3 * sizeof(Scalar));
  const auto count = static_cast<std::size_t>(array.size() / 3);
  return {reinterpret_cast<const Eigen::Matrix<Scalar, 3, 1>*>(array.data()), count};
}

template <int Dim>
py::array_t<double> TakeOver(std::vector<Eigen::Matrix<double, Dim, 1>>&& points) {
  using Vector = Eigen::Matrix<double, Dim, 1>;
  static_assert(sizeof(Vector) == Dim * sizeof(double));
  auto* owned = new std::vector<Vector>(std::move(points));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<Vector>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size()), py::ssize_t{Dim}},
                             {sizeof(Vector), sizeof(double)},
                             reinterpret_cast<const double*>(owned->data()), free);
}

}  // namespace

std::span<const Eigen::Vector3d> PointsView(const DoubleArray& array, std::string_view name) {
  return View<double>(array, name);
}

std::span<const Eigen::Vector3f> PointsView(const FloatArray& array, std::string_view name) {
  return View<float>(array, name);
}

PointCloud CloudFromArray(const FloatArray& points, const std::optional<ColourArray>& rgba,
                          std::string_view name) {
  RequireValue(points.ndim() == 2 || points.ndim() == 3, std::string(name) + ".ndim", points.ndim(),
               "must be 2 (N, 3) or 3 (H, W, 3)");
  const std::span<const Eigen::Vector3f> view = PointsView(points, name);
  PointCloud cloud;
  cloud.points.assign(view.begin(), view.end());
  if (points.ndim() == 3) {
    cloud.width = static_cast<std::uint32_t>(points.shape(1));
    cloud.height = static_cast<std::uint32_t>(points.shape(0));
  } else {
    cloud.width = static_cast<std::uint32_t>(view.size());
    cloud.height = 1;
  }
  cloud.fields = {{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}};
  if (rgba) {
    cloud.rgba.assign(rgba->data(), rgba->data() + rgba->size());
    cloud.fields.push_back({"rgba", 'U', 4, 1});
  }
  ValidatePointCloud(cloud);
  return cloud;
}

const PointCloud& CloudArgument(const py::object& cloud, std::string_view name,
                                PointCloud* storage) {
  if (py::isinstance<PointCloud>(cloud)) return cloud.cast<const PointCloud&>();
  const FloatArray points = FloatArray::ensure(cloud);
  if (!points) {
    ThrowInvalid(name, py::str(py::type::of(cloud).attr("__name__")).cast<std::string>(),
                 "must be a foothold.PointCloud or an (N, 3) or (H, W, 3) array of points (m)");
  }
  *storage = CloudFromArray(points, std::nullopt, name);
  return *storage;
}

py::array_t<double> ToArray(std::vector<Eigen::Vector3d>&& points) {
  return TakeOver<3>(std::move(points));
}

py::array_t<double> ToArray(std::vector<Eigen::Vector2d>&& points) {
  return TakeOver<2>(std::move(points));
}

py::object ToPython(const nlohmann::json& json) {
  // Through the text form: nlohmann::json writes doubles in the shortest form that reads back
  // to the same double, and Python's json reads them exactly.
  return py::module_::import("json").attr("loads")(json.dump());
}

nlohmann::json ToJson(const py::handle& object, std::string_view name) {
  std::string text;
  try {
    text = py::module_::import("json")
               .attr("dumps")(object, py::arg("allow_nan") = false)
               .cast<std::string>();
  } catch (const py::error_already_set& e) {
    ThrowInvalid(
        name, py::str(py::type::of(object).attr("__name__")).cast<std::string>(),
        std::string("must be JSON (dict, list, str, finite numbers, bool, None): ") + e.what());
  }
  return nlohmann::json::parse(text);
}

}  // namespace foothold::python
