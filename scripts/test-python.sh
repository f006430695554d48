#!/usr/bin/env bash
# The Python package's stage of scripts/test.sh: `pip install .` into a virtual environment
# (build/python-venv/), then pytest on python/tests, which compares the package's numbers with the
# CLI built in build/ (run scripts/build.sh first). numpy, pytest, scipy (map_coordinates, the
# reference for points outside a volume), matplotlib (the examples'
# test), Dask, Zarr and dask.distributed (bccspline.dask and its 2-process cluster test),
# scikit-build-core and pybind11 come from PyPI into the environment. The extension is
# built without build isolation into build/python-wheel/, so a rerun compiles only what changed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
venv="$root/build/python-venv"
python="${BCCSPLINE_PYTHON:-python3}"
export CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"

[ -x "$venv/bin/python" ] || "$python" -m venv "$venv"
"$venv/bin/python" -m pip install -q --disable-pip-version-check \
  "scikit-build-core>=0.10" "pybind11>=2.12" "numpy>=1.21" "pytest>=7" "matplotlib>=3.5" "scipy>=1.6" \
  "dask[array]>=2024.1" "zarr>=3" "distributed>=2024.1"
"$venv/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation \
  -C build-dir="$root/build/python-wheel/{wheel_tag}" "$root"
cd "$root/python/tests"
BCCSPLINE_CLI="$root/build/host/bccspline" "$venv/bin/python" -m pytest -q -p no:cacheprovider "$@"
