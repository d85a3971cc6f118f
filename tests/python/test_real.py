"""Python on the real sensor clouds (/work/shared/data/real, see SOURCES.md there), against the
CLI on the same input: `foothold info --json` for reading, `foothold contact` for the contact
analysis of patches that Python fitted at seeds."""

import json
import subprocess

import numpy as np
import pytest

import foothold

# tilted-steps.pcd: a DRC staircase seen by an Atlas head lidar, z up, sensor at this origin
# (SOURCES.md).
STEPS = "tilted-steps.pcd"
STEPS_SENSOR = [0.248, 0.012, 1.806]


def _cli_json(cli, *args):
    done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


@pytest.mark.parametrize("name", [STEPS, "0000_cloud.pcd", "table_scene_mug_stereo_textured.pcd"])
def test_reading_matches_foothold_info(real_data, cli, name):
    path = real_data(name)
    cloud = foothold.read_cloud(path)
    info = _cli_json(cli, "info", "--json", path)
    assert len(cloud) == info["points"] and cloud.valid_count() == info["valid_points"]
    assert (cloud.width, cloud.height, cloud.is_organized) == (info["width"], info["height"], info["organized"])
    lo, hi = cloud.valid_bounds()
    assert lo.tolist() == info["bounds"]["min"] and hi.tolist() == info["bounds"]["max"]
    assert [(f.name, f.type, f.size_bytes, f.count) for f in cloud.fields] == [
        (f["name"], f["type"], f["size"], f["count"]) for f in info["fields"]]
    assert cloud.has_colour == info["colour"]
    if info["viewpoint"] is None:
        assert not cloud.has_viewpoint
    else:
        assert cloud.sensor_origin.tolist() == info["viewpoint"]["origin"]
        assert cloud.sensor_orientation.tolist() == info["viewpoint"]["orientation_wxyz"]
    if cloud.is_organized:
        grid = cloud.points_grid
        assert grid.shape == (cloud.height, cloud.width, 3)
        assert np.shares_memory(grid, cloud.points)


def _fit_at_seeds(cloud, count, radius_m):
    index = foothold.NeighborhoodIndex(cloud)
    options = foothold.FitOptions()
    options.viewpoint_W = STEPS_SENSOR
    fits = []
    for seed in foothold.spread_seeds(cloud, count, random_seed=0):
        neighbors = index.radius(cloud.points[seed].astype(np.float64), radius_m)
        fits.append(foothold.fit_patch(cloud.points[neighbors], options))
    return fits


def test_patches_fitted_in_python_give_the_cli_contacts(real_data, cli, tmp_path):
    path = real_data(STEPS)
    cloud = foothold.read_cloud(path)
    radius = foothold.neighborhood_radius_for_foot(0.20, 0.10)
    fits = _fit_at_seeds(cloud, 40, radius)
    accepted = [fit.patch for fit in fits if fit.accepted]
    # Floor, block tops and walls, but also clutter, edges and sparse far returns: 19 of the 40
    # neighborhoods gave an accepted patch when this test was written.
    assert len(accepted) >= 10, [fit.message for fit in fits if not fit.accepted]
    for patch in accepted:
        # Oriented toward the sensor, which looks down from 1.8 m.
        assert np.dot(patch.apex_normal_W, np.array(STEPS_SENSOR) - patch.apex_W) > 0
    floor = [p for p in accepted if p.apex_W[2] < 0.05 and p.apex_normal_W[2] > 0.99]
    assert floor, "no patch on the floor"

    patch_file = tmp_path / "patches.json"
    foothold.write_patches(patch_file, foothold.PatchFile([foothold.PatchRecord(p) for p in accepted]))
    cli_out = _cli_json(cli, "contact", "--patch", patch_file, "--foot", "rect:0.20x0.10",
                        "--cloud", path)
    foot = foothold.parse_foot("rect:0.20x0.10")
    assert cli_out["foot"] == foot.description()
    assert len(cli_out["contacts"]) == len(accepted)
    for i, patch in enumerate(accepted):
        expected = dict(cli_out["contacts"][i])
        assert expected.pop("patch") == i
        # The patch read back from the file is the same patch bit for bit (shortest round-trip
        # doubles), so the analyses must agree exactly.
        assert foothold.analyze_contact(patch, foot, cloud=cloud).to_json() == expected
    assert any(c["contact"] is not None for c in cli_out["contacts"])
