#!/usr/bin/env bash
# Builds the Python package's wheel and makes it installable on other Linux machines:
#   1. `pip wheel .` in build/python-venv/ (the environment of scripts/test-python.sh, made here
#      when missing), in the same build folder as its `pip install .`, so after that stage only
#      the packing is new. The extension is built without OpenImageIO
#      (BCCSPLINE_WITH_IMAGE_IO=OFF in pyproject.toml: PNG and EXR files are handled in Python).
#   2. `auditwheel repair` (auditwheel and patchelf from PyPI, into build/wheel-tools-venv/):
#      clFFT, teem, niftilib, zlib and what they link are copied into the wheel (bccspline.libs/)
#      and the extension's RUNPATH points there; the tag becomes the manylinux tag of the oldest
#      glibc whose symbols the extension and those libraries use. libOpenCL.so.1 stays out
#      (--exclude): the OpenCL ICD loader must be the system's, which finds the system's drivers
#      (PoCL and the rest) through /etc/OpenCL/vendors.
#   3. `auditwheel show` on the result: the script fails unless the tag is a manylinux one and
#      libOpenCL.so.1 the only library taken from the system beyond that policy's.
# The repaired wheel is written to OUT_DIR (default build/wheelhouse/), the only .whl there.
# scripts/test-wheel.sh installs it into a fresh environment and runs the Python tests.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out="${1:-$root/build/wheelhouse}"
venv="$root/build/python-venv"
tools="$root/build/wheel-tools-venv"
python="${BCCSPLINE_PYTHON:-python3}"
export CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"
pip_quiet=(-q --disable-pip-version-check)

[ -x "$venv/bin/python" ] || "$python" -m venv "$venv"
"$venv/bin/python" -m pip install "${pip_quiet[@]}" "scikit-build-core>=0.10" "pybind11>=2.12" "numpy>=1.21"
[ -x "$tools/bin/python" ] || "$python" -m venv "$tools"
"$tools/bin/python" -m pip install "${pip_quiet[@]}" "auditwheel>=6" "patchelf>=0.17"

raw="$root/build/wheel-raw"
rm -rf "$raw" "$out"
mkdir -p "$raw" "$out"
"$venv/bin/python" -m pip wheel "${pip_quiet[@]}" --no-deps --no-build-isolation \
  -C build-dir="$root/build/python-wheel/{wheel_tag}" -w "$raw" "$root"
wheel=$(ls "$raw"/bccspline-*.whl)

# patchelf from the tools environment (auditwheel looks for it on PATH).
PATH="$tools/bin:$PATH" "$tools/bin/auditwheel" repair --exclude libOpenCL.so.1 -w "$out" "$wheel"
repaired=$(ls "$out"/bccspline-*.whl)

# auditwheel show knows nothing of --exclude, so it calls the wheel plain linux_x86_64 for the
# loader alone: the check is that the loader is the only library from outside the wheel and the
# manylinux policy (external_libs) and that the tag is the one its symbol versions allow (sym_tag).
"$tools/bin/auditwheel" show "$repaired"
"$tools/bin/auditwheel" show --json "$repaired" | "$tools/bin/python" -c '
import json, sys
shown, name = json.load(sys.stdin), sys.argv[1]
external, tag = sorted(shown["external_libs"]), shown["sym_tag"]
print(f"auditwheel show: symbol versions allow {tag}; libraries from outside the wheel and the policy: {external}")
if external != ["libOpenCL.so.1"] or not tag.startswith("manylinux") or f"-{tag}.whl" not in name:
    sys.exit(f"build-wheel.sh: {name} is not a manylinux wheel that needs only the system OpenCL loader")
' "$(basename "$repaired")"
echo "bccspline wheel: $repaired"
