#!/usr/bin/env bash
# The wheel's stage of scripts/test.sh: builds the repaired wheel (scripts/build-wheel.sh), then
# installs it into a fresh virtual environment (build/wheel-test-venv/, made anew each run) with
# the tests' own packages (pytest, scipy, matplotlib; not Dask: its tests are skipped here) and
# runs the Python tests against it from outside the source tree, so that the package imported is
# the installed one. Before the tests, the installed extension must resolve every library it
# links from the wheel itself (bccspline.libs/) or from what the manylinux policy takes every
# system to have (the C and C++ runtimes, zlib), apart from the system's OpenCL ICD loader.
# Arguments go to pytest (e.g. -k or a test file).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
python="${BCCSPLINE_PYTHON:-python3}"
wheelhouse="$root/build/wheelhouse"
venv="$root/build/wheel-test-venv"

bash "$root/scripts/build-wheel.sh" "$wheelhouse"
wheel=$(ls "$wheelhouse"/bccspline-*.whl)

rm -rf "$venv"
"$python" -m venv "$venv"
"$venv/bin/python" -m pip install -q --disable-pip-version-check "$wheel" "pytest>=7" "scipy>=1.6" "matplotlib>=3.5"

# Where the installed extension's libraries come from.
core=$("$venv/bin/python" -c "import bccspline._core as c; print(c.__file__)")
case "$core" in
  "$venv"/*) ;;
  *) echo "test-wheel.sh: bccspline imported from $core, not from $venv" >&2; exit 1 ;;
esac
foreign=$(ldd "$core" | awk '$2 == "=>" { print $1, $3 }' | while read -r name path; do
  case "$name" in
    libc.so.* | libm.so.* | libstdc++.so.* | libgcc_s.so.* | libpthread.so.* | libdl.so.* | librt.so.* | libz.so.1 | \
    libOpenCL.so.1) ;;
    *) case "$path" in */bccspline.libs/*) ;; *) echo "$name => $path" ;; esac ;;
  esac
done)
if [ -n "$foreign" ]; then
  echo "test-wheel.sh: the installed extension links libraries from outside the wheel:" >&2
  echo "$foreign" >&2
  exit 1
fi
echo "bccspline wheel: $(basename "$wheel") installed; its extension links from the wheel:" \
  $(ldd "$core" | awk '$3 ~ /bccspline[.]libs/ { print $1 }')

cd "$root/python/tests"
BCCSPLINE_CLI="${BCCSPLINE_CLI:-$root/build/host/bccspline}" "$venv/bin/python" -m pytest -q -p no:cacheprovider "$@"
