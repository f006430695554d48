#!/usr/bin/env bash
# The wheel's stage of scripts/test.sh: builds the repaired wheel (scripts/build-wheel.sh), then
# installs it into a fresh virtual environment (build/wheel-test-venv/, made anew each run) with
# the tests' own packages (pytest, scipy, matplotlib; not Dask: its tests are skipped here) and
# runs the Python tests against it from outside the source tree, so that the package imported is
# the installed one. Before the tests, the installed extension must resolve every library it
# links from the wheel itself (bccspline.libs/) or from what the manylinux policy takes every
# system to have (the C and C++ runtimes, zlib), apart from the system's OpenCL ICD loader; and,
# as root, a short session must run with the build's other libraries hidden.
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

# The libraries the manylinux policy takes every system to have (the C and C++ runtimes, zlib),
# and the system's OpenCL ICD loader.
system_library() {
  case "$1" in
    libc.so.* | libm.so.* | libstdc++.so.* | libgcc_s.so.* | libpthread.so.* | libdl.so.* | librt.so.* | \
    libz.so.1 | libOpenCL.so.1) return 0 ;;
  esac
  return 1
}

# Where the installed extension's libraries come from.
core=$("$venv/bin/python" -c "import bccspline._core as c; print(c.__file__)")
case "$core" in
  "$venv"/*) ;;
  *) echo "test-wheel.sh: bccspline imported from $core, not from $venv" >&2; exit 1 ;;
esac
foreign=$(ldd "$core" | awk '$2 == "=>" { print $1, $3 }' | while read -r name path; do
  system_library "$name" || case "$path" in */bccspline.libs/*) ;; *) echo "$name => $path" ;; esac
done)
if [ -n "$foreign" ]; then
  echo "test-wheel.sh: the installed extension links libraries from outside the wheel:" >&2
  echo "$foreign" >&2
  exit 1
fi
echo "bccspline wheel: $(basename "$wheel") installed; its extension links from the wheel:" \
  $(ldd "$core" | awk '$3 ~ /bccspline[.]libs/ { print $1 }')

# A machine without the build's libraries: where a mount namespace can be made (as root, as CI
# runs), each library that the unrepaired extension takes from this system beyond the above is
# hidden (/dev/null mounted over it, inside the namespace only) while a short session runs.
raw=$(mktemp -d)
trap 'rm -rf "$raw"' EXIT
"$venv/bin/python" -m zipfile -e "$root"/build/wheel-raw/bccspline-*.whl "$raw"
hidden=$(ldd "$raw"/bccspline/_core*.so | awk '$2 == "=>" { print $1, $3 }' | while read -r name path; do
  system_library "$name" || readlink -f "$path"
done)
if [ -z "$hidden" ] || ! unshare -m mount --bind /dev/null "${hidden%%$'\n'*}" 2>/dev/null; then
  echo "bccspline wheel: no mount namespace here (not root?): the session without the build's libraries is skipped"
else
  echo "bccspline wheel: a session with these hidden:" $hidden
  # shellcheck disable=SC2016
  unshare -m bash -c 'set -e; for f in $1; do mount --bind /dev/null "$f"; done; shift; exec "$@"' _ "$hidden" \
    "$venv/bin/python" -c '
import os, sys, tempfile
import bccspline
context = bccspline.Context()
volume = bccspline.sample_signal("ml", "bcc", 16, context=context)
value = bccspline.Reconstructor(context, "bcc3", volume).values([[0.1, 0.2, 0.3]])[0]
image = bccspline.render(context, volume, "bcc1", size=(32, 24))
with tempfile.TemporaryDirectory() as folder:
    bccspline.write_image(os.path.join(folder, "i.png"), image)
    assert bccspline.read_image(os.path.join(folder, "i.png")).shape == (24, 32, 4)
print(f"bccspline wheel: on {context.device.name}, f~(0.1, 0.2, 0.3) = {value:.6f}; a 32x24 render written and read")
'
fi

cd "$root/python/tests"
BCCSPLINE_CLI="${BCCSPLINE_CLI:-$root/build/host/bccspline}" "$venv/bin/python" -m pytest -q -p no:cacheprovider "$@"
