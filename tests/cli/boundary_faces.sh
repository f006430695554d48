#!/usr/bin/env bash
# reconstruct --prefilter quasi --boundary extrapolate reproduces a cubic up to the volume's
# faces: a CC volume (raw float32, 6×7×5, spacing 1, origin 0) of a cubic through cc3 (order 4),
# at points on faces, edges and corners and inside, by the table method, the exact method and in
# precise mode; under the default mirror the same points miss it.
# usage: boundary_faces.sh BCCSPLINE WORKDIR
set -u
cli=$1
dir=$2
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$dir"
raw="$dir/cubic_6x7x5.raw"
expected=$(python3 - "$raw" <<'PY'
import struct, sys
nx, ny, nz = 6, 7, 5
f = lambda x, y, z: 0.02 * x**3 - 0.05 * x * y * z + 0.1 * y**2 - 0.3 * z + 0.01 * y**2 * z + 1
v = [f(i, j, k) for k in range(nz) for j in range(ny) for i in range(nx)]
open(sys.argv[1], "wb").write(struct.pack("<%df" % len(v), *v))
for p in [(0, 0, 0), (5, 6, 4), (0, 2.5, 1.25), (5, 3.75, 0.5), (1.5, 0, 4), (2.25, 6, 0), (2.5, 3.5, 2.5)]:
    print("%g,%g,%g %.9g" % (p + (f(*p),)))
PY
) || fail "could not write the volume"
points=$(awk '{print $1}' <<<"$expected")
check() {  # check TOLERANCE [options]: every point within TOLERANCE of the cubic
  local tolerance=$1
  shift
  # shellcheck disable=SC2086
  out=$("$cli" reconstruct --volume "$raw" --dims 6,7,5 --type float32 --filter cc3 --prefilter quasi "$@" $points) ||
    fail "reconstruct $* failed"
  paste <(awk '{print $4}' <<<"$out") <(awk '{print $2}' <<<"$expected") |
    awk -v t="$tolerance" '{ d = $1 - $2; if (d < 0) d = -d; if (d > t) bad = 1 } END { exit bad }'
}
check 1e-4 --boundary extrapolate --method exact || fail "the exact method misses the cubic:
$out
expected:
$expected"
check 2e-3 --boundary extrapolate --method table || fail "the table method misses the cubic:
$out"
check 1e-6 --boundary extrapolate --precise || fail "the precise mode misses the cubic:
$out"
if check 1e-2 --method exact; then fail "under the mirror the cubic was met on the faces (the check cannot fail)"; fi
echo "ok: extrapolated quasi-interpolation reproduces the cubic on the faces"
