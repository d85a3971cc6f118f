#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "convert.h"
#include "foothold/cloud/point_cloud.h"
#include "foothold/common/error.h"
#include "foothold/io/cloud_io.h"
#include "foothold/io/depth_image.h"
#include "foothold/io/patch_json.h"
#include "foothold/io/pcd.h"
#include "foothold/io/pinhole_intrinsics.h"
#include "foothold/io/ply.h"

namespace foothold::python {
namespace {

Eigen::Vector4d Wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// Writable views into a cloud's storage, kept alive by the cloud's Python object `self`.
py::array PointsArray(py::object self, bool grid) {
  PointCloud& cloud = self.cast<PointCloud&>();
  float* data = cloud.points.empty() ? nullptr : cloud.points.data()->data();
  if (grid) {
    RequireValue(static_cast<std::size_t>(cloud.width) * cloud.height == cloud.size(),
                 "PointCloud.width * height",
                 std::to_string(cloud.width) + " * " + std::to_string(cloud.height),
                 "must equal the number of points for a grid view");
    return py::array_t<float>({static_cast<py::ssize_t>(cloud.height),
                               static_cast<py::ssize_t>(cloud.width), py::ssize_t{3}},
                              {static_cast<py::ssize_t>(cloud.width * sizeof(Eigen::Vector3f)),
                               static_cast<py::ssize_t>(sizeof(Eigen::Vector3f)),
                               static_cast<py::ssize_t>(sizeof(float))},
                              data, self);
  }
  return py::array_t<float>({static_cast<py::ssize_t>(cloud.size()), py::ssize_t{3}},
                            {sizeof(Eigen::Vector3f), sizeof(float)}, data, self);
}

}  // namespace

void BindIo(py::module_& m) {
  py::class_<FieldInfo>(m, "FieldInfo",
                        "One field of the file a cloud came from (PCD FIELDS/SIZE/TYPE/COUNT, PLY "
                        "properties).")
      .def_readonly("name", &FieldInfo::name)
      .def_readonly("type", &FieldInfo::type, "'F' float, 'I' signed, 'U' unsigned integer.")
      .def_readonly("size_bytes", &FieldInfo::size_bytes, "1, 2, 4 or 8.")
      .def_readonly("count", &FieldInfo::count, "Elements per point; 0 for a PLY list property.")
      .def("__repr__", [](const FieldInfo& f) {
        return "FieldInfo(" + f.name + ", " + std::string(1, f.type) +
               std::to_string(f.size_bytes) + " x" + std::to_string(f.count) + ")";
      });

  py::class_<PointCloud>(
      m, "PointCloud",
      "A cloud of 3D points (m) with its grid, sensor viewpoint, source fields and optional "
      "colour. Invalid returns are NaN; an organized cloud keeps them so that the grid stays.\n\n"
      "`points` and `points_grid` are writable float32 views of the cloud's own memory (no "
      "copy); they keep the cloud alive. The number of points is fixed once the cloud exists, "
      "so a view never dangles.")
      .def(py::init([](const FloatArray& points, const std::optional<ColourArray>& rgba) {
             return CloudFromArray(points, rgba, "points");
           }),
           py::arg("points"), py::arg("rgba") = py::none(),
           "A cloud of a copy of `points`: (N, 3) gives an unorganized cloud (width N, height 1), "
           "(H, W, 3) an organized one (width W, height H). rgba: optional (N,) uint32 colours "
           "packed 0xAARRGGBB. Fields x y z (and rgba); no viewpoint.")
      .def_property_readonly(
          "points", [](py::object self) { return PointsArray(self, false); },
          "(N, 3) float32 view of the points (m), row-major grid order.")
      .def_property_readonly(
          "points_grid", [](py::object self) { return PointsArray(self, true); },
          "(height, width, 3) float32 view of the points (m). Raises ValueError when width x "
          "height is not the number of points.")
      .def_property_readonly(
          "rgba",
          [](py::object self) {
            PointCloud& cloud = self.cast<PointCloud&>();
            return py::array_t<std::uint32_t>(
                {static_cast<py::ssize_t>(cloud.rgba.size())}, {sizeof(std::uint32_t)},
                cloud.rgba.empty() ? nullptr : cloud.rgba.data(), self);
          },
          "(N,) uint32 view of the colours, 0xAARRGGBB (blue in the low byte); (0,) when none.")
      .def_readonly("width", &PointCloud::width,
                    "Organized: grid width; unorganized: the number of points.")
      .def_readonly("height", &PointCloud::height, "Organized: grid height (> 1); else 1.")
      .def_readwrite("sensor_origin", &PointCloud::sensor_origin,
                     "The sensor position (m) in the cloud's frame (PCD VIEWPOINT).")
      .def_property(
          "sensor_orientation", [](const PointCloud& c) { return Wxyz(c.sensor_orientation); },
          [](PointCloud& c, const Eigen::Vector4d& wxyz) {
            c.sensor_orientation = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
          },
          "The sensor orientation as a quaternion (w, x, y, z).")
      .def_readwrite("has_viewpoint", &PointCloud::has_viewpoint,
                     "Whether the file gave a viewpoint; otherwise the sensor is at the origin.")
      .def_readonly("fields", &PointCloud::fields, "The source file's fields, in file order.")
      .def_property_readonly("is_organized", &PointCloud::IsOrganized,
                             "Whether the cloud is a grid with more than one row.")
      .def_property_readonly("has_colour", &PointCloud::HasColour)
      .def("__len__", &PointCloud::size)
      .def("valid_count", &CountValidPoints, "The number of valid (all-finite) points.")
      .def(
          "valid_bounds",
          [](const PointCloud& c) -> std::optional<std::pair<Eigen::Vector3f, Eigen::Vector3f>> {
            const Eigen::AlignedBox3f box = ValidBounds(c);
            if (box.isEmpty()) return std::nullopt;
            return std::make_pair(box.min(), box.max());
          },
          "(min, max) corners (m) of the valid points, or None when there is none.")
      .def("validate", &ValidatePointCloud,
           "Checks the invariants (size = width x height, rgba empty or one per point, a finite "
           "viewpoint with a unit quaternion). Raises ValueError naming the broken rule.")
      .def("__repr__", [](const PointCloud& c) {
        return "PointCloud(" + std::to_string(c.size()) + " points, " +
               (c.IsOrganized() ? std::to_string(c.width) + "x" + std::to_string(c.height)
                                : std::string("unorganized")) +
               ")";
      });

  py::class_<PinholeIntrinsics>(m, "PinholeIntrinsics",
                                "Pinhole intrinsics of a depth camera (pixels): camera frame x "
                                "right, y down, z forward; pixel centres at integers.")
      .def(py::init([](double fx, double fy, double cx, double cy) {
             PinholeIntrinsics k{fx, fy, cx, cy};
             k.Validate();
             return k;
           }),
           py::arg("fx"), py::arg("fy"), py::arg("cx"), py::arg("cy"),
           "Raises ValueError unless fx, fy are finite and > 0 and cx, cy finite.")
      .def_readonly("fx", &PinholeIntrinsics::fx)
      .def_readonly("fy", &PinholeIntrinsics::fy)
      .def_readonly("cx", &PinholeIntrinsics::cx)
      .def_readonly("cy", &PinholeIntrinsics::cy);

  py::enum_<CloudFormat>(m, "CloudFormat")
      .value("pcd", CloudFormat::kPcd)
      .value("ply", CloudFormat::kPly)
      .value("png", CloudFormat::kDepthPng);
  m.def("cloud_format_from_path", &CloudFormatFromPath, py::arg("path"),
        "The format named by the extension (.pcd, .ply, .png; any case). Raises ParseError for "
        "another.");
  m.def(
      "read_cloud",
      [](const std::filesystem::path& path, double depth_units_per_meter,
         const std::optional<PinholeIntrinsics>& intrinsics) {
        CloudReadOptions options;
        options.depth_units_per_meter = depth_units_per_meter;
        options.intrinsics = intrinsics;
        py::gil_scoped_release release;
        return ReadCloud(path, options);
      },
      py::arg("path"), py::arg("depth_units_per_meter") = 1000.0,
      py::arg("intrinsics") = py::none(),
      "Reads a .pcd, .ply or 16-bit depth .png (back-projected with `intrinsics` and "
      "depth_units_per_meter: 5000 for TUM RGB-D, 1000 for most sensors). Raises ParseError "
      "naming the file if it cannot be read or parsed; ValueError for a .png without "
      "intrinsics.");
  m.def(
      "write_cloud",
      [](const PointCloud& cloud, const std::filesystem::path& path) {
        py::gil_scoped_release release;
        WriteCloud(cloud, path);
      },
      py::arg("cloud"), py::arg("path"),
      "Writes a binary .pcd or binary little-endian .ply. Raises ParseError for another "
      "extension, ValueError for an invalid cloud, RuntimeError if the file cannot be written.");
  py::enum_<PlyFormat>(m, "PlyFormat")
      .value("binary_little_endian", PlyFormat::kBinaryLittleEndian)
      .value("binary_big_endian", PlyFormat::kBinaryBigEndian)
      .value("ascii", PlyFormat::kAscii);
  m.def(
      "write_ply",
      [](const PointCloud& cloud, const std::filesystem::path& path, PlyFormat format) {
        py::gil_scoped_release release;
        WritePly(cloud, path, format);
      },
      py::arg("cloud"), py::arg("path"), py::arg("format") = PlyFormat::kBinaryLittleEndian,
      "Writes a PLY file in `format`.");
  m.def(
      "read_depth_png",
      [](const std::filesystem::path& path) {
        DepthImage image = ReadDepthPng(path);
        auto* depth = new std::vector<std::uint16_t>(std::move(image.depth));
        py::capsule free(depth,
                         [](void* p) { delete static_cast<std::vector<std::uint16_t>*>(p); });
        return py::array_t<std::uint16_t>(
            {static_cast<py::ssize_t>(image.height), static_cast<py::ssize_t>(image.width)},
            {static_cast<py::ssize_t>(image.width * sizeof(std::uint16_t)),
             static_cast<py::ssize_t>(sizeof(std::uint16_t))},
            depth->data(), free);
      },
      py::arg("path"),
      "A 16-bit grayscale PNG as an (H, W) uint16 array of depths in sensor units (0 = no "
      "return). Raises ParseError naming the file.");
  m.def(
      "depth_image_to_cloud",
      [](const py::array_t<std::uint16_t, py::array::c_style | py::array::forcecast>& depth,
         const PinholeIntrinsics& intrinsics, double units_per_meter) {
        RequireValue(depth.ndim() == 2, "depth.ndim", depth.ndim(), "must be 2 (H, W)");
        DepthImage image;
        image.height = static_cast<std::uint32_t>(depth.shape(0));
        image.width = static_cast<std::uint32_t>(depth.shape(1));
        image.depth.assign(depth.data(), depth.data() + depth.size());
        return DepthImageToCloud(image, intrinsics, units_per_meter);
      },
      py::arg("depth"), py::arg("intrinsics"), py::arg("units_per_meter"),
      "Back-projects an (H, W) depth image into an organized cloud in the camera frame (m); "
      "depth 0 gives a NaN point.");

  // Patch files.
  py::class_<PatchRecord>(m, "PatchRecord",
                          "One patch of a patch file and the other fields of its JSON object.")
      .def(py::init([](const Patch& patch, const py::object& extra) {
             return PatchRecord{
                 patch, extra.is_none() ? nlohmann::json::object() : ToJson(extra, "extra")};
           }),
           py::arg("patch"), py::arg("extra") = py::none())
      .def_readwrite("patch", &PatchRecord::patch)
      .def_property(
          "extra", [](const PatchRecord& r) { return ToPython(r.extra); },
          [](PatchRecord& r, const py::object& extra) { r.extra = ToJson(extra, "extra"); },
          "The object's fields other than surface, boundary, k, d, r, t (a dict copy; assign "
          "to change).")
      .def(
          "to_json", [](const PatchRecord& r) { return ToPython(PatchRecordToJson(r)); },
          "The patch fields merged with the extra fields.")
      .def_static(
          "from_json",
          [](const py::object& json, const std::string& path) {
            return PatchRecordFromJson(ToJson(json, "json"), path);
          },
          py::arg("json"), py::arg("path") = "");
  py::class_<PatchFile>(m, "PatchFile", "The contents of a patch file (docs/patch-json.md).")
      .def(py::init([](const std::vector<PatchRecord>& patches, const py::object& extra) {
             return PatchFile{patches,
                              extra.is_none() ? nlohmann::json::object() : ToJson(extra, "extra")};
           }),
           py::arg("patches") = std::vector<PatchRecord>{}, py::arg("extra") = py::none())
      .def_readwrite("patches", &PatchFile::patches, "The records (a list copy; assign to change).")
      .def_property(
          "extra", [](const PatchFile& f) { return ToPython(f.extra); },
          [](PatchFile& f, const py::object& extra) { f.extra = ToJson(extra, "extra"); },
          "Top-level fields other than 'patches' (a dict copy).");
  m.def("read_patches", &ReadPatches, py::arg("path"),
        "The patches of a patch file. Raises ParseError naming the file (and the field's JSON "
        "path) if it cannot be read or parsed.");
  m.def("parse_patches", &ParsePatches, py::arg("text"), py::arg("source") = "<string>",
        "The patches of a patch file's text; `source` starts every error message.");
  m.def("format_patches", &FormatPatches, py::arg("file"),
        "The text of a {\"patches\": [...]} file (2-space indented).");
  m.def("write_patches", &WritePatches, py::arg("path"), py::arg("file"),
        "Writes format_patches(file) to `path`.");
}

}  // namespace foothold::python
