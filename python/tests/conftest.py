"""Shared fixtures: the command line of the same build, to compare with.

The module is imported from PYTHONPATH (build/python); the programs are the
ones ctest names (MICRO3D_BINARY, MICRO3D_RENDER_BINARY), else the build
tree's beside the module (build/app/micro3d, build/render/micro3d-render).
"""
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

import micro3d

ROOT = pathlib.Path(__file__).resolve().parents[2]
CONFIGS = ROOT / "configs"
KITING = CONFIGS / "controllers" / "kiting.yaml"
BUILD = pathlib.Path(micro3d.__file__).resolve().parent.parent


def program(variable, *relative):
    given = os.environ.get(variable)
    return pathlib.Path(given) if given else BUILD.joinpath(*relative)


class Cli:
    """Runs `micro3d` and returns the completed process."""

    def __init__(self, path):
        self.path = path

    def __call__(self, *args):
        return subprocess.run([str(self.path), *map(str, args)], capture_output=True, text=True)

    def ok(self, *args):
        r = self(*args)
        assert r.returncode == 0, r.stderr
        return r.stdout

    def error(self, *args):
        """The one-line message of a bad input (exit 2), without 'micro3d: '."""
        r = self(*args)
        assert r.returncode == 2, (r.returncode, r.stderr)
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1, r.stderr
        assert lines[0].startswith("micro3d: ")
        return lines[0][len("micro3d: "):]


@pytest.fixture(scope="session")
def cli():
    path = program("MICRO3D_BINARY", "app", "micro3d")
    if not path.exists():
        pytest.fail(f"{path}: build the micro3d program first (ninja -C build micro3d)")
    return Cli(path)


@pytest.fixture(scope="session")
def renderer():
    path = program("MICRO3D_RENDER_BINARY", "render", "micro3d-render")
    if not path.exists():
        pytest.skip(f"{path} is not built (ninja -C build micro3d-render)")
    return path


@pytest.fixture()
def broken_configs(tmp_path):
    """A copy of configs/ whose units.yaml has a key the loader refuses."""
    copy = tmp_path / "configs"
    shutil.copytree(CONFIGS, copy)
    units = copy / "units.yaml"
    text = units.read_text()
    units.write_text(text.replace("    hp: 80", "    hpp: 80", 1))
    return copy


def random_chromosomes(count, bits=226, seed=5):
    return np.random.default_rng(seed).integers(0, 2, size=(count, bits), dtype=np.uint8)


def as_strings(array):
    return ["".join("1" if b else "0" for b in row) for row in array]
