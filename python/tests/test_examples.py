"""The two examples run as a user runs them (smaller, to keep the suite short) and write their
images."""

import subprocess
import sys

import numpy as np

import bccspline

from conftest import REPOSITORY


def run_example(name, *args):
    done = subprocess.run([sys.executable, str(REPOSITORY / "examples" / name), *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_convergence_example(tmp_path):
    out = tmp_path / "convergence.png"
    printed = run_example("convergence.py", "-o", str(out), "--points", "2000", "--resolutions", "8,16")
    assert "cc3   cc resolution   20:     8000 samples" in printed
    image = bccspline.read_image(out)
    assert image.ndim == 3 and image.shape[0] > 100 and np.std(image[..., :3]) > 0.05


def test_brain_example(tmp_path):
    out = tmp_path / "brain.png"
    printed = run_example("brain.py", "-o", str(out), "--size", "64")
    assert "Volume(bcc 90x108x90x2, spacing=2" in printed
    image = bccspline.read_image(out)
    assert image.ndim == 3 and np.std(image[..., :3]) > 0.05
