"""Fixtures of the Python tests: one Context for the session, and the CLI (build/host/bccspline)
whose numbers the package must reproduce.

The CLI is found at $BCCSPLINE_CLI (scripts/test.sh sets it, and then a missing program is an
error) or at build/host/bccspline of the repository; without either, the tests that compare
with it are skipped.
"""

import os
import pathlib
import subprocess

import numpy as np
import pytest

import bccspline

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def context():
    return bccspline.Context()


@pytest.fixture(scope="session")
def cli_path():
    given = os.environ.get("BCCSPLINE_CLI")
    if given:
        if not os.access(given, os.X_OK):
            pytest.fail(f"BCCSPLINE_CLI={given} is not an executable")
        return given
    built = REPOSITORY / "build" / "host" / "bccspline"
    if not built.exists():
        pytest.skip("the CLI is not built (build/host/bccspline) and BCCSPLINE_CLI is not set")
    return str(built)


@pytest.fixture(scope="session")
def cli(cli_path):
    """Runs the CLI with the arguments, returns its stdout; fails the test on a non-zero exit."""

    def run(*args):
        done = subprocess.run([cli_path, *map(str, args)], capture_output=True, text=True)
        if done.returncode != 0:
            pytest.fail(f"bccspline {' '.join(map(str, args))} failed: {done.stderr}")
        return done.stdout

    return run


def point_arguments(points):
    """Points as the CLI's x,y,z operands, each float32 coordinate written so that it reads back
    as the same float32 (repr of np.float32 is the shortest such text)."""
    return [",".join(repr(float(np.float32(c))) for c in p) for p in points]


def cli_values(stdout):
    """The last column of the CLI's "x y z value" lines."""
    return np.array([float(line.split()[-1]) for line in stdout.splitlines()], dtype=np.float64)


@pytest.fixture
def points():
    """A fixed set of points inside [−1, 1]³, with a lattice point and the origin among them."""
    rng = np.random.default_rng(15)
    p = rng.uniform(-0.9, 0.9, size=(40, 3)).astype(np.float32)
    p[0] = (0.0, 0.0, 0.0)
    p[1] = (0.125, -0.25, 0.5)
    return p
