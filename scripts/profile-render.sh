#!/usr/bin/env bash
# Where a ray-cast frame's time goes: runs the bench's rows of one brain frame under `perf record`
# (Linux perf, sampling at 999 Hz) and splits the time the ray caster's kernel took by the
# functions PoCL compiled it into (docs/benchmarks.md, "Where a frame's time goes").
#
# usage: scripts/profile-render.sh ROW [ROW ...]     e.g. render-brain/cc1/dvr
#
# PoCL names each kernel's shared object after the kernel (raycast_dvr.so, raycast_iso.so) and
# keeps the functions the kernel calls that it did not inline, so the samples in that object
# fall into:
#   reconstruction  value_at, value_gradient_at, gradient_volume_at, gradient_at and the
#                   reconstruction functions they call
#   skipping        skip_state and the block walk (walk_place, walk_to, walk_state)
#   ray set-up      begin_ray, camera_ray, clip_ray
#   the march       the kernel's own body (_pocl_kernel_raycast_*_workgroup): positions, the
#                   transfer function, the shading and the compositing, inlined into it
# A name PoCL chose otherwise is listed under "other" with its own share, not dropped.
# The row alone is run (--only ROW$), with its warm-up and profile frames (bench/render_rows.cpp):
# the split is over those three frames, the timed one among them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bench="$root/build/bench/bccspline-bench"
[ "$#" -ge 1 ] || { echo "usage: $0 ROW [ROW ...]" >&2; exit 2; }
command -v perf >/dev/null || { echo "profile-render: needs Linux perf (Debian: linux-perf)" >&2; exit 1; }
[ -x "$bench" ] || { echo "profile-render: no $bench (run scripts/build.sh first)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for row in "$@"; do
  perf record -q -F 999 -o "$work/perf.data" "$bench" --only "$row\$" --json "$work/row.json" >/dev/null 2>"$work/err" ||
    { cat "$work/err" >&2; exit 1; }
  perf report -i "$work/perf.data" --sort dso,sym --stdio 2>/dev/null |
    python3 -c '
import re, sys
row = sys.argv[1]
groups = {"reconstruction": 0.0, "skipping": 0.0, "ray set-up": 0.0, "the march": 0.0}
other = {}
total = 0.0
for line in sys.stdin:
    m = re.match(r"\s*([0-9.]+)%\s+(\S+)\s+\[\.\]\s+(\S+)", line)
    if not m or not re.fullmatch(r"raycast_(dvr|iso)\.so", m.group(2)):
        continue
    share, sym = float(m.group(1)), m.group(3)
    total += share
    if sym.startswith("_pocl_kernel_raycast_"):
        groups["the march"] += share
    elif sym in ("skip_state", "walk_place", "walk_to", "walk_state", "last_sample_before"):
        groups["skipping"] += share
    elif sym in ("begin_ray", "camera_ray", "clip_ray", "tile_pixel", "jitter_fraction"):
        groups["ray set-up"] += share
    elif re.search(r"value|gradient|reconstruct|pointfold|exact|table_lookup|ranked", sym):
        groups["reconstruction"] += share
    else:
        other[sym] = other.get(sym, 0.0) + share
if total == 0:
    sys.exit(f"profile-render: no samples in the ray caster for {row}")
parts = [f"{name} {100 * v / total:.0f} %" for name, v in groups.items()]
parts += [f"{sym} {100 * v / total:.0f} %" for sym, v in sorted(other.items(), key=lambda kv: -kv[1])]
print(f"{row}: " + ", ".join(parts))
' "$row"
done
