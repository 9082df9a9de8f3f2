"""Shared fixtures of the puma560 Python tests (run by ctest: python/CMakeLists.txt sets
PYTHONPATH to the build tree's package and PUMA_CLI to the `puma` program of the same build)."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

import puma560

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
MODEL_FILE = SOURCE_DIR / "lib" / "puma560" / "model" / "puma560_akb.json"


@pytest.fixture(scope="session")
def model():
    return puma560.Model.default()


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def puma_cli():
    """Runs the `puma` command of this build: puma_cli("ik", "--pose", ...) -> CompletedProcess."""
    program = os.environ.get("PUMA_CLI", str(SOURCE_DIR / "build" / "bin" / "puma"))
    if not os.access(program, os.X_OK):
        pytest.fail(f"the puma program {program} is not built (set PUMA_CLI)")

    def run(*args, check=True):
        r = subprocess.run([program, *map(str, args)], capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError(f"puma {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}")
        return r

    return run


@pytest.fixture()
def rng():
    return np.random.default_rng(20261224)


def random_configurations(rng, n, model):
    """n configurations uniform inside the joint limits."""
    lo, hi = model.lower_limits_rad, model.upper_limits_rad
    return lo + (hi - lo) * rng.random((n, 6))
