"""The patch map and the pictures from Python."""

import numpy as np
import pytest

import foothold


def _record(x, y):
    patch = foothold.Patch(foothold.SurfaceType.plane, [0, 0], foothold.Boundary.circle(0.15),
                           foothold.Pose([0, 0, 0], [x, y, 0]))
    return foothold.PatchRecord(patch, {"id": f"{x},{y}"})


def test_patch_map_keeps_the_best_per_cell_and_round_trips():
    patch_map = foothold.PatchMap([0, 0, 1], 0.25)
    assert patch_map.insert(foothold.MapPatch(_record(0.1, 0.1), [0.1, 0.1, 0], [1, 0, 0], 1.0))
    assert not patch_map.insert(foothold.MapPatch(_record(0.2, 0.2), [0.2, 0.2, 0], [1, 0, 0], 0.5))
    assert patch_map.insert(foothold.MapPatch(_record(1.1, 0.1), [1.1, 0.1, 0], [0, 1, 0], 2.0))
    assert len(patch_map.patches) == 2
    assert patch_map.near([1.0, 0.0, 0.0], 0.5) == [1]
    assert patch_map.in_region([-1, -1], [0.5, 0.5]) == [0]
    assert patch_map.best_near([0, 0, 0], [1, 0, 0], 0.5) == 0
    assert patch_map.best_near([5, 5, 0], [1, 0, 0], 0.5) is None
    back = foothold.PatchMap.from_json(patch_map.to_json())
    assert back.to_json() == patch_map.to_json()
    with pytest.raises(ValueError, match="cell_size = 0"):
        foothold.PatchMap([0, 0, 1], 0.0)


def test_png_and_html_views(tmp_path):
    record = _record(0.0, 0.0)
    rng = np.random.default_rng(6)
    points = np.column_stack([rng.uniform(-0.3, 0.3, (500, 2)), np.zeros(500)]).astype(np.float32)
    cloud = foothold.PointCloud(points)
    analysis = foothold.analyze_contact(record.patch, foothold.parse_foot("rect:0.2x0.1"))
    entry = record.to_json()
    entry["contact"] = analysis.to_json()["contact"]
    view_map = {"foot": "rect:0.2x0.1", "patches": [entry]}
    foothold.write_png_view(tmp_path / "v.png", cloud, view_map, 64, 48)
    assert (tmp_path / "v.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    foothold.write_html_view(tmp_path / "v.html", cloud, view_map)
    assert "<html" in (tmp_path / "v.html").read_text()[:200].lower()
    with pytest.raises(ValueError, match="width"):
        foothold.write_png_view(tmp_path / "w.png", cloud, None, 8, 48)


def test_map_markers_draw_the_map_in_the_viewers_colours():
    record = _record(0.0, 0.0)
    analysis = foothold.analyze_contact(record.patch, foothold.parse_foot("rect:0.2x0.1"))
    entry = record.to_json()
    entry["contact"] = analysis.to_json()["contact"]
    markers = foothold.map_markers({"foot": "rect:0.2x0.1", "patches": [entry]})
    assert [m.ns for m in markers] == ["patches", "soles", "left_soles", "right_soles",
                                       "contact_points"]
    patches, soles = markers[0], markers[1]
    assert patches.shape == foothold.MapMarkerShape.triangle_list
    assert patches.points_W.shape == (3 * 48 * 11, 3)  # MakeMesh at resolution 6
    # The plane's triangles lie 5 mm above it (the default lift), within its circle.
    assert np.allclose(patches.points_W[:, 2], 0.005)
    assert np.hypot(patches.points_W[:, 0], patches.points_W[:, 1]).max() <= 0.15 + 1e-12
    assert soles.points_W.shape == (6, 3)
    assert np.allclose(soles.points_W[:, 2], 0.0075)
    assert np.allclose(sorted(np.abs(soles.points_W[:, 0])), [0.1] * 6)
    assert markers[4].points_W.shape == (len(entry["contact"]["points_world"]), 3)
    assert markers[0].rgba == pytest.approx([212 / 255, 42 / 255, 30 / 255, 1.0])
    options = foothold.MapMarkerOptions()
    options.patch_resolution = 2
    assert foothold.map_markers({"foot": "rect:0.2x0.1", "patches": [entry]},
                                options)[0].points_W.shape == (3 * 16 * 3, 3)
    assert all(len(m.points_W) == 0 for m in foothold.map_markers(None))
    options.lift_m = -1.0
    with pytest.raises(ValueError, match="lift_m = -1"):
        foothold.map_markers(None, options)
