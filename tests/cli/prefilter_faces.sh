#!/usr/bin/env bash
# reconstruct --prefilter interp meets every sample, on the faces, edges and corners of the
# volume too: a small random CC volume (raw float32, 6×7×5, spacing 1, origin 0) through cc3,
# compared with the samples themselves at a corner, an edge, a face and the far corner; without
# the prefilter cc3 smooths them.
# usage: prefilter_faces.sh BCCSPLINE WORKDIR
set -u
cli=$1
dir=$2
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$dir"
raw="$dir/random_6x7x5.raw"
# The samples, and the points with their expected values (x fastest, then y, then z).
expected=$(python3 - "$raw" <<'PY'
import random, struct, sys
random.seed(5)
nx, ny, nz = 6, 7, 5
v = [random.random() for _ in range(nx * ny * nz)]
open(sys.argv[1], "wb").write(struct.pack("<%df" % len(v), *v))
for (i, j, k) in [(0, 0, 0), (5, 0, 2), (3, 6, 4), (0, 3, 2), (5, 6, 4)]:
    print("%d,%d,%d %.9g" % (i, j, k, v[(k * ny + j) * nx + i]))
PY
) || fail "could not write the volume"
points=$(awk '{print $1}' <<<"$expected")
check() {  # check TOLERANCE [options]: every point within TOLERANCE of its sample
  local tolerance=$1
  shift
  # shellcheck disable=SC2086
  out=$("$cli" reconstruct --volume "$raw" --dims 6,7,5 --type float32 --filter cc3 "$@" $points) ||
    fail "reconstruct $* failed"
  paste <(awk '{print $4}' <<<"$out") <(awk '{print $2}' <<<"$expected") |
    awk -v t="$tolerance" '{ d = $1 - $2; if (d < 0) d = -d; if (d > t) bad = 1 } END { exit bad }'
}
check 1e-5 --prefilter interp || fail "interpolation misses a sample on the faces:
$out
expected:
$expected"
check 1e-5 --prefilter interp --method exact || fail "exact interpolation misses a sample:
$out"
if check 1e-2; then fail "without the prefilter cc3 met the samples (the check cannot fail)"; fi
echo "ok: interpolation meets the samples on the faces"
