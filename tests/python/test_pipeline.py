"""The pipeline from Python (run_pipeline, its options and configs, fit_at_seeds, map files):
against the CLI's `foothold run` and `foothold fit` on the real clouds (the same map file, byte
for byte), on a synthetic floor whose footholds are known, and on bad input."""

import json
import math
import pathlib
import subprocess

import numpy as np
import pytest

import foothold

FOOT = "rect:0.20x0.10"
# tilted-steps.pcd: a DRC staircase seen by an Atlas head lidar, z up, no VIEWPOINT line; the
# lidar was here (SOURCES.md).
STEPS = "tilted-steps.pcd"
STEPS_SENSOR = [0.248, 0.012, 1.806]
# 0000_cloud.pcd: a Kinect v2 looking down at a 2-step stair, organized 512 x 424, with a
# VIEWPOINT at the origin; its frame's +x points down along gravity (SOURCES.md).
STAIR = "0000_cloud.pcd"

# Every field of PipelineOptions (the nested fit and score are compared on their own).
OPTION_FIELDS = ["seed_count", "seed_method", "spread_candidates", "salient_normal_radius_m",
                 "random_seed", "radius_m", "viewpoint_W", "up_W", "max_slope_deg", "heading_W",
                 "contact_tolerance_m", "residual_threshold_m", "residual_reach_m",
                 "noise_floor_m", "noise_quadratic_per_m", "residual_sigmas", "risk_sigmas",
                 "footprint_cell_m", "min_support_share", "support_sigmas", "bump_sigmas",
                 "max_bump_points", "stable_residual_sigmas", "cell_size_m", "threads"]
FIT_FIELDS = ["surface", "curvature_tolerance", "curvature_significance", "constrain_apex",
              "non_paraboloid_factor", "robust_loss", "robust_scale_m", "max_points",
              "drop_non_finite", "coincident_tolerance_m", "collinear_tolerance",
              "max_iterations", "function_tolerance", "parameter_tolerance",
              "gradient_tolerance", "plane_boundary", "boundary_coverage_probability",
              "min_points", "min_curvature", "max_curvature", "max_curvature_extent",
              "max_residual_m", "min_coverage"]
SCORE_FIELDS = ["positive_residual_scale_m", "margin_scale_m", "unstable_factor"]


def _values(options):
    """The options as plain Python values, nested fit and score included."""
    def plain(value):
        return value.tolist() if isinstance(value, np.ndarray) else value

    out = {name: plain(getattr(options, name)) for name in OPTION_FIELDS}
    out["seed_points_W"] = options.seed_points_W.tolist()
    out["fit"] = {name: plain(getattr(options.fit, name)) for name in FIT_FIELDS}
    out["score"] = {name: getattr(options.score, name) for name in SCORE_FIELDS}
    return out


def _cli_run(cli, tmp_path, cloud_path, *args):
    out = tmp_path / "cli-map.json"
    done = subprocess.run([cli, "run", str(cloud_path), "--foot", FOOT, "--quiet", "--out",
                           str(out), *map(str, args)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return out.read_text()


def _floor(size_m=1.0, spacing_m=0.01, z_m=0.0):
    """A level floor of points on a grid (m), z up, as an organized (H, W, 3) array."""
    u = np.arange(0.0, size_m + 1e-9, spacing_m)
    x, y = np.meshgrid(u, u)
    return np.stack([x, y, np.full_like(x, z_m)], axis=-1).astype(np.float32)


# ---- Against the CLI on the real clouds ----

def test_steps_match_foothold_run(real_data, cli, tmp_path):
    path = real_data(STEPS)
    cli_text = _cli_run(cli, tmp_path, path, "--seeds", 200,
                        "--viewpoint", ",".join(map(str, STEPS_SENSOR)))
    foot = foothold.parse_foot(FOOT)
    options = foothold.PipelineOptions(seed_count=200, viewpoint_W=STEPS_SENSOR)
    result = foothold.run_pipeline(foothold.read_cloud(path), foot, options)
    # The same map file, byte for byte: every patch, contact and score printed the same.
    assert result.to_json_text(foot) == cli_text
    assert result.to_json(foot) == json.loads(cli_text)
    # 150 footholds, 149 in the map (one outranked in its cell), with the ground seeds: the floor
    # and block tops.
    assert len(result.map.patches) == 149
    outcomes = json.loads(cli_text)["outcomes"]
    assert outcomes["foothold"] == 150 and outcomes["outranked"] == 1
    assert sum(v for k, v in outcomes.items() if k != "outranked") == 200 == len(result.seeds)
    # The seed results agree with the map: each foothold's score is its map record's score.
    in_map = [s for s in result.seeds if s.map_index is not None]
    assert len(in_map) == 149
    for seed in in_map:
        assert seed.outcome == foothold.SeedOutcome.foothold
        record = result.map.patches[seed.map_index]
        assert record.score == seed.score.score
        score = seed.score
        terms = record.score_terms
        assert (terms.positive_residual, terms.stability, terms.slope, terms.fit) == (
            score.positive_residual, score.stability, score.slope, score.fit)
        assert record.slope_rad == seed.slope_rad <= math.radians(35)
        assert seed.contact.contact is not None and seed.contact.contact.residual is not None
    assert result.radius_m == foothold.neighborhood_radius_for_foot(0.20, 0.10)
    assert result.viewpoint_W.tolist() == STEPS_SENSOR


def test_the_lattice_sample_is_the_index_order_on_a_kd_tree(real_data):
    # An unorganized lidar cloud is searched by the k-d tree, where both samples keep the same
    # points: the same map, byte for byte.
    cloud = foothold.read_cloud(real_data(STEPS))
    foot = foothold.parse_foot(FOOT)
    texts = []
    for sample in (foothold.NeighborhoodSample.index_order,
                   foothold.NeighborhoodSample.image_lattice):
        options = foothold.PipelineOptions(seed_count=60, viewpoint_W=STEPS_SENSOR,
                                           neighborhood_sample=sample)
        assert options.neighborhood_sample == sample
        texts.append(foothold.run_pipeline(cloud, foot, options).to_json_text(foot))
    assert texts[0] == texts[1] and '"patches"' in texts[0]


def test_organized_stair_with_a_config_matches_foothold_run(real_data, cli, tmp_path):
    path = real_data(STAIR)
    config = tmp_path / "stair.yaml"
    config.write_text(f"foot: {FOOT}\nseed_count: 100\nup: [-1, 0, 0]\nmax_slope_deg: 30\n"
                      "fit:\n  max_points: 200\n  min_coverage: 0.7\nscore:\n"
                      "  margin_scale_m: 0.04\n")
    cli_text = _cli_run(cli, tmp_path, path, "--config", config)
    loaded = foothold.read_pipeline_config(config)
    assert loaded.foot == FOOT
    foot = foothold.parse_foot(loaded.foot)
    cloud = foothold.read_cloud(path)
    result = foothold.run_pipeline(cloud, foot, loaded.options)
    assert result.to_json_text(foot) == cli_text
    # 42 footholds, 39 in the map (three outranked in their cells), with the ground seeds.
    outcomes = json.loads(cli_text)["outcomes"]
    assert (outcomes["foothold"], outcomes["outranked"]) == (42, 3)
    assert len(result.map.patches) == 39
    # The organized (H, W, 3) array of the same points is the same cloud but for the viewpoint,
    # which this file puts at the origin, as an array's cloud has it.
    grid = foothold.run_pipeline(cloud.points_grid, foot, loaded.options)
    assert grid.to_json_text(foot) == cli_text


def test_fit_at_seeds_matches_foothold_fit(real_data, cli, tmp_path):
    path = real_data(STEPS)
    out = tmp_path / "fits.json"
    done = subprocess.run([cli, "fit", str(path), "--seeds", "40", "--viewpoint",
                           ",".join(map(str, STEPS_SENSOR)), "--out", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    expected = json.loads(out.read_text())
    cloud = foothold.read_cloud(path)
    options = foothold.SeedFitOptions(radius_m=expected["radius"], threads=2)
    options.fit.viewpoint_W = STEPS_SENSOR
    seeds = cloud.points[foothold.spread_seeds(cloud, 40)].astype(np.float64)
    fits = foothold.fit_at_seeds(cloud, foothold.NeighborhoodIndex(cloud), seeds, options)
    assert [f.to_json() for f in fits if f.fit.patch is not None] == expected["patches"]
    assert [f.to_json() for f in fits if f.fit.patch is None] == expected["failed"]
    # The whole document, as the library assembles it for the CLI.
    assert foothold.fit_document_to_json(str(path), expected["radius"], STEPS_SENSOR,
                                         fits) == expected
    # 35 fits with a patch (accepted or not) and 5 without, when this test was written.
    assert (len(expected["patches"]), len(expected["failed"])) == (35, 5)


# ---- Inputs and determinism ----

def test_the_result_does_not_depend_on_the_thread_count(real_data):
    cloud = foothold.read_cloud(real_data(STEPS))
    foot = foothold.parse_foot(FOOT)
    texts = set()
    for threads in (1, 2, 3, 0):
        options = foothold.PipelineOptions(seed_count=120, viewpoint_W=STEPS_SENSOR,
                                           threads=threads)
        texts.add(foothold.run_pipeline(cloud, foot, options).to_json_text(foot))
    assert len(texts) == 1
    assert json.loads(texts.pop())["outcomes"]["foothold"] > 0


def test_an_array_is_the_cloud_of_its_points():
    points = _floor()
    foot = foothold.parse_foot(FOOT)
    options = foothold.PipelineOptions(seed_count=12, viewpoint_W=[0.5, 0.5, 2.0])
    expected = foothold.run_pipeline(foothold.PointCloud(points.reshape(-1, 3)), foot, options)
    flat = foothold.run_pipeline(points.reshape(-1, 3), foot, options)
    as_lists = foothold.run_pipeline(points.reshape(-1, 3).astype(np.float64).tolist(), foot,
                                     options)
    assert flat.to_json(foot) == expected.to_json(foot) == as_lists.to_json(foot)
    # The (H, W, 3) grid is an organized cloud of the same points, in the same order.
    grid = foothold.run_pipeline(points, foot, options)
    assert grid.to_json(foot) == expected.to_json(foot)
    assert len(expected.map.patches) == 10


def test_a_level_floor_gives_perfect_footholds():
    foot = foothold.parse_foot(FOOT)
    options = foothold.PipelineOptions(seed_count=30, viewpoint_W=[0.5, 0.5, 2.0], threads=2)
    result = foothold.run_pipeline(_floor(), foot, options)
    assert len(result.seeds) == 30
    footholds = [s for s in result.seeds if s.outcome == foothold.SeedOutcome.foothold]
    # Seeds within a sole's reach of the floor's edge have no room for the foot; the others do.
    assert len(footholds) >= 10, [s.outcome for s in result.seeds]
    for seed in footholds:
        patch = seed.fit.fit.patch
        assert patch.surface == foothold.SurfaceType.plane
        assert seed.slope_rad == pytest.approx(0.0, abs=1e-6)
        contact = seed.contact.contact
        assert contact.stable and contact.residual.rms_m == pytest.approx(0.0, abs=1e-6)
        # No point above the sole, full support, level, exact: the score is 1.
        assert seed.score.score == pytest.approx(1.0, abs=1e-6)
    assert 1 <= len(result.map.patches) <= len(footholds)
    assert result.map.up_W.tolist() == [0.0, 0.0, 1.0]


def test_a_cloud_without_valid_points_gives_an_empty_map():
    points = np.full((50, 3), np.nan, dtype=np.float32)
    result = foothold.run_pipeline(points, foothold.parse_foot(FOOT))
    assert result.seeds == [] and result.map.patches == []


def test_fit_whole_cloud_fits_a_disc_of_the_floor():
    points = _floor(size_m=0.2).reshape(-1, 3)
    disc = points[np.hypot(points[:, 0] - 0.1, points[:, 1] - 0.1) <= 0.1 + 1e-6]
    fit = foothold.fit_whole_cloud(disc)
    assert fit.fit.accepted, fit.fit.message
    assert fit.num_points == len(disc) == 317
    assert fit.seed_W == pytest.approx([0.1, 0.1, 0.0])
    assert fit.fit.patch.surface == foothold.SurfaceType.plane
    # The whole square is not covered by the circle fitted to it.
    square = foothold.fit_whole_cloud(points).fit
    assert square.rejection == foothold.PatchRejection.coverage


# ---- Options, configs and map files ----

def test_options_round_trip_through_keywords_and_config_text():
    given = dict(seed_count=37, seed_method=foothold.SeedMethod.salient, spread_candidates=900,
                 salient_normal_radius_m=0.09, random_seed=5, radius_m=0.15,
                 viewpoint_W=[0.5, -1.0, 2.0], up_W=[0.0, -1.0, 0.0], max_slope_deg=25.0,
                 heading_W=[1.0, 0.0, 0.0], contact_tolerance_m=1e-8, residual_threshold_m=0.005,
                 residual_reach_m=0.2, cell_size_m=0.3, threads=3)
    options = foothold.PipelineOptions(**given)
    values = _values(options)
    for name, value in given.items():
        assert values[name] == value, name
    options.fit.max_points = 64  # the nested options are changed in place
    options.score.unstable_factor = 0.2
    options.seed_points_W = [[0.0, 0.0, 1.0], [0.5, 0.5, 1.0]]

    text = ("seed_count: 37\nseed_method: salient\nspread_candidates: 900\n"
            "salient_normal_radius_m: 0.09\nrandom_seed: 5\nradius_m: 0.15\n"
            "viewpoint_m: [0.5, -1.0, 2.0]\nup: [0, -1, 0]\nmax_slope_deg: 25\n"
            "heading: [1, 0, 0]\ncontact_tolerance_m: 1.0e-8\nresidual_threshold_m: 0.005\n"
            "residual_reach_m: 0.2\ncell_size_m: 0.3\nthreads: 3\nfit:\n  max_points: 64\n"
            "score:\n  unstable_factor: 0.2\nseed_points_m: [[0, 0, 1], [0.5, 0.5, 1]]\n")
    parsed = foothold.parse_pipeline_config(text)
    assert parsed.foot is None
    assert _values(parsed.options) == _values(options)
    # A config overrides its base only where it has a key.
    on_base = foothold.parse_pipeline_config("seed_count: 5\n", base=options)
    assert _values(on_base.options) == {**_values(options), "seed_count": 5}


def test_the_default_config_is_the_defaults():
    default_yaml = pathlib.Path(__file__).parents[2] / "config" / "default.yaml"
    config = foothold.read_pipeline_config(default_yaml)
    assert config.foot == FOOT
    defaults = foothold.PipelineOptions()
    assert _values(config.options) == _values(defaults)
    assert defaults.fit.max_points == foothold.DEFAULT_PIPELINE_MAX_POINTS == 256
    assert foothold.default_pipeline_fit_options().max_points == 256
    assert defaults.viewpoint_W is None and defaults.heading_W is None
    assert defaults.threads == 1 and defaults.seed_count == 300


def test_map_files_round_trip(tmp_path):
    foot = foothold.parse_foot(FOOT)
    options = foothold.PipelineOptions(seed_count=20, viewpoint_W=[0.5, 0.5, 2.0])
    result = foothold.run_pipeline(_floor(), foot, options)
    path = tmp_path / "map.json"
    foothold.write_map_file(path, result, foot)
    assert path.read_text() == result.to_json_text(foot)
    read = foothold.read_map_file(path)
    as_json = result.to_json(foot)
    assert read.foot == as_json["foot"] == "rect:0.2x0.1"
    assert read.map.to_json()["patches"] == as_json["patches"] == result.map.to_json()["patches"]
    assert read.map.cell_size_m == result.map.cell_size_m
    assert read.extra == {k: as_json[k] for k in ("radius", "viewpoint", "seeds", "outcomes",
                                                      "rejections")}
    from_dict = foothold.MapFile.from_json(as_json)
    assert from_dict.map.to_json() == read.map.to_json()
    # A map file is a patch file: the patch reader takes it too.
    assert len(foothold.read_patches(path).patches) == len(result.map.patches) > 0
    # A file that cannot be written: the library's error, naming it.
    with pytest.raises(RuntimeError, match="no-such-dir"):
        foothold.write_map_file(tmp_path / "no-such-dir" / "map.json", result, foot)


def test_seed_fit_json_is_the_fit_json():
    cloud = foothold.PointCloud(_floor(size_m=0.4).reshape(-1, 3))
    options = foothold.SeedFitOptions(radius_m=0.1)
    fits = foothold.fit_at_seeds(cloud, foothold.NeighborhoodIndex(cloud),
                                 [[0.2, 0.2, 0.0], [5.0, 5.0, 5.0]], options)
    good, empty = (f.to_json() for f in fits)
    assert good["valid"] and good["surface"] == "plane" and good["seed"] == [0.2, 0.2, 0.0]
    assert good["num_points"] == fits[0].num_points > 250
    assert not empty["valid"] and empty["num_points"] == 0
    assert empty["rejected_by"]["test"] == "too_few_points"


# ---- Bad input: ValueError with the library's message ----

@pytest.mark.parametrize("fields, message", [
    (dict(max_slope_deg=0.0), "max_slope_deg = 0: must be in (0, 90] (degrees)"),
    (dict(threads=-2), "threads = -2: must be >= 0 (0: all cores)"),
    (dict(up_W=[0, 0, 0]), "up = 0 0 0: must be a finite nonzero vector"),
    (dict(radius_m=float("nan")), "radius_m = nan: must be a finite length >= 0"),
    (dict(seed_points_W=[[0, 0, float("inf")]]),
     "seed_points[0] =   0   0 inf: must be finite (m)"),
    (dict(seed_count_m=3), "PipelineOptions.seed_count_m = 3: is not a field of PipelineOptions"),
    (dict(validate=True), "PipelineOptions.validate = True: is not a field of PipelineOptions"),
])
def test_bad_options_raise_value_error(fields, message):
    with pytest.raises(ValueError) as error:
        foothold.PipelineOptions(**fields)
    assert str(error.value).startswith(message)


def test_bad_nested_options_raise_value_error():
    with pytest.raises(ValueError, match=r"^score\.unstable_factor = 2: must be in \[0, 1\]"):
        foothold.ScoreOptions(unstable_factor=2.0)
    with pytest.raises(ValueError, match=r"^radius_m = 0: must be finite and > 0$"):
        foothold.SeedFitOptions(radius_m=0.0)
    options = foothold.PipelineOptions()
    options.fit.min_coverage = 1.5
    with pytest.raises(ValueError, match=r"^FitOptions\.min_coverage = 1\.5: must be in \[0, 1\]"):
        foothold.run_pipeline(_floor(size_m=0.1), foothold.parse_foot(FOOT), options)


def test_bad_clouds_and_seeds_raise_value_error():
    foot = foothold.parse_foot(FOOT)
    with pytest.raises(ValueError, match=r"^cloud\.shape = \(4, 2\): must be \(N, 3\) or "):
        foothold.run_pipeline(np.zeros((4, 2)), foot)
    with pytest.raises(ValueError, match=r"^cloud\.ndim = 4: must be 2 \(N, 3\) or 3"):
        foothold.run_pipeline(np.zeros((2, 2, 2, 3)), foot)
    with pytest.raises(ValueError, match=r"^cloud = str: must be a foothold\.PointCloud or an"):
        foothold.run_pipeline("floor.pcd", foot)
    cloud = foothold.PointCloud(_floor(size_m=0.2).reshape(-1, 3))
    index = foothold.NeighborhoodIndex(cloud)
    with pytest.raises(ValueError, match=r"^seeds_W\[1\] =   0 nan   0: must be finite$"):
        foothold.fit_at_seeds(cloud, index, [[0, 0, 0], [0, float("nan"), 0]])
    other = foothold.PointCloud(_floor(size_m=0.1).reshape(-1, 3))
    with pytest.raises(ValueError, match=r"^index\.cloud_size = 441: must equal the cloud's size"):
        foothold.fit_at_seeds(other, index, [[0, 0, 0]])


def test_bad_configs_and_map_files_raise_parse_error(tmp_path):
    with pytest.raises(foothold.ParseError, match=r"^my\.yaml.*seed_count"):
        foothold.parse_pipeline_config("seed_count: many\n", "my.yaml")
    with pytest.raises(foothold.ParseError, match="bogus"):
        foothold.parse_pipeline_config("bogus: 1\n", "my.yaml")
    with pytest.raises(foothold.ParseError):
        foothold.read_pipeline_config(tmp_path / "missing.yaml")
    bad = tmp_path / "bad-map.json"
    bad.write_text('{"up": [0, 0, 1], "cell_size": -1, "patches": []}')
    with pytest.raises(foothold.ParseError, match=r"bad-map\.json: cell_size"):
        foothold.read_map_file(bad)
    with pytest.raises(ValueError, match=r"^foot = 3: must be a string"):
        foothold.MapFile.from_json({"foot": 3, "up": [0, 0, 1], "cell_size": 0.1,
                                    "patches": []})
