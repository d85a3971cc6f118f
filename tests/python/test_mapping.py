"""foothold.Mapper over a simulated walk: the same map as `foothold map` on the same frames, the
pose files, and the options' errors."""

import json
import math
import subprocess

import numpy as np
import pytest

import foothold


@pytest.fixture(scope="module")
def walk(make_walk):
    cli, folder, frames = make_walk(4)
    subprocess.run([cli, "map", *frames, "--foot", "rect:0.2x0.1", "--poses",
                    str(folder / "trajectory.txt"), "--threads", "1", "--quiet", "--out",
                    str(folder / "map.json")], check=True, capture_output=True)
    return folder, frames


def test_the_mapper_gives_the_cli_map(walk):
    folder, frames = walk
    poses = foothold.read_tum_trajectory(str(folder / "trajectory.txt"))
    assert len(poses) == len(frames)
    assert poses[1].time_s == pytest.approx(0.1)
    mapper = foothold.Mapper(foothold.parse_foot("rect:0.2x0.1"),
                             foothold.MapperOptions(region_radius_m=5.0))
    updates = [mapper.add(foothold.read_cloud(f), p.X_WS) for f, p in zip(frames, poses)]
    assert mapper.frames == len(frames)
    assert updates[0].added == updates[0].footholds - updates[0].merged
    assert sum(u.merged for u in updates[1:]) > 0
    assert all(not u.pose_suspect for u in updates)
    assert updates[1].to_json()["frame"] == 1
    cli_map = json.loads((folder / "map.json").read_text())
    ours = mapper.to_json()
    assert len(ours["patches"]) == len(cli_map["patches"]) == len(mapper.map.patches)
    for a, b in zip(ours["patches"], cli_map["patches"]):
        np.testing.assert_array_equal(a["foothold"]["p"], b["foothold"]["p"])
        assert a["frame"] == b["frame"]
    assert cli_map["frames"] == len(frames)
    assert [u["frame"] for u in cli_map["updates"]] == list(range(len(frames)))
    # The world is z up: up, found on the first frame, is carried into it.
    assert mapper.up.up_W[2] > math.cos(math.radians(2.0))


def test_poses_and_analyses_pickle_exactly(walk):
    import pickle

    folder, frames = walk
    pose = foothold.read_tum_trajectory(str(folder / "trajectory.txt"))[2].X_WS
    back = pickle.loads(pickle.dumps(pose))
    np.testing.assert_array_equal(back.r, pose.r)
    np.testing.assert_array_equal(back.R, pose.R)
    options = foothold.MapperOptions()
    cloud = foothold.read_cloud(frames[2])
    up = foothold.mapper_world_up(cloud, pose, options)
    assert pickle.loads(pickle.dumps(up)).explanation == up.explanation
    analysis = foothold.analyze_frame(cloud, pose, foothold.parse_foot("rect:0.2x0.1"), options,
                                      up.up_W)
    again = pickle.loads(pickle.dumps(analysis))
    assert again.to_json() == analysis.to_json()
    assert len(again.footholds) > 10
    assert again.judge_points_W.shape[1] == 3


def test_pose_files_and_transforms(tmp_path):
    path = tmp_path / "frame-000001.pose.txt"
    path.write_text("0 -1 0 1\n1 0 0 2\n0 0 1 3\n0 0 0 1\n")
    assert foothold.pose_matrix_path_for(str(tmp_path / "frame-000001.depth.png")) == path
    pose = foothold.read_pose_matrix(str(path))
    np.testing.assert_allclose(pose.t, [1, 2, 3])
    cloud = foothold.PointCloud(np.array([[1.0, 0.0, 0.0]]))
    moved = foothold.transform_cloud(cloud, pose)
    np.testing.assert_allclose(moved.points, [[1.0, 3.0, 3.0]], atol=1e-6)
    with pytest.raises(foothold.ParseError, match="4 rows"):
        bad = tmp_path / "bad.pose.txt"
        bad.write_text("1 0 0 0\n")
        foothold.read_pose_matrix(str(bad))


def test_bad_options_and_an_empty_mapper():
    with pytest.raises(ValueError, match="region_radius_m = -1"):
        foothold.MapperOptions(region_radius_m=-1.0)
    with pytest.raises(ValueError, match="is not a field of MapperOptions"):
        foothold.MapperOptions(radius=1.0)
    mapper = foothold.Mapper(foothold.parse_foot("rect:0.2x0.1"))
    with pytest.raises(RuntimeError, match="no frame added yet"):
        mapper.map
