"""Many frames, many machines: foothold's per-frame work on a Dask cluster (docs/mapping.md).

The pipeline is nearly all of a frame's cost, and a frame's pipeline needs nothing of the other
frames: so the frames are analysed in parallel on the cluster's workers (each task reads its own
file, so clouds never travel) and only the small results come back. The fusion, which depends on
the frames' order, runs on the client, in order. The result is the sequential one's, exactly:
``map_frames`` gives the map of ``foothold map`` on the same frames, ``run_frames`` the map files
of the ``foothold run`` batch.

    from dask.distributed import Client, LocalCluster
    import foothold, foothold.dask

    client = Client(LocalCluster(n_workers=4, threads_per_worker=1))
    poses = [p.X_WS for p in foothold.read_tum_trajectory("trajectory.txt")]
    mapper, updates = foothold.dask.map_frames(client, frames, poses, "rect:0.2x0.1")
    foothold.dask.run_frames(client, frames, "rect:0.2x0.1", out="maps/{stem}.json")

On several machines the same code runs unchanged against ``Client("tcp://scheduler:8786")``
(``dask scheduler`` on one machine, ``dask worker tcp://scheduler:8786`` on each); every worker
needs the foothold module importable (``cmake --install``, or PYTHONPATH) and the frame files
at the same paths (a shared file system). Options travel as YAML config text
(``config_text``, as ``--config`` reads it) and keyword fields of MapperOptions.
"""

import os
from typing import Any, Optional, Sequence

import foothold

__all__ = ["map_frames", "run_frames"]


def _options(config_text: Optional[str], mapper_options: Optional[dict]) -> "foothold.MapperOptions":
    pipeline = foothold.PipelineOptions()
    if config_text is not None:
        pipeline = foothold.parse_pipeline_config(config_text, "config", pipeline).options
    options = foothold.MapperOptions(**(mapper_options or {}))
    options.pipeline = pipeline
    options.validate()
    return options


def _read(path: str, intrinsics: Optional[Sequence[float]], depth_units_per_meter: float):
    k = foothold.PinholeIntrinsics(*intrinsics) if intrinsics is not None else None
    return foothold.read_cloud(path, depth_units_per_meter, k)


def _world_up(path, X_WS, config_text, mapper_options, intrinsics, units):
    return foothold.mapper_world_up(_read(path, intrinsics, units), X_WS,
                                    _options(config_text, mapper_options))


def _analyze(path, X_WS, foot, config_text, mapper_options, up_W, intrinsics, units):
    return foothold.analyze_frame(_read(path, intrinsics, units), X_WS,
                                  foothold.parse_foot(foot), _options(config_text, mapper_options),
                                  up_W)


def _run(path, foot, config_text, intrinsics, units, out):
    options = foothold.PipelineOptions()
    if config_text is not None:
        options = foothold.parse_pipeline_config(config_text, "config", options).options
    sole = foothold.parse_foot(foot)
    text = foothold.run_pipeline(_read(path, intrinsics, units), sole, options).to_json_text(sole)
    if out is None:
        return text
    stem = os.path.splitext(os.path.basename(path))[0]
    target = out.replace("{stem}", stem)
    with open(target, "w") as f:
        f.write(text)
    return target


def map_frames(client: Any, frames: Sequence[str], poses: Sequence["foothold.Pose"], foot: str,
               config_text: Optional[str] = None, mapper_options: Optional[dict] = None,
               intrinsics: Optional[Sequence[float]] = None, depth_units_per_meter: float = 1000.0):
    """The world map of `frames` (cloud paths, in order) at `poses` (X_WS of each): the frames are
    analysed on the cluster, fused in order here. Returns (Mapper, [MapUpdate]): the map of
    ``foothold map FRAMES --foot FOOT`` with the same poses and options."""
    if len(frames) != len(poses):
        raise ValueError(f"frames: {len(frames)} frames for {len(poses)} poses: must be equal")
    if not frames:
        raise ValueError("frames: must not be empty")
    k = list(intrinsics) if intrinsics is not None else None
    # The world's up, from the first frame, on a worker; then every frame with it.
    up = client.submit(_world_up, frames[0], poses[0], config_text, mapper_options, k,
                       depth_units_per_meter, pure=False).result()
    futures = client.map(_analyze, list(frames), list(poses), foot=foot, config_text=config_text,
                         mapper_options=mapper_options, up_W=list(up.up_W), intrinsics=k,
                         units=depth_units_per_meter, pure=False)
    mapper = foothold.Mapper(foothold.parse_foot(foot), _options(config_text, mapper_options))
    mapper.set_up(up)
    # In frame order, each as soon as it and those before it are done.
    updates = [mapper.fuse(f.result()) for f in futures]
    return mapper, updates


def run_frames(client: Any, frames: Sequence[str], foot: str, config_text: Optional[str] = None,
               intrinsics: Optional[Sequence[float]] = None, depth_units_per_meter: float = 1000.0,
               out: Optional[str] = None):
    """The single-frame pipeline on each frame, on the cluster: with `out` (holding {stem}) each
    map file is written by its worker, byte for byte the file of ``foothold run FRAMES --foot FOOT
    --out OUT``, and the paths are returned; without it, the files' texts."""
    if out is not None and "{stem}" not in out:
        raise ValueError(f'out = "{out}": must hold {{stem}} (every frame would write it)')
    k = list(intrinsics) if intrinsics is not None else None
    futures = client.map(_run, list(frames), foot=foot, config_text=config_text, intrinsics=k,
                         units=depth_units_per_meter, out=out, pure=False)
    return [f.result() for f in futures]
