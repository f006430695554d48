#!/usr/bin/env bash
# Memory: `info` reads piece by piece, and running out of memory says how much, for what.
# usage: memory.sh CASE BCCSPLINE
#   info_raw_sparse   info on a 2 GiB raw file (sparse: zeros) under a 600 MB address-space
#                     limit prints the exact figures (the whole volume as float would be 8 GiB)
#   info_nrrd_sparse  the same for a 2 GiB NRRD file (header, then sparse zeros)
#   out_of_memory     reconstruct at resolution 512 (1055 MiB of samples) under a 1 GB limit fails
#                     with one line
#                     naming the size and what it was for, not std::bad_alloc
#   render_bands      a 4096² render in one band of 4096 rows does not fit a 1.5 GB limit: it is
#                     refused before any work with one line saying how much it needs (and
#                     writes nothing); in bands of 64 rows the same frame's memory fits
#   out_of_memory_render  render at resolution 512 under the same limit: one line with the size
#                     and the step it was at, where the allocation has no message of its own
#   driver_out_of_memory  a small reconstruct under a limit too small for the OpenCL driver to
#                     start: one line that says memory was short, not that no driver is installed
set -u
case_name=$1
cli=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# The program and its libraries (OpenImageIO, OpenCL) take about 400 MB of address space.
limit=600000

case $case_name in
  info_raw_sparse)
    truncate -s 2G "$dir/big.raw"
    out=$( (ulimit -v $limit; exec "$cli" info "$dir/big.raw" --dims 2048,1024,1024 --type uint8) 2>"$dir/err") ||
      fail "info failed: $(cat "$dir/err")"
    expected="file: $dir/big.raw
lattice: cc
dims: 2048 1024 1024
spacing: 1
origin: 0 0 0
samples: 2147483648
min: 0
max: 0
mean: 0"
    [ "$out" = "$expected" ] || fail "info printed:
$out"
    ;;
  info_nrrd_sparse)
    # 1024×1024×512 floats, as write_volume lays them out.
    printf 'NRRD0004\ntype: float\ndimension: 3\nsizes: 1024 1024 512\nendian: little\nencoding: raw\nbccspline_lattice:=cc\nbccspline_spacing:=0.5\nbccspline_origin:=1 2 3\n\n' >"$dir/big.nrrd"
    truncate -s $(( $(stat -c %s "$dir/big.nrrd") + 2147483648 )) "$dir/big.nrrd"
    out=$( (ulimit -v $limit; exec "$cli" info "$dir/big.nrrd") 2>"$dir/err") || fail "info failed: $(cat "$dir/err")"
    expected="file: $dir/big.nrrd
lattice: cc
dims: 1024 1024 512
spacing: 0.5
origin: 1 2 3
samples: 536870912
min: 0
max: 0
mean: 0"
    [ "$out" = "$expected" ] || fail "info printed:
$out"
    ;;
  out_of_memory)
    if (ulimit -v 1000000; exec "$cli" reconstruct --signal ml --resolution 512 --filter bcc1 0,0,0) >"$dir/out" 2>"$dir/err"; then
      fail "reconstruct succeeded under the limit"
    fi
    grep -q -E "^bccspline reconstruct: error: cannot allocate [0-9]+ MiB for the samples of ml \(517³×2 floats\)" "$dir/err" ||
      fail "stderr: $(cat "$dir/err")"
    [ "$(wc -l <"$dir/err")" -eq 1 ] || fail "more than one line: $(cat "$dir/err")"
    [ -s "$dir/out" ] && fail "stdout: $(cat "$dir/out")"
    ;;
  render_bands)
    cd "$dir" || exit 1
    render=(render --signal ml --resolution 8 --filter bcc1 --size 4096 --quiet -o x.png --error-image e.png)
    # A small render takes about 1.2 GB of address space (OpenCL's threads and compiler).
    if (ulimit -v 1500000; exec "$cli" "${render[@]}" --band-rows 4096) >out 2>err; then
      fail "a render in one 4096-row band succeeded under the limit"
    fi
    grep -q -E "^bccspline render: error: a 4096x4096 render needs about [0-9]+ MiB \([0-9]+ MiB for a band of 4096 rows, 64 MiB for the angular errors\), more than can be allocated" err ||
      fail "stderr: $(cat err)"
    [ "$(wc -l <err)" -eq 1 ] || fail "more than one line: $(cat err)"
    [ -s out ] && fail "stdout: $(cat out)"
    rm out err
    [ -z "$(ls -A)" ] || fail "files left: $(ls -A)"
    # Bands of 64 rows need about 42 MiB: the check passes (the frame itself, minutes on a CPU,
    # is not rendered here: --step 1e-6 is refused by the ray caster, after the check).
    if (ulimit -v 1500000; exec "$cli" "${render[@]}" --band-rows 64 --step 1e-6) >out 2>err; then
      fail "the render with --step 1e-6 succeeded"
    fi
    grep -q "samples per ray" err || fail "bands of 64 rows: stderr: $(cat err)"
    ;;
  out_of_memory_render)
    # A std::bad_alloc from an allocation without a message of its own: its size, and the step.
    if (ulimit -v 1000000; exec "$cli" render --signal ml --resolution 512 --filter bcc1 --quiet -o "$dir/x.png") >"$dir/out" 2>"$dir/err"; then
      fail "render succeeded under the limit"
    fi
    grep -q -E "^bccspline render: error: cannot allocate [0-9]+ [KM]iB (for|while) [a-z].*: out of memory$" "$dir/err" ||
      fail "stderr: $(cat "$dir/err")"
    [ "$(wc -l <"$dir/err")" -eq 1 ] || fail "more than one line: $(cat "$dir/err")"
    [ -s "$dir/out" ] && fail "stdout: $(cat "$dir/out")"
    ;;
  driver_out_of_memory)
    # About 460 MB of address space start the program; PoCL's compiler needs more than 540.
    if (ulimit -v 540000; exec "$cli" reconstruct --signal ml --resolution 8 --filter cc1 0,0,0) >"$dir/out" 2>"$dir/err"; then
      fail "reconstruct succeeded under the limit"
    fi
    grep -q -E "^bccspline reconstruct: error: .*(address-space limit of [0-9]+ MiB|ran out of memory|out of memory)" "$dir/err" ||
      fail "stderr: $(cat "$dir/err")"
    grep -q "is an ICD such as" "$dir/err" && fail "says no driver is installed: $(cat "$dir/err")"
    [ "$(wc -l <"$dir/err")" -eq 1 ] || fail "more than one line: $(cat "$dir/err")"
    [ -s "$dir/out" ] && fail "stdout: $(cat "$dir/out")"
    ;;
  *)
    echo "unknown case $case_name"; exit 2 ;;
esac
echo "ok: $case_name"
