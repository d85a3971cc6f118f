#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "foothold/cloud/point_cloud.h"
#include "foothold/common/error.h"
#include "foothold/contact/contact_analysis.h"
#include "foothold/contact/contact_json.h"
#include "foothold/contact/contact_set.h"
#include "foothold/contact/foot.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/contact/footprint_check.h"
#include "foothold/contact/positive_residual.h"
#include "foothold/contact/rectangular_foot.h"
#include "foothold/contact/spherical_foot.h"
#include "foothold/contact/support_polygon.h"
#include "foothold/contact/yaw_intervals.h"

namespace foothold::python {
namespace {

template <typename Vector>
py::array_t<double> Copy(const std::vector<Vector>& points) {
  return ToArray(std::vector<Vector>(points));
}

// Cloud points for the positive residual: a PointCloud's own points, or an (N, 3) array
// (float32 read in place; other dtypes converted into `storage`).
std::span<const Eigen::Vector3f> CloudPoints(const py::object& cloud, FloatArray* storage) {
  if (py::isinstance<PointCloud>(cloud)) return cloud.cast<const PointCloud&>().points;
  *storage = cloud.cast<FloatArray>();
  return PointsView(*storage, "cloud");
}

void BindResults(py::module_& m) {
  py::class_<YawInterval>(m, "YawInterval", "A closed interval [lo, hi] of yaws (rad).")
      .def(py::init([](double lo, double hi) {
             return YawInterval{lo, hi};
           }),
           py::arg("lo"), py::arg("hi"))
      .def_readonly("lo", &YawInterval::lo)
      .def_readonly("hi", &YawInterval::hi)
      .def(py::self == py::self)
      .def("__repr__", [](const YawInterval& y) {
        return "YawInterval(" + py::repr(py::float_(y.lo)).cast<std::string>() + ", " +
               py::repr(py::float_(y.hi)).cast<std::string>() + ")";
      });
  py::enum_<ContactType>(m, "ContactType", "The dimension of a contact set.")
      .value("points", ContactType::kPoints)
      .value("line", ContactType::kLine)
      .value("surface", ContactType::kSurface);
  py::class_<ContactSet>(m, "ContactSet",
                         "Where a foot touches a patch, in the patch frame L (m): the lift and "
                         "the contact set's skeleton.")
      .def_readonly("delta_m", &ContactSet::delta_m,
                    "Lift of the foot's reference point along the patch's local z (m).")
      .def_readonly("type", &ContactSet::type)
      .def_property_readonly(
          "points_L", [](const ContactSet& s) { return Copy(s.points_L); },
          "(N, 3) isolated contact points in L (m).")
      .def_property_readonly(
          "lines_L",
          [](const ContactSet& s) {
            py::list lines;
            for (const ContactLine& line : s.lines_L) lines.append(Copy(line.points_L));
            return lines;
          },
          "Contact curves: a list of (M, 3) polylines in L (m); a segment has 2 points.")
      .def_property_readonly(
          "surface_L", [](const ContactSet& s) { return Copy(s.surface_L); },
          "Outline of a surface contact in L (m), counter-clockwise; (0, 3) otherwise.")
      .def(
          "all_points", [](const ContactSet& s) { return ToArray(s.AllPoints()); },
          "Every reported point (m, L) as ContactSet::AllPoints orders them.");
  py::class_<SupportPolygon>(m, "SupportPolygon",
                             "The convex hull of the contact points in the sole frame S.")
      .def_property_readonly(
          "vertices_S", [](const SupportPolygon& s) { return Copy(s.vertices_S); },
          "(N, 2) hull vertices (m), counter-clockwise.")
      .def_readonly("area_m2", &SupportPolygon::area_m2)
      .def_readonly("width_m", &SupportPolygon::width_m, "The hull's minimum width (m).")
      .def_readonly("non_collinear", &SupportPolygon::non_collinear)
      .def_readonly("margin_m", &SupportPolygon::margin_m,
                    "Signed distance (m) from the sole centre to the hull's boundary, positive "
                    "inside.")
      .def_readonly("centre_inside", &SupportPolygon::centre_inside);
  py::class_<PositiveResidual>(m, "PositiveResidual",
                               "How far cloud points rise above the placed sole (paper Sec. V-B).")
      .def_readonly("points_in_footprint", &PositiveResidual::points_in_footprint)
      .def_readonly("points_above", &PositiveResidual::points_above)
      .def_readonly("rms_m", &PositiveResidual::rms_m,
                    "RMS height (m) of the points above the sole; 0 when none.")
      .def_readonly("max_height_m", &PositiveResidual::max_height_m,
                    "Largest height (m) of a point in the footprint; NaN when none.")
      .def_readonly("threshold_m", &PositiveResidual::threshold_m)
      .def_readonly("risky", &PositiveResidual::risky, "rms_m > threshold_m.");
  py::class_<Contact>(m, "Contact", "One placed foot.")
      .def_readonly("yaw_rad", &Contact::yaw_rad, "In [0, 2 pi).")
      .def_readonly("offset_L", &Contact::offset_L, "Sole centre in the patch's xy plane (m).")
      .def_readonly("set", &Contact::set, "Lift, type and points in L.")
      .def_property_readonly(
          "points_W", [](const Contact& c) { return Copy(c.points_W); },
          "set.all_points() in the world (m).")
      .def_readonly("X_WS", &Contact::X_WS,
                    "The sole frame in the world: R_WS = R_WL Rz(yaw), t_WS = t_WL + R_WL (ox, "
                    "oy, delta).")
      .def_readonly("support", &Contact::support)
      .def_readonly("stable", &Contact::stable, "The foot type's stability rule on `support`.")
      .def_readonly("residual", &Contact::residual,
                    "The positive residual; None when no cloud was given.");
  py::class_<FootprintCheck>(m, "FootprintCheck",
                             "The sole's footprint against the cloud, in cells of about "
                             "PipelineOptions.footprint_cell_m.")
      .def_readonly("cells", &FootprintCheck::cells, "Footprint cells.")
      .def_readonly("unseen", &FootprintCheck::unseen,
                    "Cells without a cloud point within reach of the sole.")
      .def_readonly("supported", &FootprintCheck::supported,
                    "Cells with a point within the support distance of the sole.")
      .def_readonly("centre_supported", &FootprintCheck::centre_supported,
                    "Whether the sole centre is inside the supported cells' hull.")
      .def_readonly("points_high", &FootprintCheck::points_high,
                    "Points over the footprint higher than the bump height above the sole.")
      .def_readonly("points_shadowing", &FootprintCheck::points_shadowing,
                    "Points beside the footprint, above the bump height, whose shadow from the "
                    "sensor falls on it (ground the sensor could not see).");

  py::class_<ContactAnalysis>(m, "ContactAnalysis", "The contact analysis of a foot on a patch.")
      .def_readonly("contained", &ContactAnalysis::contained,
                    "Whether the footprint fits inside the boundary at some yaw.")
      .def_readonly("yaw_intervals", &ContactAnalysis::yaw_intervals,
                    "The valid yaws (rad) at the query's offset.")
      .def_readonly("contact", &ContactAnalysis::contact,
                    "The contact at the requested yaw, or at the valid yaw nearest the heading; "
                    "None when there is none.")
      .def_readonly("reason", &ContactAnalysis::reason,
                    "Why there is no contact; empty when there is one.")
      .def(
          "to_json", [](const ContactAnalysis& a) { return ToPython(ContactToJson(a)); },
          "The JSON form (what `foothold contact` prints per patch) as a dict.");
}

void BindFeet(py::module_& m) {
  py::class_<Foot>(m, "Foot",
                   "A robot foot. Sole frame S: origin at the sole's reference point (centre of "
                   "a flat sole, lowest point of a ball), z up, x forward.")
      .def_property_readonly("kind", &Foot::Kind, "'rect' or 'sphere'.")
      .def("description", &Foot::Description, "The text form parse_foot reads back.")
      .def("contained", &Foot::Contained, py::arg("boundary"), py::arg("yaw_rad"),
           py::arg("offset_L"),
           "Whether the footprint at yaw_rad and offset_L (m) lies inside the boundary.")
      .def("yaw_intervals", &Foot::YawIntervals, py::arg("boundary"), py::arg("offset_L"),
           "Every yaw (rad) at which the footprint at offset_L is inside the boundary.")
      .def("localize", &Foot::Localize, py::arg("patch"), py::arg("yaw_rad"), py::arg("offset_L"),
           py::arg("tolerance_m") = kDefaultContactTolerance_m,
           "Lowers the foot onto the patch until it touches (containment not checked).")
      .def("in_footprint", &Foot::InFootprint, py::arg("p_S"))
      .def("sole_height", &Foot::SoleHeight, py::arg("p_S"))
      .def(
          "footprint_outline",
          [](const Foot& f, int samples) { return ToArray(f.FootprintOutline(samples)); },
          py::arg("samples") = 64, "(N, 2) footprint outline in S (m), counter-clockwise.")
      .def("is_stable", &Foot::IsStable, py::arg("support"))
      .def("__repr__", [](const Foot& f) { return "Foot('" + f.Description() + "')"; });
  py::class_<RectangularFoot, Foot>(m, "RectangularFoot",
                                    "A flat rectangular sole, footprint [-L/2, L/2] x [-W/2, W/2].")
      .def(py::init<double, double>(), py::arg("length_m"), py::arg("width_m"))
      .def_property_readonly("length_m", &RectangularFoot::length_m)
      .def_property_readonly("width_m", &RectangularFoot::width_m)
      .def(
          "corners_S", [](const RectangularFoot& f) { return ToArray(f.Corners_S()); },
          "(4, 2) corners in S, counter-clockwise from (+L/2, +W/2).");
  py::class_<SphericalFoot, Foot>(m, "SphericalFoot", "A ball of radius R.")
      .def(py::init<double>(), py::arg("radius_m"))
      .def_property_readonly("radius_m", &SphericalFoot::radius_m);
  m.def("parse_foot", &ParseFoot, py::arg("text"),
        "A foot from its text form: 'rect:LxW' or 'sphere:R' (m). Raises ValueError naming the "
        "text and the rule.");
  m.def("foot_forms", &FootForms, "The known text forms, e.g. 'rect:LxW'.");
}

void BindAnalysis(py::module_& m) {
  m.def(
      "contact_document_to_json",
      [](const Foot& foot, const std::vector<ContactAnalysis>& analyses) {
        return ToPython(ContactDocumentToJson(foot, analyses));
      },
      py::arg("foot"), py::arg("analyses"),
      "The document `foothold contact` prints, as a dict: {'foot', 'contacts': [each analysis's "
      "to_json() with 'patch': its index]}.");
  m.def(
      "analyze_contact",
      [](const Patch& patch, const Foot& foot, std::optional<double> yaw_rad,
         std::optional<Eigen::Vector3d> heading_W, const Eigen::Vector2d& offset_L,
         const py::object& cloud, double contact_tolerance_m, double residual_threshold_m) {
        ContactQuery query;
        query.yaw_rad = yaw_rad;
        query.heading_W = heading_W;
        query.offset_L = offset_L;
        query.contact_tolerance_m = contact_tolerance_m;
        query.residual_threshold_m = residual_threshold_m;
        FloatArray storage;
        if (!cloud.is_none()) query.cloud_W = CloudPoints(cloud, &storage);
        py::gil_scoped_release release;
        return AnalyzeContact(patch, foot, query);
      },
      py::arg("patch"), py::arg("foot"), py::arg("yaw_rad") = py::none(),
      py::arg("heading_W") = py::none(), py::arg("offset_L") = Eigen::Vector2d::Zero().eval(),
      py::arg("cloud") = py::none(), py::arg("contact_tolerance_m") = kDefaultContactTolerance_m,
      py::arg("residual_threshold_m") = kDefaultPositiveResidualThreshold_m,
      "The contact analysis of `foot` on `patch` (paper Sec. IV): containment, valid yaws, the "
      "contact at yaw_rad (rad, about the patch's z from its x axis) or, when None, at the valid "
      "yaw nearest heading_W (a world direction; None: the patch's x axis), its pose, stability "
      "and, given `cloud` (a PointCloud or an (N, 3) array in the patch's world frame, m; "
      "float32 read in place), the positive residual. Raises ValueError for a non-finite yaw, "
      "offset or heading, a zero heading, or a tolerance out of range.");
  m.def("contact_pose", &ContactPose, py::arg("patch"), py::arg("yaw_rad"), py::arg("offset_L"),
        py::arg("delta_m"),
        "The sole frame in the world: R_WS = R_WL Rz(yaw), t_WS = t_WL + R_WL (ox, oy, delta).");
  m.def("heading_yaw", &HeadingYaw, py::arg("patch"), py::arg("heading_W"),
        "The yaw (rad, [0, 2 pi)) of heading_W projected into the patch's xy plane.");
  m.def("nearest_valid_yaw", &NearestValidYaw, py::arg("intervals"), py::arg("yaw_rad"),
        "The yaw in `intervals` nearest yaw_rad on the circle.");
  m.def(
      "compute_positive_residual",
      [](const Foot& foot, const Pose& X_WS, const py::object& cloud, double threshold_m) {
        FloatArray storage;
        const std::span<const Eigen::Vector3f> points = CloudPoints(cloud, &storage);
        py::gil_scoped_release release;
        return ComputePositiveResidual(foot, X_WS, points, threshold_m);
      },
      py::arg("foot"), py::arg("X_WS"), py::arg("cloud"),
      py::arg("threshold_m") = kDefaultPositiveResidualThreshold_m,
      "The positive residual of the foot placed at X_WS against `cloud` (PointCloud or (N, 3) "
      "array, world, m); non-finite points are skipped.");
  m.def(
      "compute_support_polygon",
      [](const DoubleArray& points_S) {
        RequireValue(points_S.ndim() == 2 && points_S.shape(1) == 2, "points_S.ndim",
                     points_S.ndim(), "must be an (N, 2) array");
        const std::span<const Eigen::Vector2d> points(
            reinterpret_cast<const Eigen::Vector2d*>(points_S.data()),
            static_cast<std::size_t>(points_S.shape(0)));
        return ComputeSupportPolygon(points);
      },
      py::arg("points_S"), "The support polygon of (N, 2) points in the sole frame (m).");
  m.def("rectangle_contained", &RectangleContained, py::arg("boundary"), py::arg("hx"),
        py::arg("hy"), py::arg("yaw"), py::arg("offset"), py::arg("tolerance") = 0.0,
        "Whether the rectangle footprint (half sizes hx, hy, m) at yaw and offset is inside.");
  m.def("rectangle_yaw_intervals", &RectangleYawIntervals, py::arg("boundary"), py::arg("hx"),
        py::arg("hy"), py::arg("offset"),
        "Every yaw (rad) at which the rectangle footprint is inside the boundary, exactly.");
  m.def("disk_contained", &DiskContained, py::arg("boundary"), py::arg("radius"), py::arg("offset"),
        "Whether the disk of `radius` (m) about `offset` lies inside.");
  m.def(
      "yaw_in_intervals",
      [](const std::vector<YawInterval>& intervals, double yaw, double tolerance) {
        return YawInIntervals(intervals, yaw, tolerance);
      },
      py::arg("intervals"), py::arg("yaw"), py::arg("tolerance") = 0.0,
      "Whether yaw (rad, modulo 2 pi) is within tolerance of one of the intervals.");
}

}  // namespace

void BindContact(py::module_& m) {
  BindResults(m);
  BindFeet(m);
  BindAnalysis(m);
}

}  // namespace foothold::python
