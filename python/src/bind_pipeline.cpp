#include <cstddef>
#include <cstdint>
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
#include "foothold/contact/foot.h"
#include "foothold/fitting/fit_json.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/fitting/seed_fit.h"
#include "foothold/map/score.h"
#include "foothold/pipeline/config.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/pipeline/pipeline_options.h"

namespace foothold::python {
namespace {

void BindOptions(py::module_& m) {
  py::enum_<SeedMethod>(m, "SeedMethod", "How the pipeline picks its seeds when none are given.")
      .value("ground", SeedMethod::kGround,
             "Seeds on the ground a foot could use, spread evenly over its area (the default).")
      .value("dense", SeedMethod::kDense,
             "Every ground cell's worth of ground seeds (seed_count ignored).")
      .value("spread", SeedMethod::kSpread,
             "Farthest-point sampling (spread_seeds) over at most "
             "PipelineOptions.spread_candidates valid points taken at a regular stride.")
      .value("salient", SeedMethod::kSalient,
             "Salient seeds (salient_seeds: ICRA 2014's DoN and DoNG tests, gravity = -up).");

  py::enum_<NeighborhoodSample>(m, "NeighborhoodSample",
                                "Which points of a neighborhood a fit keeps (C++ seed_fit.h).")
      .value("index_order", NeighborhoodSample::kIndexOrder,
             "Every floor(i n / m)-th point of the whole neighborhood, in index order (the "
             "default).")
      .value("image_lattice", NeighborhoodSample::kImageLattice,
             "On an image window, the hits at a lattice of its pixels only (faster fits; "
             "num_points estimated); on a k-d tree the same as index_order.");

  py::class_<ScoreOptions>(m, "ScoreOptions",
                           "The scales of the foothold score (C++ score.h, docs/pipeline.md): "
                           "score = f_pr * f_stab * f_slope * f_fit, each factor in (0, 1].")
      .def(py::init([](const py::kwargs& kwargs) {
             return FromKeywords<ScoreOptions>(kwargs, "ScoreOptions",
                                               [](const ScoreOptions& o) { o.Validate(); });
           }),
           "Defaults, overridden by the keyword arguments (field names). Raises ValueError for "
           "an unknown field or a value that breaks its rule.")
      .def_readwrite("positive_residual_scale_m", &ScoreOptions::positive_residual_scale_m,
                     "s_pr (m), > 0: the positive residual that halves the score. The paper's "
                     "risk threshold (3.17e-3).")
      .def_readwrite("margin_scale_m", &ScoreOptions::margin_scale_m,
                     "s_m (m), > 0: the support margin above which a stable contact gets the "
                     "full f_stab = 1 (0.05: a 0.20 x 0.10 m sole in full contact).")
      .def_readwrite("unstable_factor", &ScoreOptions::unstable_factor,
                     "f_stab of an unstable contact, in [0, 1] (0.1).")
      .def("validate", &ScoreOptions::Validate,
           "Raises ValueError naming the option, its value and the rule it breaks.");

  m.def("score_foothold", &ScoreFoothold, py::arg("positive_residual_m"), py::arg("stable"),
        py::arg("margin_m"), py::arg("slope_rad"), py::arg("max_slope_rad"), py::arg("fit_rms_m"),
        py::arg("max_residual_m"), py::arg("options") = ScoreOptions{},
        "The score of a contact (docs/pipeline.md): f_pr = 1 / (1 + (e_pr / s_pr)^2), f_stab = "
        "0.5 + 0.5 min(1, max(0, margin) / s_m) when stable (unstable_factor when not), f_slope "
        "= 1 - 0.5 slope / max_slope, f_fit = 1 - 0.5 min(1, rms / max_residual). Values out of "
        "their range are clamped. Raises ValueError if an input is not finite, max_slope_rad or "
        "max_residual_m is not > 0, or options are invalid.");

  m.attr("DEFAULT_PIPELINE_MAX_POINTS") = kDefaultPipelineMaxPoints;
  m.def("default_pipeline_fit_options", &DefaultPipelineFitOptions,
        "FitOptions with the pipeline's defaults (max_points = DEFAULT_PIPELINE_MAX_POINTS = "
        "256: each neighborhood is subsampled to at most that many points before the fit; the "
        "rest as FitOptions()).");

  py::class_<PipelineOptions>(
      m, "PipelineOptions",
      "Options of the foothold pipeline (run_pipeline): where to seed, how to fit, which way is "
      "up, how to place the foot and how to rank and index the footholds. Every field is also a "
      "key of the YAML config (read_pipeline_config, docs/pipeline.md), named with its unit.")
      .def(py::init([](const py::kwargs& kwargs) {
             return FromKeywords<PipelineOptions>(kwargs, "PipelineOptions",
                                                  [](const PipelineOptions& o) { o.Validate(); });
           }),
           "Defaults, overridden by the keyword arguments (field names, e.g. "
           "PipelineOptions(seed_count=200, up_W=[0, -1, 0])). Raises ValueError for an unknown "
           "field or options that fail validate().")
      .def_property(
          "seed_points_W",
          [](const PipelineOptions& o) {
            return ToArray(std::vector<Eigen::Vector3d>(o.seed_points_W));
          },
          [](PipelineOptions& o, const DoubleArray& points) {
            const auto view = PointsView(points, "seed_points_W");
            o.seed_points_W.assign(view.begin(), view.end());
          },
          "Given seed points ((N, 3) array, m, cloud frame W), each snapped to its nearest valid "
          "cloud point. When not empty, seed_count and seed_method are ignored. Reads a copy; "
          "assign to change.")
      .def_readwrite("seed_count", &PipelineOptions::seed_count,
                     "How many seeds to pick without given points, >= 0 (300).")
      .def_readwrite("seed_method", &PipelineOptions::seed_method)
      .def_readwrite("spread_candidates", &PipelineOptions::spread_candidates,
                     "spread: the farthest-point sampling runs over at most this many valid "
                     "points (every s-th valid point, s = ceil(valid / spread_candidates)), >= 1 "
                     "(5000).")
      .def_readwrite("salient_normal_radius_m", &PipelineOptions::salient_normal_radius_m,
                     "salient: radius (m) of the large normal neighborhood, > 0 (0.11).")
      .def_readwrite("random_seed", &PipelineOptions::random_seed,
                     "Seed of the random choices (the first spread seed, the salient "
                     "candidates' order).")
      .def_readwrite("radius_m", &PipelineOptions::radius_m,
                     "The neighborhood radius r (m), >= 0; 0: 1.1 times the foot's footprint "
                     "radius (0.123 m for a 0.20 x 0.10 m sole).")
      .def_readwrite("neighborhood_sample", &PipelineOptions::neighborhood_sample,
                     "Which points of each neighborhood the fit keeps (NeighborhoodSample).")
      .def_readwrite("fit", &PipelineOptions::fit,
                     "The fit and its validation (default_pipeline_fit_options()). Its "
                     "viewpoint_W is replaced by viewpoint_W below, or by the cloud's sensor "
                     "origin.")
      .def_readwrite("viewpoint_W", &PipelineOptions::viewpoint_W,
                     "The sensor position (m, W) that patch normals point to. None: the cloud's "
                     "sensor_origin (its VIEWPOINT; the origin when it has none, and for a cloud "
                     "given as an array).")
      .def_readwrite("up_W", &PipelineOptions::up_W,
                     "Up in the cloud frame (gravity's opposite; any length > 0, normalized). "
                     "None (the default): found by estimate_up's rule; PipelineResult.up says "
                     "which up was used and how.")
      .def_readwrite("max_slope_deg", &PipelineOptions::max_slope_deg,
                     "A patch whose normal is more than this (degrees) from up is too steep to "
                     "stand on, in (0, 90] (35: ICRA 2014's DoNG threshold).")
      .def_readwrite("heading_W", &PipelineOptions::heading_W,
                     "The preferred heading of the foot's x axis (W): the contact takes the "
                     "valid yaw nearest it. None: the patch's x axis.")
      .def_readwrite("contact_tolerance_m", &PipelineOptions::contact_tolerance_m,
                     "The contact tolerance (m), > 0.")
      .def_readwrite("residual_threshold_m", &PipelineOptions::residual_threshold_m,
                     "The positive residual's risk threshold (m), >= 0 (the paper's 3.17e-3).")
      .def_readwrite("residual_reach_m", &PipelineOptions::residual_reach_m,
                     "The positive residual counts the cloud points within this distance (m) "
                     "of the sole plane, above or below, > 0 (0.10).")
      .def_readwrite("noise_floor_m", &PipelineOptions::noise_floor_m,
                     "sigma(rho) = noise_floor_m + noise_quadratic_per_m rho^2 (m) at range rho; "
                     "None: 0.002 for depth cameras (image-window clouds), 0.01 otherwise.")
      .def_readwrite("noise_quadratic_per_m", &PipelineOptions::noise_quadratic_per_m,
                     "None: 1.5e-3 (1/m) for depth cameras, 0 otherwise.")
      .def_readwrite("residual_sigmas", &PipelineOptions::residual_sigmas,
                     "Residual test: rms <= max(fit.max_residual_m, this x sigma), > 0 (3).")
      .def_readwrite("risk_sigmas", &PipelineOptions::risk_sigmas,
                     "Risky: positive residual > max(residual_threshold_m, this x sigma), > 0 "
                     "(2).")
      .def_readwrite(
          "footprint_cell_m", &PipelineOptions::footprint_cell_m,
          "The footprint check's smallest cells (m), > 0 (0.025; doubled to the stripe spacing).")
      .def_readwrite("min_support_share", &PipelineOptions::min_support_share,
                     "A stable foothold's least share of supported footprint cells, in [0, 1] "
                     "(0.5).")
      .def_readwrite("support_sigmas", &PipelineOptions::support_sigmas,
                     "Support: a point within max(1 cm, this x sigma) of the sole, > 0 (3).")
      .def_readwrite("bump_sigmas", &PipelineOptions::bump_sigmas,
                     "A bump: a point more than max(1 cm, this x sigma) above the sole, > 0 (4).")
      .def_readwrite("max_bump_points", &PipelineOptions::max_bump_points,
                     "A stable foothold has fewer bump points than this, >= 1 (5).")
      .def_readwrite("stable_residual_sigmas", &PipelineOptions::stable_residual_sigmas,
                     "A stable foothold's fit rms is at most max(fit.max_residual_m, this x "
                     "sigma), > 0 (1.5).")
      .def_readwrite("score", &PipelineOptions::score)
      .def_readwrite("cell_size_m", &PipelineOptions::cell_size_m,
                     "Side of the map's ground cells (m), >= 0; 0: the neighborhood radius.")
      .def_readwrite("threads", &PipelineOptions::threads,
                     "Worker threads, >= 0; 0: all cores (1). The result does not depend on "
                     "it, bit for bit.")
      .def("validate", &PipelineOptions::Validate,
           "Raises ValueError naming the option, its value and the rule it breaks.");

  py::class_<PipelineConfig>(m, "PipelineConfig", "A parsed pipeline config.")
      .def(py::init<>())
      .def_readwrite("foot", &PipelineConfig::foot,
                     "'foot': the foot's text form (parse_foot), when the file names one.")
      .def_readwrite("options", &PipelineConfig::options,
                     "The options: the base, overridden by the file's keys.");
  m.def(
      "parse_pipeline_config",
      [](const std::string& text, const std::string& source, const PipelineOptions& base) {
        return ParsePipelineConfig(text, source, base);
      },
      py::arg("text"), py::arg("source") = "<string>", py::arg("base") = PipelineOptions{},
      "Parses YAML config text (docs/pipeline.md; config/default.yaml holds every key with its "
      "default); `source` starts every error message. Values are applied on top of `base`; keys "
      "left out keep its values. Raises ParseError naming source, line and key for YAML syntax "
      "errors, a document that is not a mapping, unknown keys, wrong types, or options that "
      "fail PipelineOptions.validate (or a foot that parse_foot rejects).");
  m.def("read_pipeline_config", &ReadPipelineConfig, py::arg("path"),
        py::arg("base") = PipelineOptions{},
        "Reads and parses a YAML config file (see parse_pipeline_config). Raises ParseError as "
        "parse_pipeline_config, or if the file cannot be read.");
}

void BindSeedFits(py::module_& m) {
  py::class_<SeedFit>(m, "SeedFit", "The fit at one seed.")
      .def_readonly("seed_W", &SeedFit::seed_W,
                    "The seed (m, cloud frame W): the neighborhood's centre.")
      .def_readonly("num_points", &SeedFit::num_points,
                    "The number of valid cloud points in the neighborhood, before subsampling.")
      .def_readonly("fit", &SeedFit::fit, "The fit and its validation.")
      .def(
          "to_json", [](const SeedFit& f) { return ToPython(SeedFitToJson(f)); },
          "The JSON form `foothold fit` writes per seed (C++ fit_json.h) as a dict: the patch's "
          "fields when there is a patch, seed, num_points, valid, residual, coverage, "
          "curvature_extent, fit_status, iterations, covariance and, when not valid, "
          "rejected_by.");

  py::class_<SeedFitOptions>(m, "SeedFitOptions", "How fit_at_seeds runs.")
      .def(py::init([](const py::kwargs& kwargs) {
             return FromKeywords<SeedFitOptions>(kwargs, "SeedFitOptions", &ValidateSeedFitOptions);
           }),
           "Defaults, overridden by the keyword arguments (field names). Raises ValueError for "
           "an unknown field or options that fail validate().")
      .def_readwrite("radius_m", &SeedFitOptions::radius_m,
                     "The neighborhood radius r (m), finite and > 0 (0.123).")
      .def_readwrite("fit", &SeedFitOptions::fit,
                     "The fit of each neighborhood. Its viewpoint_W is used as given (set it, "
                     "e.g. from PointCloud.sensor_origin).")
      .def_readwrite("neighborhood_max_points", &SeedFitOptions::neighborhood_max_points,
                     "At most this many neighborhood points go to fit_patch, >= 0 (0: all), the "
                     "points floor(i n / m) in index order, so that the boundary and the "
                     "validation tests see only them too.")
      .def_readwrite("neighborhood_sample", &SeedFitOptions::neighborhood_sample,
                     "Which points neighborhood_max_points keeps (NeighborhoodSample).")
      .def_readwrite("threads", &SeedFitOptions::threads,
                     "Worker threads, >= 0; 0: all cores (1). The result does not depend on it, "
                     "bit for bit.")
      .def("validate", &ValidateSeedFitOptions,
           "Raises ValueError naming the option for radius_m not finite and > 0, a negative "
           "neighborhood_max_points or threads, or invalid fit options.");

  m.def(
      "fit_at_seeds",
      [](const py::object& cloud, const NeighborhoodIndex& index, const DoubleArray& seeds_W,
         const SeedFitOptions& options) {
        PointCloud storage;
        const PointCloud& points = CloudArgument(cloud, "cloud", &storage);
        const auto seeds = PointsView(seeds_W, "seeds_W");
        py::gil_scoped_release release;
        return FitAtSeeds(points, index, seeds, options);
      },
      py::arg("cloud"), py::arg("index"), py::arg("seeds_W"), py::arg("options") = SeedFitOptions{},
      "The fit at each of the (N, 3) seeds_W (m, cloud frame), in the order given: the "
      "neighborhood of radius radius_m gathered with `index` (built over `cloud`, a PointCloud "
      "or an (N, 3) or (H, W, 3) array), subsampled by neighborhood_max_points, and fit_patch. "
      "Raises ValueError if options are invalid, a seed is not finite, or `index` was built "
      "over a cloud of a different size.");
  m.def(
      "fit_document_to_json",
      [](const std::string& cloud, std::optional<double> radius_m,
         const Eigen::Vector3d& viewpoint_W, const std::vector<SeedFit>& fits) {
        return ToPython(FitDocumentToJson(cloud, radius_m, viewpoint_W, fits));
      },
      py::arg("cloud"), py::arg("radius_m"), py::arg("viewpoint_W"), py::arg("fits"),
      "The document `foothold fit` writes, as a dict: {'cloud', 'radius' (None: a whole-cloud "
      "fit), 'viewpoint', 'patches' (the fits with a patch), 'failed' (those without)}.");
  m.def(
      "fit_whole_cloud",
      [](const py::object& cloud, const FitOptions& options) {
        PointCloud storage;
        const PointCloud& points = CloudArgument(cloud, "cloud", &storage);
        py::gil_scoped_release release;
        return FitWholeCloud(points, options);
      },
      py::arg("cloud"), py::arg("options") = FitOptions{},
      "The fit of one patch to all valid points of `cloud` (a PointCloud or an array; `foothold "
      "fit --whole`); seed_W is the centroid of the valid points (zero when there is none). "
      "Raises ValueError if options are invalid.");
}

void BindResults(py::module_& m) {
  py::enum_<SeedOutcome>(m, "SeedOutcome", "What became of one seed.")
      .value("foothold", SeedOutcome::kFoothold,
             "A valid patch with a contact: scored and offered to the map.")
      .value("no_patch", SeedOutcome::kNoPatch,
             "The fit produced no patch (rejection surface_fit or boundary_fit).")
      .value("rejected", SeedOutcome::kRejected,
             "The patch failed a validation test (PatchFit.rejection says which).")
      .value("too_steep", SeedOutcome::kTooSteep,
             "The patch normal is more than max_slope_deg from up.")
      .value("no_contact", SeedOutcome::kNoContact,
             "The foot has no contact on the patch (ContactAnalysis.reason says why).");

  py::enum_<UpSource>(m, "UpSource", "How the up of a run was found.")
      .value("given", UpSource::kGiven)
      .value("viewpoint", UpSource::kViewpoint)
      .value("surfaces", UpSource::kSurfaces)
      .value("default", UpSource::kDefault);
  py::class_<UpEstimate>(m, "UpEstimate", "Which way is up, and how it was found (gravity.h).")
      .def_readonly("up_W", &UpEstimate::up_W, "Unit up in the cloud frame.")
      .def_readonly("source", &UpEstimate::source)
      .def_readonly("group_area_m2", &UpEstimate::group_area_m2,
                    "The flat area (m^2) of the group that gave up.")
      .def_readonly("flat_area_m2", &UpEstimate::flat_area_m2, "All flat cells' area (m^2).")
      .def_readonly("camera_frame", &UpEstimate::camera_frame,
                    "Whether the cloud was taken as a camera-frame cloud.")
      .def_readonly("explanation", &UpEstimate::explanation, "One sentence for the user.")
      .def(py::pickle(
          [](const UpEstimate& u) {
            return py::make_tuple(u.up_W, static_cast<int>(u.source), u.group_area_m2,
                                  u.flat_area_m2, u.camera_frame, u.explanation);
          },
          [](const py::tuple& t) {
            RequireValue(t.size() == 6, "UpEstimate state size", t.size(), "must be 6");
            UpEstimate u;
            u.up_W = t[0].cast<Eigen::Vector3d>();
            u.source = static_cast<UpSource>(t[1].cast<int>());
            u.group_area_m2 = t[2].cast<double>();
            u.flat_area_m2 = t[3].cast<double>();
            u.camera_frame = t[4].cast<bool>();
            u.explanation = t[5].cast<std::string>();
            return u;
          }));
  m.def(
      "estimate_up",
      [](const PointCloud& cloud, const std::optional<Eigen::Vector3d>& viewpoint_W) {
        return EstimateUp(cloud, viewpoint_W.value_or(cloud.sensor_origin));
      },
      py::arg("cloud"), py::arg("viewpoint_W") = py::none(),
      "Up for a cloud when none is given (C++ gravity.h): +z for a cloud registered in a world "
      "frame (VIEWPOINT orientation not the identity), else the mean normal of the largest "
      "group of flat surfaces facing the sensor, among plausible ups. viewpoint_W: where "
      "normals point to (None: the cloud's sensor origin).");

  py::class_<SeedResult>(m, "SeedResult", "One seed's result in the pipeline.")
      .def_readonly("fit", &SeedResult::fit)
      .def_readonly("outcome", &SeedResult::outcome)
      .def_readonly("slope_rad", &SeedResult::slope_rad,
                    "The angle (rad) between the patch normal (= the sole normal) and up; NaN "
                    "without a patch.")
      .def_readonly("contact", &SeedResult::contact,
                    "The contact analysis (present from no_contact on); for a foothold its "
                    "contact has the positive residual. None before.")
      .def_readonly("score", &SeedResult::score, "The score (footholds only), else None.")
      .def_readonly("map_index", &SeedResult::map_index,
                    "Index into the map's patches when this seed's foothold is in the map; None "
                    "when it is not a foothold or a better one took its cell.")
      .def_readonly("noise_sigma_m", &SeedResult::noise_sigma_m,
                    "The sensor's noise sigma(rho) at the seed (m).")
      .def_readonly("footprint", &SeedResult::footprint,
                    "The footprint check (footholds only): stable needs no unseen cell, enough "
                    "support and the centre inside it.");

  py::class_<PipelineTimings>(m, "PipelineTimings", "Seconds per pipeline stage.")
      .def_readonly("up_s", &PipelineTimings::up_s)
      .def_readonly("index_s", &PipelineTimings::index_s)
      .def_readonly("seeds_s", &PipelineTimings::seeds_s)
      .def_readonly("fit_s", &PipelineTimings::fit_s)
      .def_readonly("contact_s", &PipelineTimings::contact_s)
      .def_readonly("map_s", &PipelineTimings::map_s)
      .def_readonly("total_s", &PipelineTimings::total_s);

  py::class_<PipelineResult>(m, "PipelineResult", "What run_pipeline returns.")
      .def_readonly("map", &PipelineResult::map,
                    "The footholds, each with its fit, contact analysis (positive residual "
                    "included), slope, noise sigma, footprint check and score terms.")
      .def_readonly("seeds", &PipelineResult::seeds, "One per seed, in seed order (a list).")
      .def_readonly("radius_m", &PipelineResult::radius_m, "The neighborhood radius used (m).")
      .def_readonly("up", &PipelineResult::up, "The up used, and how it was found.")
      .def_readonly("viewpoint_W", &PipelineResult::viewpoint_W,
                    "The viewpoint the normals point to (m, W).")
      .def_readonly("timings", &PipelineResult::timings,
                    "Wall-clock seconds per stage (steady clock).")
      .def_readonly("cpu_timings", &PipelineResult::cpu_timings,
                    "Processor seconds per stage (the whole process, every thread).")
      .def(
          "to_json",
          [](const PipelineResult& r, const Foot& foot) {
            return ToPython(MapFileToJson(r, foot));
          },
          py::arg("foot"),
          "The map file's JSON (what `foothold run --out` writes) for this result of "
          "run_pipeline with `foot`, as a dict: foot, up, cell_size, radius, viewpoint, seeds, "
          "outcomes and the patches (docs/pipeline.md).")
      .def("to_json_text", py::overload_cast<const PipelineResult&, const Foot&>(&MapFileText),
           py::arg("foot"),
           "The map file's text, as `foothold run --out` writes it (2-space indented, "
           "newline-terminated).");

  m.def(
      "run_pipeline",
      [](const py::object& cloud, const Foot& foot, const PipelineOptions& options) {
        PointCloud storage;
        const PointCloud& points = CloudArgument(cloud, "cloud", &storage);
        py::gil_scoped_release release;
        return RunPipeline(points, foot, options);
      },
      py::arg("cloud"), py::arg("foot"), py::arg("options") = PipelineOptions{},
      "Runs the foothold pipeline (docs/pipeline.md) on `cloud` (a PointCloud, or an (N, 3) or "
      "organized (H, W, 3) array of points in m, which has no viewpoint: set "
      "options.viewpoint_W) for `foot`: a neighborhood index, the seeds, a patch fitted and "
      "validated at each seed, the contact of the foot on each valid patch with its positive "
      "residual and score, and the patch map (one foothold per ground cell). The result is the "
      "same for any thread count, bit for bit. A cloud without valid points gives a result "
      "without seeds and an empty map. Raises ValueError if options are invalid or the cloud is "
      "not a cloud.");
}

void BindMapFiles(py::module_& m) {
  py::class_<MapFile>(m, "MapFile", "A map file read back.")
      .def_readwrite("foot", &MapFile::foot, "The foot's text form ('' when the file has none).")
      .def_readwrite("map", &MapFile::map)
      .def_property(
          "extra", [](const MapFile& f) { return ToPython(f.extra); },
          [](MapFile& f, const py::object& extra) { f.extra = ToJson(extra, "extra"); },
          "The other top-level fields (radius, viewpoint, seeds, outcomes...; a dict copy).")
      .def_static(
          "from_json", [](const py::object& json) { return MapFileFromJson(ToJson(json, "json")); },
          py::arg("json"),
          "The map and foot of a map file's JSON (a dict). Raises ValueError naming the field "
          "for bad content.");
  m.def("read_map_file", &ReadMapFile, py::arg("path"),
        "Reads a map file (`foothold run --out`, write_map_file). Raises ParseError naming the "
        "file for bad JSON or content.");
  m.def("write_map_file",
        py::overload_cast<const std::filesystem::path&, const PipelineResult&, const Foot&>(
            &WriteMapFile),
        py::arg("path"), py::arg("result"), py::arg("foot"),
        "Writes result.to_json_text(foot) to `path` (the file `foothold run --out` writes), "
        "replacing it. Raises RuntimeError naming the file if it cannot be written.");
}

}  // namespace

void BindPipeline(py::module_& m) {
  BindOptions(m);
  BindSeedFits(m);
  BindResults(m);
  BindMapFiles(m);
}

}  // namespace foothold::python
