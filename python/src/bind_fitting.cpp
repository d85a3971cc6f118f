#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "foothold/fitting/coverage.h"
#include "foothold/fitting/fit_options.h"
#include "foothold/fitting/fit_summary.h"
#include "foothold/fitting/levenberg_marquardt.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/fitting/normals.h"
#include "foothold/fitting/patch_fit.h"
#include "foothold/fitting/robust_loss.h"
#include "foothold/fitting/seeds.h"
#include "foothold/fitting/surface_fit.h"

namespace foothold::python {
namespace {

using IndexArray = py::array_t<std::size_t, py::array::c_style | py::array::forcecast>;

std::span<const std::size_t> IndicesView(const IndexArray& indices) {
  return {indices.data(), static_cast<std::size_t>(indices.size())};
}

void BindEnums(py::module_& m) {
  py::enum_<SurfaceChoice>(m, "SurfaceChoice", "Which surface a fit may return.")
      .value("auto", SurfaceChoice::kAuto,
             "The paraboloid family, a sphere and a cylinder (a sphere or cylinder only when it "
             "fits clearly better: FitOptions.non_paraboloid_factor).")
      .value("plane", SurfaceChoice::kPlane, "A plane only.")
      .value("paraboloid", SurfaceChoice::kParaboloid,
             "The general paraboloid, classified into a plane or a cylindric, circular, elliptic "
             "or hyperbolic paraboloid.")
      .value("sphere", SurfaceChoice::kSphere, "An upright hemisphere only.")
      .value("cylinder", SurfaceChoice::kCylinder, "A circular half-cylinder only.");
  py::enum_<RobustLoss>(m, "RobustLoss", "The loss on the fit residuals (Ceres' convention).")
      .value("none", RobustLoss::kNone)
      .value("huber", RobustLoss::kHuber)
      .value("cauchy", RobustLoss::kCauchy);
  py::enum_<FitStatus>(m, "FitStatus", "How a surface fit ended.")
      .value("converged", FitStatus::kConverged)
      .value("max_iterations", FitStatus::kMaxIterations)
      .value("too_few_points", FitStatus::kTooFewPoints)
      .value("coincident_points", FitStatus::kCoincidentPoints)
      .value("collinear_points", FitStatus::kCollinearPoints)
      .value("non_finite_points", FitStatus::kNonFinitePoints)
      .value("numerical_failure", FitStatus::kNumericalFailure);
  py::enum_<LmTermination>(m, "LmTermination", "Why a Levenberg-Marquardt solve stopped.")
      .value("gradient_tolerance", LmTermination::kGradientTolerance)
      .value("zero_cost", LmTermination::kZeroCost)
      .value("parameter_tolerance", LmTermination::kParameterTolerance)
      .value("function_tolerance", LmTermination::kFunctionTolerance)
      .value("max_iterations", LmTermination::kMaxIterations)
      .value("numerical_failure", LmTermination::kNumericalFailure);
  py::enum_<PatchRejection>(m, "PatchRejection", "Why a patch was not accepted.")
      .value("none", PatchRejection::kNone, "Accepted.")
      .value("surface_fit", PatchRejection::kSurfaceFit, "fit_surface gave no surface.")
      .value("boundary_fit", PatchRejection::kBoundaryFit, "No boundary could be fitted.")
      .value("too_few_points", PatchRejection::kTooFewPoints, "Fewer than min_points.")
      .value("curvature_bounds", PatchRejection::kCurvatureBounds,
             "A curvature outside [min_curvature, max_curvature].")
      .value("curvature_extent", PatchRejection::kCurvatureExtent,
             "max |k| r above max_curvature_extent.")
      .value("residual", PatchRejection::kResidual, "RMS distance above max_residual_m.")
      .value("coverage", PatchRejection::kCoverage, "Coverage below min_coverage.");
  py::enum_<NeighborhoodSearch>(m, "NeighborhoodSearch")
      .value("auto", NeighborhoodSearch::kAuto,
             "The image window on an organized pinhole image, else the k-d tree.")
      .value("kd_tree", NeighborhoodSearch::kKdTree)
      .value("image_window", NeighborhoodSearch::kImageWindow);
}

void BindOptions(py::module_& m) {
  py::class_<CoverageOptions>(m, "CoverageOptions",
                              "The grid-cell coverage test (Kanoulas and Vona, ICRA 2013).")
      .def(py::init<>())
      .def_readwrite("cell_size_m", &CoverageOptions::cell_size_m,
                     "Cell side w (m); 0: sqrt(boundary bounding-box area / target_cells).")
      .def_readwrite("target_cells", &CoverageOptions::target_cells,
                     "Cells over the boundary's bounding box when cell_size_m is 0 (50).")
      .def_readwrite("inside_threshold", &CoverageOptions::inside_threshold, "t_i / n_e (0.5).")
      .def_readwrite("outside_threshold", &CoverageOptions::outside_threshold, "t_o / n_e (0.5).")
      .def_readwrite("ball_center_W", &CoverageOptions::ball_center_W,
                     "The centre (m, world) of the ball the points were gathered in: with a "
                     "finite ball_radius_m an empty cell beyond the ball's reach is not a hole, "
                     "and a cell at the ball's edge expects points only over its part within "
                     "reach (C++ coverage.h, rules 7 and 8; fit_at_seeds sets both to each "
                     "seed's).")
      .def_readwrite("ball_radius_m", &CoverageOptions::ball_radius_m,
                     "The ball's radius (m), >= 0; inf (the default): no ball.");

  py::class_<FitOptions>(m, "FitOptions",
                         "Options of fit_surface and fit_patch (C++ FitOptions: every tolerance "
                         "is documented there by the inequality it tests). Defaults as in C++.")
      .def(py::init<>())
      .def_readwrite("surface", &FitOptions::surface, "Which surfaces to consider.")
      .def_readwrite("curvature_tolerance", &FitOptions::curvature_tolerance,
                     "ktol (1/m), >= 0: a curvature |c| <= max(ktol, z sigma_c) is zero.")
      .def_readwrite("curvature_significance", &FitOptions::curvature_significance, "z, >= 0 (3).")
      .def_readwrite("constrain_apex", &FitOptions::constrain_apex,
                     "Apex on the line through the centroid along the plane normal (True).")
      .def_readwrite("non_paraboloid_factor", &FitOptions::non_paraboloid_factor,
                     "auto takes a sphere or cylinder only when s_other <= factor s_paraboloid; "
                     "in (0, 1] (0.9).")
      .def_readwrite("viewpoint_W", &FitOptions::viewpoint_W,
                     "The sensor position (m, world): the patch normal points to its side.")
      .def_readwrite("robust_loss", &FitOptions::robust_loss)
      .def_readwrite("robust_scale_m", &FitOptions::robust_scale_m,
                     "Loss scale b (m), >= 0; 0: automatic from the plain fit's residuals.")
      .def_readwrite("max_points", &FitOptions::max_points,
                     "At most this many points (0: all), subsampled deterministically.")
      .def_readwrite("drop_non_finite", &FitOptions::drop_non_finite,
                     "Drop points with a NaN or infinite coordinate (True), or fail with "
                     "FitStatus.non_finite_points.")
      .def_readwrite("coincident_tolerance_m", &FitOptions::coincident_tolerance_m)
      .def_readwrite("collinear_tolerance", &FitOptions::collinear_tolerance)
      .def_readwrite("max_iterations", &FitOptions::max_iterations)
      .def_readwrite("function_tolerance", &FitOptions::function_tolerance)
      .def_readwrite("parameter_tolerance", &FitOptions::parameter_tolerance)
      .def_readwrite("gradient_tolerance", &FitOptions::gradient_tolerance)
      .def_readwrite("plane_boundary", &FitOptions::plane_boundary,
                     "The boundary of a plane patch (circle).")
      .def_readwrite("boundary_coverage_probability", &FitOptions::boundary_coverage_probability,
                     "In (0, 1] (0.95).")
      .def_readwrite("min_points", &FitOptions::min_points, "Validation 1: n >= min_points (10).")
      .def_readwrite("min_curvature", &FitOptions::min_curvature,
                     "Validation 2: min_curvature <= kx, ky (1/m; -inf: off).")
      .def_readwrite("max_curvature", &FitOptions::max_curvature,
                     "Validation 2: kx, ky <= max_curvature (1/m; inf: off).")
      .def_readwrite("max_curvature_extent", &FitOptions::max_curvature_extent,
                     "Validation 3: max(|kx|, |ky|) r <= this, r the circumscribed radius (1.5).")
      .def_readwrite("max_residual_m", &FitOptions::max_residual_m,
                     "Validation 4: RMS exact point-to-surface distance <= this (m) (0.01).")
      .def_readwrite("min_coverage", &FitOptions::min_coverage,
                     "Validation 5: coverage >= this, in [0, 1] (0.75).")
      .def_readwrite("coverage", &FitOptions::coverage)
      .def("validate", &FitOptions::Validate,
           "Raises ValueError naming the option, its value and the rule it breaks.");
}

void BindResults(py::module_& m) {
  py::class_<LmSummary>(m, "LmSummary", "A Levenberg-Marquardt solve's summary.")
      .def_readonly("termination", &LmSummary::termination)
      .def_readonly("iterations", &LmSummary::iterations)
      .def_readonly("accepted_steps", &LmSummary::accepted_steps)
      .def_readonly("initial_cost", &LmSummary::initial_cost)
      .def_readonly("final_cost", &LmSummary::final_cost);

  py::class_<SurfaceFit>(m, "SurfaceFit",
                         "A surface (shape and pose, no boundary) fitted to points.")
      .def_readonly("status", &SurfaceFit::status)
      .def_property_readonly("has_surface", &SurfaceFit::HasSurface,
                             "Whether surface, k and X_WL hold a fitted surface.")
      .def_readonly("surface", &SurfaceFit::surface)
      .def_readonly("k", &SurfaceFit::k,
                    "Principal curvatures (1/m): (k, k) for a sphere, (0, k) for a cylinder.")
      .def_readonly("X_WL", &SurfaceFit::X_WL, "The local frame: apex and normal in the world.")
      .def_readonly("covariance", &SurfaceFit::covariance,
                    "8x8 covariance of (dkx, dky, dtheta_x, dtheta_y, dtheta_z, dc_x, dc_y, "
                    "dc_z), a local perturbation of the surface (1/m, rad, m); zero when "
                    "has_covariance is False.")
      .def_readonly("has_covariance", &SurfaceFit::has_covariance)
      .def_readonly("iterations", &SurfaceFit::iterations,
                    "Levenberg-Marquardt steps over all solves.")
      .def_readonly("last_solve", &SurfaceFit::last_solve)
      .def_readonly("final_cost", &SurfaceFit::final_cost, "(1/2) sum rho(f_i^2) (m^2).")
      .def_readonly("rms_distance_m", &SurfaceFit::rms_distance_m,
                    "RMS first-order point-to-surface distance (m).")
      .def_readonly("paraboloid_error_m", &SurfaceFit::paraboloid_error_m)
      .def_readonly("sphere_error_m", &SurfaceFit::sphere_error_m)
      .def_readonly("cylinder_error_m", &SurfaceFit::cylinder_error_m)
      .def_readonly("robust_scale_m", &SurfaceFit::robust_scale_m)
      .def_readonly("num_points", &SurfaceFit::num_points,
                    "Points used (after cleaning and subsampling).")
      .def_readonly("num_dropped", &SurfaceFit::num_dropped, "Non-finite points dropped.");

  py::class_<PatchFit>(m, "PatchFit", "A fitted and validated patch.")
      .def_readonly("surface", &PatchFit::surface, "The surface fit (always run).")
      .def_readonly("patch", &PatchFit::patch,
                    "The patch once the boundary is fitted (also when a later test rejects it); "
                    "None for rejection surface_fit and boundary_fit.")
      .def_readonly("rejection", &PatchFit::rejection)
      .def_property_readonly("accepted", &PatchFit::accepted)
      .def_readonly("rejected_value", &PatchFit::rejected_value,
                    "The failing test's value (NaN when accepted).")
      .def_readonly("rejected_threshold", &PatchFit::rejected_threshold)
      .def_readonly("message", &PatchFit::message,
                    "Why it was rejected, e.g. 'coverage 0.62 < min_coverage 0.75'.")
      .def_readonly("rms_distance_m", &PatchFit::rms_distance_m,
                    "Exact RMS point-to-surface distance (m); NaN when not reached.")
      .def_readonly("coverage", &PatchFit::coverage, "In [0, 1]; NaN when not reached.")
      .def_readonly("curvature_extent", &PatchFit::curvature_extent,
                    "max |k| r; NaN when not reached.");

  py::class_<FitSummary>(m, "FitSummary",
                         "What a fit at a seed records besides its patch (the fit JSON's fields).")
      .def_readonly("seed_W", &FitSummary::seed_W, "The neighborhood's centre (m, W).")
      .def_readonly("num_points", &FitSummary::num_points,
                    "Valid cloud points in the neighborhood.")
      .def_readonly("rejection", &FitSummary::rejection)
      .def_property_readonly("accepted", &FitSummary::accepted)
      .def_readonly("rejected_value", &FitSummary::rejected_value)
      .def_readonly("rejected_threshold", &FitSummary::rejected_threshold)
      .def_readonly("message", &FitSummary::message)
      .def_readonly("rms_distance_m", &FitSummary::rms_distance_m)
      .def_readonly("coverage", &FitSummary::coverage)
      .def_readonly("curvature_extent", &FitSummary::curvature_extent)
      .def_readonly("status", &FitSummary::status, "The surface fit's status.")
      .def_readonly("iterations", &FitSummary::iterations)
      .def_readonly("covariance", &FitSummary::covariance,
                    "The 8 x 8 covariance of the surface fit; None when it has none.");

  py::class_<CoverageResult>(m, "CoverageResult", "The counts behind a coverage value.")
      .def_readonly("coverage", &CoverageResult::coverage)
      .def_readonly("cells", &CoverageResult::cells)
      .def_readonly("good_cells", &CoverageResult::good_cells)
      .def_readonly("empty_outside_cells", &CoverageResult::empty_outside_cells)
      .def_readonly("unreachable_cells", &CoverageResult::unreachable_cells)
      .def_readonly("cell_size_m", &CoverageResult::cell_size_m)
      .def_readonly("expected_per_cell", &CoverageResult::expected_per_cell);
}

void BindFits(py::module_& m) {
  m.def(
      "fit_surface",
      [](const DoubleArray& points_W, const FitOptions& options) {
        const auto points = PointsView(points_W, "points_W");
        py::gil_scoped_release release;
        return FitSurface(points, options);
      },
      py::arg("points_W"), py::arg("options") = FitOptions{},
      "Fits a surface (type, curvatures, pose, covariance) to the points (m, world frame): an "
      "(N, 3) or (H, W, 3) array, read in place when it is C-contiguous float64 (converted "
      "otherwise). Rows with a NaN are dropped (FitOptions.drop_non_finite). Degenerate input "
      "is a status, never an exception. Raises ValueError for invalid options.");
  m.def(
      "fit_patch",
      [](const DoubleArray& points_W, const FitOptions& options) {
        const auto points = PointsView(points_W, "points_W");
        py::gil_scoped_release release;
        return FitPatch(points, options);
      },
      py::arg("points_W"), py::arg("options") = FitOptions{},
      "Fits and validates a patch (surface, boundary, then the tests points, curvature bounds, "
      "curvature extent, residual, coverage) for the points (m, world frame): an (N, 3) or "
      "(H, W, 3) array, read in place when it is C-contiguous float64 (converted otherwise). "
      "Rows with a NaN are dropped (FitOptions.drop_non_finite). A failed fit or test is a "
      "result, never an exception. Raises ValueError for invalid options.");
  m.def(
      "compute_coverage",
      [](const Patch& patch, const DoubleArray& points_W, const CoverageOptions& options) {
        const auto points = PointsView(points_W, "points_W");
        py::gil_scoped_release release;
        return ComputeCoverage(patch, points, options);
      },
      py::arg("patch"), py::arg("points_W"), py::arg("options") = CoverageOptions{},
      "The coverage of the patch's boundary by the (N, 3) points (m, world). Raises ValueError "
      "for no points, a non-finite point or an option out of range.");
}

void BindNeighborhoods(py::module_& m) {
  py::class_<NeighborhoodIndex>(m, "NeighborhoodIndex",
                                "A radius-search index over one cloud (k-d tree, or a provably "
                                "complete image window on organized pinhole clouds). It copies "
                                "what it needs: the cloud may change afterwards.")
      .def(py::init([](const PointCloud& cloud, NeighborhoodSearch method) {
             py::gil_scoped_release release;
             return NeighborhoodIndex(cloud, method);
           }),
           py::arg("cloud"), py::arg("method") = NeighborhoodSearch::kAuto,
           "Raises ValueError for image_window on a cloud that is not an organized pinhole "
           "image.")
      .def(
          "radius",
          [](const NeighborhoodIndex& index, const Eigen::Vector3d& center_W, double radius_m) {
            std::vector<std::size_t> indices;
            {
              py::gil_scoped_release release;
              indices = index.Radius(center_W, radius_m);
            }
            return ToArray(std::move(indices));
          },
          py::arg("center_W"), py::arg("radius_m"),
          "Indices (increasing, uint64 array) of the valid points within radius_m (m) of "
          "center_W (m, cloud frame). Raises ValueError unless center_W is finite and 0 <= "
          "radius_m < inf.")
      .def_property_readonly("method", &NeighborhoodIndex::method,
                             "kd_tree or image_window (never auto).")
      .def_property_readonly("valid_count", &NeighborhoodIndex::valid_count)
      .def_property_readonly("cloud_size", &NeighborhoodIndex::cloud_size);

  m.def("neighborhood_radius_for_foot", &NeighborhoodRadiusForFoot, py::arg("foot_length_m"),
        py::arg("foot_width_m"),
        "r = 1.1 sqrt(L^2 + W^2) / 2 (m): a sole of L x W fits in a flat disk of radius r at "
        "every yaw, with a 10% margin.");
  py::class_<SnappedPoint>(m, "SnappedPoint", "A user point snapped to the cloud.")
      .def_readonly("index", &SnappedPoint::index, "A nearest valid cloud point.")
      .def_readonly("distance_m", &SnappedPoint::distance_m);
  m.def(
      "snap_to_cloud",
      [](const PointCloud& cloud, const DoubleArray& points) {
        return SnapToCloud(cloud, PointsView(points, "points"));
      },
      py::arg("cloud"), py::arg("points"),
      "Each of the (N, 3) points (m, cloud frame) snapped to a nearest valid cloud point.");
  m.def(
      "spread_seeds",
      [](const PointCloud& cloud, std::size_t count, std::uint64_t random_seed) {
        std::vector<std::size_t> seeds;
        {
          py::gil_scoped_release release;
          seeds = SpreadSeeds(cloud, count, random_seed);
        }
        return ToArray(std::move(seeds));
      },
      py::arg("cloud"), py::arg("count"), py::arg("random_seed") = 0,
      "`count` seed indices spread evenly over the valid points by farthest-point sampling "
      "(deterministic; the first from std::mt19937_64(random_seed)), in selection order.");

  py::class_<SalientSeedOptions>(m, "SalientSeedOptions",
                                 "Saliency (Kanoulas and Vona, ICRA 2014): difference of normals "
                                 "(DoN) and of the normal and gravity (DoNG).")
      .def(py::init<>())
      .def_readwrite("normal_radius_m", &SalientSeedOptions::normal_radius_m)
      .def_readwrite("min_normal_agreement", &SalientSeedOptions::min_normal_agreement)
      .def_readwrite("min_gravity_alignment", &SalientSeedOptions::min_gravity_alignment)
      .def_readwrite("gravity", &SalientSeedOptions::gravity)
      .def_readwrite("max_seeds", &SalientSeedOptions::max_seeds)
      .def_readwrite("max_candidates", &SalientSeedOptions::max_candidates)
      .def_readwrite("min_neighbors", &SalientSeedOptions::min_neighbors)
      .def_readwrite("min_separation_m", &SalientSeedOptions::min_separation_m)
      .def_readwrite("random_seed", &SalientSeedOptions::random_seed);
  py::class_<Saliency>(m, "Saliency", "The saliency of one point.")
      .def_readonly("normal", &Saliency::normal)
      .def_readonly("half_normal", &Saliency::half_normal)
      .def_readonly("normal_agreement", &Saliency::normal_agreement)
      .def_readonly("gravity_alignment", &Saliency::gravity_alignment)
      .def_readonly("neighbors", &Saliency::neighbors)
      .def_readonly("salient", &Saliency::salient);
  m.def("evaluate_saliency", &EvaluateSaliency, py::arg("cloud"), py::arg("neighborhoods"),
        py::arg("index"), py::arg("options") = SalientSeedOptions{},
        "The saliency of the valid cloud point `index`.");
  m.def(
      "salient_seeds",
      [](const PointCloud& cloud, const NeighborhoodIndex& neighborhoods,
         const SalientSeedOptions& options) {
        std::vector<std::size_t> seeds;
        {
          py::gil_scoped_release release;
          seeds = SalientSeeds(cloud, neighborhoods, options);
        }
        return ToArray(std::move(seeds));
      },
      py::arg("cloud"), py::arg("neighborhoods"), py::arg("options") = SalientSeedOptions{},
      "Up to max_seeds salient seed indices, in acceptance order.");

  py::class_<NormalEstimate>(m, "NormalEstimate", "A PCA normal of a point neighborhood.")
      .def_readonly("normal", &NormalEstimate::normal)
      .def_readonly("centroid", &NormalEstimate::centroid)
      .def_readonly("surface_variation", &NormalEstimate::surface_variation)
      .def_readonly("well_defined", &NormalEstimate::well_defined);
  m.def(
      "estimate_normal",
      [](const PointCloud& cloud, const IndexArray& indices, const Eigen::Vector3d& viewpoint) {
        return EstimateNormal(cloud, IndicesView(indices), viewpoint);
      },
      py::arg("cloud"), py::arg("indices"), py::arg("viewpoint"),
      "The PCA normal of the cloud points at `indices`, oriented toward `viewpoint` (m).");
}

}  // namespace

void BindFitting(py::module_& m) {
  BindEnums(m);
  BindOptions(m);
  BindResults(m);
  BindFits(m);
  BindNeighborhoods(m);
}

}  // namespace foothold::python
