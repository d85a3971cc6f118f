"""Clouds and patch files from Python: numpy views, file round trips and errors."""

import math

import numpy as np
import pytest

import foothold


def _grid_cloud(height=4, width=5):
    points = np.arange(height * width * 3, dtype=np.float32).reshape(height, width, 3) / 10.0
    points[1, 2] = np.nan
    return points


def test_unorganized_cloud_from_an_n_by_3_array():
    points = np.array([[0, 0, 1], [0.5, -0.25, 2], [np.nan, np.nan, np.nan]], dtype=np.float64)
    cloud = foothold.PointCloud(points)
    assert len(cloud) == 3 and cloud.width == 3 and cloud.height == 1
    assert not cloud.is_organized and not cloud.has_viewpoint and not cloud.has_colour
    assert cloud.valid_count() == 2
    assert cloud.points.dtype == np.float32 and cloud.points.shape == (3, 3)
    np.testing.assert_array_equal(cloud.points, points.astype(np.float32))
    lo, hi = cloud.valid_bounds()
    np.testing.assert_array_equal(lo, [0, -0.25, 1])
    np.testing.assert_array_equal(hi, [0.5, 0, 2])
    assert [f.name for f in cloud.fields] == ["x", "y", "z"]


def test_organized_cloud_from_an_h_by_w_by_3_array_keeps_the_grid():
    points = _grid_cloud()
    cloud = foothold.PointCloud(points)
    assert cloud.is_organized and cloud.width == 5 and cloud.height == 4
    np.testing.assert_array_equal(cloud.points_grid, points)
    np.testing.assert_array_equal(cloud.points, points.reshape(-1, 3))
    assert cloud.valid_count() == 19


def test_point_views_share_the_cloud_memory_and_keep_it_alive():
    cloud = foothold.PointCloud(_grid_cloud())
    view = cloud.points
    assert np.shares_memory(view, cloud.points)
    assert np.shares_memory(cloud.points_grid, view)
    view[0] = (7, 8, 9)
    np.testing.assert_array_equal(cloud.points_grid[0, 0], (7, 8, 9))
    del cloud
    np.testing.assert_array_equal(view[0], (7, 8, 9))  # the view holds the cloud


def test_colour_and_viewpoint(tmp_path):
    points = np.zeros((2, 3), dtype=np.float32)
    cloud = foothold.PointCloud(points, rgba=np.array([0xFF102030, 0xFF405060], dtype=np.uint32))
    cloud.sensor_origin = [1.0, 2.0, 3.0]
    cloud.sensor_orientation = [0.0, 1.0, 0.0, 0.0]
    cloud.has_viewpoint = True
    foothold.write_cloud(cloud, tmp_path / "c.pcd")
    back = foothold.read_cloud(tmp_path / "c.pcd")
    np.testing.assert_array_equal(back.rgba, [0xFF102030, 0xFF405060])
    np.testing.assert_array_equal(back.sensor_origin, [1, 2, 3])
    np.testing.assert_array_equal(back.sensor_orientation, [0, 1, 0, 0])
    assert back.has_viewpoint


@pytest.mark.parametrize("name", ["c.pcd", "c.ply"])
def test_write_and_read_back_bit_for_bit(tmp_path, name):
    points = _grid_cloud()
    foothold.write_cloud(foothold.PointCloud(points), tmp_path / name)
    back = foothold.read_cloud(str(tmp_path / name))
    assert back.width == 5 and back.height == 4
    assert back.points_grid.tobytes() == points.tobytes()  # NaN payloads included


@pytest.mark.parametrize("form", [foothold.PlyFormat.ascii, foothold.PlyFormat.binary_big_endian])
def test_ply_formats(tmp_path, form):
    points = np.array([[0.1, 0.2, 0.3], [1e-7, -5.5, 3.25]], dtype=np.float32)
    foothold.write_ply(foothold.PointCloud(points), tmp_path / "c.ply", form)
    np.testing.assert_array_equal(foothold.read_cloud(tmp_path / "c.ply").points, points)


def test_depth_image_back_projection():
    depth = np.array([[1000, 0], [2000, 500]], dtype=np.uint16)
    k = foothold.PinholeIntrinsics(fx=500, fy=500, cx=0.5, cy=0.5)
    cloud = foothold.depth_image_to_cloud(depth, k, 1000.0)
    assert cloud.is_organized and cloud.valid_count() == 3
    grid = cloud.points_grid
    np.testing.assert_allclose(grid[0, 0], [-0.5 * 1.0 / 500, -0.5 * 1.0 / 500, 1.0], rtol=1e-6)
    assert np.isnan(grid[0, 1]).all()
    np.testing.assert_allclose(grid[1, 0], [-0.5 * 2.0 / 500, 0.5 * 2.0 / 500, 2.0], rtol=1e-6)


def test_bad_shapes_and_files_raise_value_errors_with_the_library_message(tmp_path):
    with pytest.raises(ValueError, match=r"points.shape = \(4, 2\): must be \(N, 3\) or \(H, W, 3\)"):
        foothold.PointCloud(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="rgba"):
        foothold.PointCloud(np.zeros((2, 3)), rgba=np.zeros(3, dtype=np.uint32))
    missing = tmp_path / "missing.pcd"
    with pytest.raises(foothold.ParseError, match="missing.pcd"):
        foothold.read_cloud(missing)
    bad = tmp_path / "bad.pcd"
    bad.write_text("VERSION .7\nFIELDS x y z\nBOGUS 1\n")
    with pytest.raises(ValueError, match="bad.pcd"):  # ParseError is a ValueError
        foothold.read_cloud(bad)
    with pytest.raises(foothold.ParseError, match="xyz"):
        foothold.cloud_format_from_path("cloud.xyz")
    with pytest.raises(ValueError, match="intrinsics"):
        foothold.read_cloud(tmp_path / "depth.png")
    with pytest.raises(ValueError, match="fx = -1"):
        foothold.PinholeIntrinsics(-1, 1, 0, 0)


def test_patch_files_round_trip_with_extra_fields(tmp_path):
    text = """{"frame": "odom", "patches": [
      {"surface": "plane", "boundary": "circle", "k": [0, 0], "d": [0.15],
       "r": [0.2, 0, 0], "t": [1.0, 0.5, -0.3], "id": 7},
      {"surface": "sphere", "boundary": "circle", "k": [-4], "d": [0.2],
       "r": [0, 0, 0], "t": [0, 0, 0]}]}"""
    parsed = foothold.parse_patches(text, "mem.json")
    assert parsed.extra == {"frame": "odom"}
    assert len(parsed.patches) == 2 and parsed.patches[0].extra == {"id": 7}
    sphere = parsed.patches[1].patch
    assert sphere.surface == foothold.SurfaceType.sphere and sphere.curvature_list == [-4.0]
    foothold.write_patches(tmp_path / "p.json", parsed)
    back = foothold.read_patches(tmp_path / "p.json")
    assert [r.to_json() for r in back.patches] == [r.to_json() for r in parsed.patches]
    assert foothold.format_patches(back) == (tmp_path / "p.json").read_text()


def test_patch_file_errors_name_the_file_and_field(tmp_path):
    bad = tmp_path / "map.json"
    bad.write_text('{"patches": [{"surface": "plane", "boundary": "circle", "k": [0, "abc"],'
                   ' "d": [0.1], "r": [0, 0, 0], "t": [0, 0, 0]}]}')
    with pytest.raises(foothold.ParseError, match=r'map.json: patches\[0\].k\[1\] = "abc": must be a number'):
        foothold.read_patches(bad)
    with pytest.raises(ValueError, match=r"k\[1\]"):
        foothold.Patch.from_json({"surface": "plane", "boundary": "circle", "k": [0, "abc"],
                                  "d": [0.1], "r": [0, 0, 0], "t": [0, 0, 0]})
    with pytest.raises(ValueError, match="must be JSON"):
        foothold.Patch.from_json({"surface": object()})
    with pytest.raises(ValueError, match="must be JSON"):
        foothold.PatchRecord.from_json({"k": math.nan})
