"""Shared fixtures of the foothold Python tests (run by ctest: tests/python/CMakeLists.txt).

Real sensor clouds follow tests/support/test_data.h: they are read from $FOOTHOLD_REAL_DATA,
else from the folder the build was configured with ($FOOTHOLD_DEFAULT_REAL_DATA, normally
../shared/data/real); a test that needs a missing file skips with a message, or fails when
FOOTHOLD_REQUIRE_REAL_DATA=1.
"""

import os
import pathlib
import subprocess

import pytest


def _real_data_dir():
    folder = os.environ.get("FOOTHOLD_REAL_DATA") or os.environ.get("FOOTHOLD_DEFAULT_REAL_DATA")
    if folder and pathlib.Path(folder).is_dir():
        return pathlib.Path(folder).resolve()
    return None


@pytest.fixture
def real_data():
    """real_data(name) -> the path of a real cloud, or skip (fail in CI) when it is missing."""

    def find(name):
        folder = _real_data_dir()
        path = folder / name if folder else None
        if path is None or not path.exists():
            message = f"real data file {name} not found: set FOOTHOLD_REAL_DATA or add ../shared/data/real"
            if os.environ.get("FOOTHOLD_REQUIRE_REAL_DATA") == "1":
                pytest.fail(f"real data file {name} is missing (FOOTHOLD_REQUIRE_REAL_DATA=1)")
            pytest.skip(message)
        return path

    return find


@pytest.fixture
def cli():
    """The path of the built foothold CLI; skips when the build has none (FOOTHOLD_BUILD_CLI=OFF)."""
    path = os.environ.get("FOOTHOLD_CLI_PATH")
    if not path:
        pytest.skip("the foothold CLI is not built (ctest sets FOOTHOLD_CLI_PATH when it is)")
    if not pathlib.Path(path).exists():
        pytest.fail(f"FOOTHOLD_CLI_PATH={path} does not exist")
    return path



@pytest.fixture(scope="session")
def make_walk(tmp_path_factory):
    """make_walk(n) -> (cli, folder, frames): `foothold scene --walk n` at 320 x 240 in a fresh
    folder (frame-*.pcd in the sensor frame, trajectory.txt, truth.json); skips without the CLI."""

    def make(frames):
        path = os.environ.get("FOOTHOLD_CLI_PATH")
        if not path:
            pytest.skip("the foothold CLI is not built")
        folder = tmp_path_factory.mktemp(f"walk{frames}")
        subprocess.run([path, "scene", "--walk", str(frames), "--width", "320", "--height", "240",
                        "--out", str(folder)], check=True, capture_output=True)
        return path, folder, sorted(str(p) for p in folder.glob("frame-*.pcd"))

    return make
