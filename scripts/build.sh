#!/usr/bin/env bash
# Configures and builds bccspline (Release) into build/ after installing what is missing (and
# python-flint into build/exact-venv/, the Python of the ctest exact.generator).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
# scripts/exact's checks (the ctest exact.generator) need python-flint for bcc3 (exact polynomial
# arithmetic): a virtual environment for them, build/exact-venv/, given to CMake as its Python.
venv="$root/build/exact-venv"
python_args=()
[ -x "$venv/bin/python" ] || python3 -m venv "$venv" || true
if [ -x "$venv/bin/python" ]; then
  "$venv/bin/python" -c "import flint" 2>/dev/null ||
    "$venv/bin/python" -m pip install -q --disable-pip-version-check "python-flint>=0.9" ||
    echo "bccspline: could not install python-flint into $venv (exact.generator will fail on bcc3)" >&2
  python_args=(-DPython3_EXECUTABLE="$venv/bin/python")
fi
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release "${python_args[@]}" >/dev/null
cmake --build "$root/build" -j"$(nproc)"
