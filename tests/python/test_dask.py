"""foothold.dask on a local Dask cluster of two worker processes: the frames' map and the run
batch's map files are those of the sequential CLI, exactly."""

import json
import os
import subprocess

import pytest

import foothold

distributed = pytest.importorskip("distributed")  # Debian's python3-distributed (scripts/setup.sh)
import foothold.dask  # noqa: E402


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


@pytest.fixture(scope="module")
def walk(make_walk):
    return make_walk(5)


def test_the_cluster_maps_the_frames_as_the_cli_does(client, walk):
    cli, folder, frames = walk
    subprocess.run([cli, "map", *frames, "--foot", "rect:0.2x0.1", "--poses",
                    str(folder / "trajectory.txt"), "--quiet", "--out",
                    str(folder / "map.json")], check=True, capture_output=True)
    poses = [p.X_WS for p in foothold.read_tum_trajectory(str(folder / "trajectory.txt"))]
    mapper, updates = foothold.dask.map_frames(client, frames, poses, "rect:0.2x0.1")
    assert len(updates) == len(frames)
    assert sum(u.merged for u in updates) > 0
    expected = json.loads((folder / "map.json").read_text())
    ours = mapper.to_json()
    assert ours["patches"] == expected["patches"]
    assert ours["up"] == expected["up"]
    assert mapper.up.explanation.startswith("world up")


def test_the_cluster_writes_the_run_batchs_map_files(client, walk, tmp_path):
    cli, _, frames = walk
    subprocess.run([cli, "run", *frames[:3], "--foot", "rect:0.2x0.1", "--quiet", "--out",
                    str(tmp_path / "cli-{stem}.json")], check=True, capture_output=True)
    written = foothold.dask.run_frames(client, frames[:3], "rect:0.2x0.1",
                                       out=str(tmp_path / "dask-{stem}.json"))
    assert len(written) == 3
    for frame, path in zip(frames[:3], written):
        stem = os.path.splitext(os.path.basename(frame))[0]
        assert path == str(tmp_path / f"dask-{stem}.json")
        assert (tmp_path / f"cli-{stem}.json").read_bytes() == (tmp_path / f"dask-{stem}.json").read_bytes()
    texts = foothold.dask.run_frames(client, frames[:1], "rect:0.2x0.1")
    assert texts[0] == (tmp_path / "cli-frame-000000.json").read_text()


def test_bad_arguments_fail_cleanly(client, walk):
    _, _, frames = walk
    with pytest.raises(ValueError, match="2 frames for 1 poses"):
        foothold.dask.map_frames(client, frames[:2], [foothold.Pose()], "rect:0.2x0.1")
    with pytest.raises(ValueError, match="must hold"):
        foothold.dask.run_frames(client, frames[:1], "rect:0.2x0.1", out="map.json")
    with pytest.raises(ValueError, match="region_radius_m"):
        foothold.dask.map_frames(client, frames[:1], [foothold.Pose()], "rect:0.2x0.1",
                                 mapper_options={"region_radius_m": -1.0})
