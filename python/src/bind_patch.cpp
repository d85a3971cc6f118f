#include <array>
#include <random>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "foothold/io/patch_json.h"
#include "foothold/patch/boundary.h"
#include "foothold/patch/canonical.h"
#include "foothold/patch/distance.h"
#include "foothold/patch/patch.h"
#include "foothold/patch/ray.h"
#include "foothold/patch/sampling.h"

namespace foothold::python {

void BindPatch(py::module_& m) {
  py::enum_<SurfaceType>(m, "SurfaceType",
                         "The seven surfaces of a patch, named as in the patch JSON format.")
      .value("plane", SurfaceType::kPlane)
      .value("elliptic_paraboloid", SurfaceType::kEllipticParaboloid)
      .value("hyperbolic_paraboloid", SurfaceType::kHyperbolicParaboloid)
      .value("cylindric_paraboloid", SurfaceType::kCylindricParaboloid)
      .value("circular_paraboloid", SurfaceType::kCircularParaboloid)
      .value("sphere", SurfaceType::kSphere)
      .value("cylinder", SurfaceType::kCylinder);
  py::enum_<BoundaryType>(m, "BoundaryType", "The four patch boundaries.")
      .value("circle", BoundaryType::kCircle)
      .value("ellipse", BoundaryType::kEllipse)
      .value("rectangle", BoundaryType::kRectangle)
      .value("quad", BoundaryType::kQuad);
  m.def("is_paraboloid", &IsParaboloid, py::arg("surface"),
        "True for the five paraboloid types and the plane (Eq. 1).");
  m.def("is_allowed_boundary", &IsAllowedBoundary, py::arg("surface"), py::arg("boundary"),
        "Whether `boundary` may bound a patch of `surface` (elliptic and hyperbolic -> ellipse; "
        "cylindric paraboloid and cylinder -> rectangle; circular paraboloid and sphere -> "
        "circle; plane -> any).");

  py::class_<Boundary>(m, "Boundary",
                       "A closed convex region in a patch's local xy plane (m): circle [r], "
                       "ellipse [dx, dy], rectangle [dx, dy] (half-widths) or quad [d1, d2, d3, "
                       "d4, gamma] (vertices d_i (cos a_i, sin a_i), a = (g, pi - g, pi + g, -g), "
                       "0 < g < pi/2).")
      .def_static("circle", &Boundary::Circle, py::arg("radius_m"),
                  "Raises ValueError unless 0 < radius_m < inf.")
      .def_static("ellipse", &Boundary::Ellipse, py::arg("dx_m"), py::arg("dy_m"),
                  "Raises ValueError unless both radii are positive and finite.")
      .def_static("rectangle", &Boundary::Rectangle, py::arg("dx_m"), py::arg("dy_m"),
                  "Half-widths (m). Raises ValueError unless both are positive and finite.")
      .def_static("quad", &Boundary::Quad, py::arg("d1_m"), py::arg("d2_m"), py::arg("d3_m"),
                  py::arg("d4_m"), py::arg("gamma_rad"),
                  "Raises ValueError unless every d_i > 0 is finite and 0 < gamma < pi/2.")
      .def_static(
          "from_parameters",
          [](BoundaryType type, const std::vector<double>& d) {
            return Boundary::FromParameters(type, d);
          },
          py::arg("type"), py::arg("d"),
          "From the patch JSON 'd' list for `type` (1, 2, 2 or 5 values). Raises ValueError for "
          "a wrong count or a value out of range.")
      .def_property_readonly("type", &Boundary::type)
      .def_property_readonly(
          "parameters",
          [](const Boundary& b) {
            return std::vector<double>(b.parameters().begin(), b.parameters().end());
          },
          "The 'd' parameters (m, rad) in the order above.")
      .def("implicit", &Boundary::Implicit, py::arg("u"),
           "Implicit boundary function at local point u (m), <= 0 inside: Eq. 2 for circle and "
           "ellipse (dimensionless); the largest signed distance to the edges' lines (m) for "
           "rectangle and quad (Eq. 4).")
      .def("contains", &Boundary::Contains, py::arg("u"), py::arg("tolerance") = 0.0,
           "implicit(u) <= tolerance.")
      .def(
          "vertices", [](const Boundary& b) { return ToArray(b.Vertices()); },
          "The (4, 2) vertices (m) of a rectangle or quad, counter-clockwise from v1; (0, 2) for "
          "conics.")
      .def_property_readonly("is_polygon", &Boundary::IsPolygon)
      .def("area", &Boundary::Area, "Enclosed area (m^2).")
      .def("bounding_box", &Boundary::BoundingBox,
           "Axis-aligned bounding box in the local xy plane: (min, max) corners (m).")
      .def("inscribed_radius", &Boundary::InscribedRadius,
           "Distance (m) from the origin to the nearest boundary point.")
      .def("circumscribed_radius", &Boundary::CircumscribedRadius,
           "Distance (m) from the origin to the farthest boundary point.")
      .def(
          "sample_perimeter",
          [](const Boundary& b, int n) { return ToArray(b.SamplePerimeter(n)); }, py::arg("n"),
          "(n, 2) points (m) on the boundary curve, counter-clockwise (polygons: max(n, 4), every "
          "vertex included). Raises ValueError if n < 3.")
      .def(py::self == py::self)
      .def("__repr__", [](const Boundary& b) {
        std::string text = "Boundary." + std::string(ToString(b.type())) + "(";
        for (std::size_t i = 0; i < b.parameters().size(); ++i) {
          text += (i ? ", " : "") + py::repr(py::float_(b.parameters()[i])).cast<std::string>();
        }
        return text + ")";
      });

  py::class_<Patch>(m, "Patch",
                    "A bounded curved surface patch (paper Sec. II): a height field z = zl(u) "
                    "over a boundary in its local frame L (apex at the origin, z the normal "
                    "there, toward the sensor), placed in the world by the pose X_WL. Positive "
                    "curvature is concave (a bowl), negative convex (a dome). Format and "
                    "rules: docs/patch-json.md.")
      .def(py::init([](SurfaceType surface, const std::vector<double>& k, const Boundary& boundary,
                       const Pose& pose) {
             return Patch::FromCurvatureList(surface, k, boundary, pose);
           }),
           py::arg("surface"), py::arg("k"), py::arg("boundary"), py::arg("pose"),
           "A validated patch; k in the JSON form (1/m): [kx, ky] for paraboloids and planes, "
           "[k] for sphere and cylinder. Raises ValueError naming the field, value and rule.")
      .def_property_readonly("surface", &Patch::surface)
      .def_property_readonly("k", &Patch::k,
                             "Principal curvatures at the apex (1/m): (k, k) for a sphere, (0, k) "
                             "for a cylinder.")
      .def_property_readonly("curvature_list", &Patch::CurvatureList,
                             "The JSON form of k: [kx, ky], or [k] for sphere and cylinder.")
      .def_property_readonly("boundary", &Patch::boundary)
      .def_property_readonly("pose", &Patch::pose, "X_WL, the local frame in the world.")
      .def("height", &Patch::Height, py::arg("u_L"),
           "zl(u) (m) at a local point u (m); NaN outside a sphere's or cylinder's domain.")
      .def("height_gradient", &Patch::HeightGradient, py::arg("u_L"))
      .def("surface_point_local", &Patch::SurfacePointLocal, py::arg("u_L"), "(u, zl(u)) in L.")
      .def("normal_local", &Patch::NormalLocal, py::arg("u_L"),
           "Unit normal at (u, zl(u)) in L, with positive z.")
      .def("surface_point_world", &Patch::SurfacePointWorld, py::arg("u_L"))
      .def("normal_world", &Patch::NormalWorld, py::arg("u_L"))
      .def_property_readonly("apex_W", &Patch::apex_W, "The apex in W (m).")
      .def_property_readonly("apex_normal_W", &Patch::apex_normal_W,
                             "The apex normal (local z) in W.")
      .def(
          "to_json", [](const Patch& p) { return ToPython(PatchToJson(p)); },
          "The patch JSON object (the six fields) as a dict.")
      .def_static(
          "from_json",
          [](const py::object& json, const std::string& path) {
            return PatchFromJson(ToJson(json, "json"), path);
          },
          py::arg("json"), py::arg("path") = "",
          "The patch of a JSON object (dict); extra fields ignored. Raises ValueError naming the "
          "field (after `path`), its value and the rule.")
      .def("__repr__", [](const Patch& p) { return "Patch(" + PatchToJson(p).dump() + ")"; });

  m.def("quarter_turn_boundary", &QuarterTurnBoundary, py::arg("boundary"),
        "The same region described in the local frame turned by +90 deg about z.");
  m.def("is_canonical", &IsCanonical, py::arg("patch"), "Whether |kx| <= |ky|.");
  m.def("canonicalize", &Canonicalize, py::arg("patch"),
        "An equivalent patch with |kx| <= |ky| (the patch itself when already canonical).");

  py::class_<ClosestPoint>(m, "ClosestPoint",
                           "The closest point of a patch's unbounded surface to a query point.")
      .def_readonly("p_L", &ClosestPoint::p_L, "Closest point on the surface, in L (m).")
      .def_readonly("distance_m", &ClosestPoint::distance_m)
      .def_readonly("signed_distance_m", &ClosestPoint::signed_distance_m,
                    "+distance on the normal's side (m).");
  m.def(
      "closest_point_on_surface",
      [](const Patch& patch, const Eigen::Vector3d& q_W) {
        return ClosestPointOnSurface(patch, q_W);
      },
      py::arg("patch"), py::arg("q_W"),
      "The closest point of the patch's unbounded surface (boundary ignored) to q_W (m).");
  m.def(
      "distance_to_surface",
      [](const Patch& patch, const Eigen::Vector3d& q_W) { return DistanceToSurface(patch, q_W); },
      py::arg("patch"), py::arg("q_W"), "Exact distance (m) from q_W to the unbounded surface.");
  m.def("signed_distance_to_surface", &SignedDistanceToSurface, py::arg("patch"), py::arg("q_W"),
        "Signed distance (m), positive on the normal's side.");
  // float32 points (a cloud's points) go to the library's single-precision overloads in place;
  // anything else is read as float64. noconvert: a list or another dtype is never narrowed to
  // float32.
  using ExactFloatArray = py::array_t<float, py::array::c_style>;
  m.def(
      "rms_distance",
      [](const Patch& patch, const ExactFloatArray& q_W) {
        const FloatArray array(q_W);  // the same array: already float32 and C-contiguous
        const auto points = PointsView(array, "q_W");
        py::gil_scoped_release release;
        return RmsDistance(patch, points);
      },
      py::arg("patch"), py::arg("q_W").noconvert());
  m.def(
      "rms_distance",
      [](const Patch& patch, const DoubleArray& q_W) {
        const auto points = PointsView(q_W, "q_W");
        py::gil_scoped_release release;
        return RmsDistance(patch, points);
      },
      py::arg("patch"), py::arg("q_W"),
      "RMS exact distance (m) from the (N, 3) points q_W (m) to the unbounded surface (the fit "
      "residual); float32 and float64 C-contiguous arrays are read in place. Raises ValueError "
      "when q_W is empty or a point is not finite.");
  m.def(
      "signed_distances",
      [](const Patch& patch, const ExactFloatArray& q_W) {
        const FloatArray array(q_W);  // the same array: already float32 and C-contiguous
        const auto points = PointsView(array, "q_W");
        py::array_t<double> out(static_cast<py::ssize_t>(points.size()));
        const std::span<double> distances(out.mutable_data(), points.size());
        {
          py::gil_scoped_release release;
          SignedDistances(patch, points, distances);
        }
        return out;
      },
      py::arg("patch"), py::arg("q_W").noconvert());
  m.def(
      "signed_distances",
      [](const Patch& patch, const DoubleArray& q_W) {
        const auto points = PointsView(q_W, "q_W");
        py::array_t<double> out(static_cast<py::ssize_t>(points.size()));
        const std::span<double> distances(out.mutable_data(), points.size());
        {
          py::gil_scoped_release release;
          SignedDistances(patch, points, distances);
        }
        return out;
      },
      py::arg("patch"), py::arg("q_W"),
      "The signed distance (m) of every (N, 3) point to the unbounded surface, as an (N,) "
      "array; float32 and float64 C-contiguous arrays are read in place. Raises ValueError when "
      "a point is not finite.");

  py::class_<RayHit>(m, "RayHit", "The nearest intersection of a ray with a patch.")
      .def_readonly("p_W", &RayHit::p_W, "Hit point in W (m).")
      .def_readonly("range_m", &RayHit::range_m, "Distance along the unit direction (m).")
      .def_readonly("n_W", &RayHit::n_W, "Unit surface normal at the hit in W (outward side).")
      .def_readonly("u_L", &RayHit::u_L, "The hit's (x, y) in L (m).");
  m.def("intersect_ray", &IntersectRay, py::arg("patch"), py::arg("origin_W"),
        py::arg("direction_W"),
        "The nearest hit (t >= 0) of the ray origin_W + t direction_W/|direction_W| with the "
        "patch inside its boundary, or None. Raises ValueError for a non-finite or zero input.");

  m.def(
      "sample_grid",
      [](const Patch& patch, double spacing_m) { return ToArray(SampleGrid(patch, spacing_m)); },
      py::arg("patch"), py::arg("spacing_m"),
      "(N, 3) world points (m) of the patch over the square grid u = (i s, j s) inside the "
      "boundary, by rows then columns.");
  m.def(
      "sample_uniform",
      [](const Patch& patch, int n, std::uint64_t seed) {
        std::mt19937_64 rng(seed);
        return ToArray(SampleUniform(patch, n, rng));
      },
      py::arg("patch"), py::arg("n"), py::arg("seed") = 0,
      "(n, 3) world points (m), uniform in u over the boundary, drawn with "
      "std::mt19937_64(seed) (the same points as the C++ SampleUniform with that engine).");
  m.def(
      "sample_boundary_uniform",
      [](const Boundary& boundary, int n, std::uint64_t seed) {
        std::mt19937_64 rng(seed);
        return ToArray(SampleBoundaryUniform(boundary, n, rng));
      },
      py::arg("boundary"), py::arg("n"), py::arg("seed") = 0,
      "(n, 2) local points (m) uniform over the boundary, drawn with std::mt19937_64(seed).");
  m.def(
      "make_mesh",
      [](const Patch& patch, int resolution) {
        TriangleMesh mesh = MakeMesh(patch, resolution);
        auto* triangles = new std::vector<std::array<int, 3>>(std::move(mesh.triangles));
        py::capsule free(triangles,
                         [](void* p) { delete static_cast<std::vector<std::array<int, 3>>*>(p); });
        py::array_t<int> faces({static_cast<py::ssize_t>(triangles->size()), py::ssize_t{3}},
                               {sizeof(std::array<int, 3>), sizeof(int)}, triangles->data()->data(),
                               free);
        return py::make_tuple(ToArray(std::move(mesh.vertices_W)), faces);
      },
      py::arg("patch"), py::arg("resolution") = 8,
      "A triangle mesh of the bounded patch: (vertices_W (V, 3) m, triangles (T, 3) int32 "
      "indices, counter-clockwise seen from the local +z side). 1 + 8 R^2 vertices. Raises "
      "ValueError unless 1 <= resolution <= 1024.");
  m.def(
      "sample_patch_cloud",
      [](const std::vector<Patch>& patches, int points_per_patch, double noise_sigma_m,
         std::uint64_t seed) {
        std::mt19937_64 rng(seed);
        return SamplePatchCloud(patches, points_per_patch, noise_sigma_m, rng);
      },
      py::arg("patches"), py::arg("points_per_patch"), py::arg("noise_sigma_m") = 0.0,
      py::arg("seed") = 0,
      "A synthetic unorganized PointCloud: points_per_patch points on each patch, uniform in u, "
      "moved along the normal by Gaussian noise of noise_sigma_m (m); std::mt19937_64(seed).");
}

}  // namespace foothold::python
