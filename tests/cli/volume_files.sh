#!/usr/bin/env bash
# Command-line tests of volume files (bccspline info / convert), each in a scratch folder.
# usage: volume_files.sh CASE BCCSPLINE
#   info_raw          exact `info` output for a small big-endian uint16 raw file
#   convert_roundtrip raw -> NRRD -> info gives the same figures
#   no_partial_input  a convert whose input is bad creates no output file
#   no_partial_rename a convert onto a folder fails and leaves no temporary file
#   no_partial_write  a convert that runs out of file size (ulimit -f) mid-write leaves the old
#                     target untouched and no temporary file
#   onto_input        convert and downsample refuse an output that is their input (the same
#                     path, another spelling of it, a symbolic or a hard link), leaving it intact
#   output_name       an output not named .nrrd is refused before anything is read or written
#   fifo_inputs       a FIFO without a writer, given as a volume or as render's --transfer, is
#                     refused at once (opening it would wait for a writer forever)
set -u
case_name=$1
cli=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; ls -la "$dir"; exit 1; }

# Eight uint16 values 0, 1000, ..., 7000, big-endian (octal escapes for printf).
write_raw() {
  local i v
  : >"$1"
  for i in 0 1 2 3 4 5 6 7; do
    v=$((i * 1000))
    printf "\\$(printf '%03o' $((v >> 8)))\\$(printf '%03o' $((v & 255)))" >>"$1"
  done
}

# Lists the folder's entries, hidden ones included, one per line, sorted.
entries() { (cd "$dir" && ls -A | sort); }

case $case_name in
  info_raw)
    write_raw "$dir/v.raw"
    out=$("$cli" info "$dir/v.raw" --dims 2,2,2 --type uint16 --endian big --spacing 0.5) || fail "info failed"
    expected="file: $dir/v.raw
lattice: cc
dims: 2 2 2
spacing: 0.5
origin: 0 0 0
samples: 8
min: 0
max: 7000
mean: 3500"
    [ "$out" = "$expected" ] || fail "info printed:
$out
expected:
$expected"
    ;;
  convert_roundtrip)
    write_raw "$dir/v.raw"
    "$cli" convert "$dir/v.raw" --dims 2,2,2 --type uint16 --endian big --spacing 0.5 -o "$dir/v.nrrd" || fail "convert failed"
    a=$("$cli" info "$dir/v.raw" --dims 2,2,2 --type uint16 --endian big --spacing 0.5 | tail -n +2)
    b=$("$cli" info "$dir/v.nrrd" | tail -n +2)
    [ -n "$a" ] && [ "$a" = "$b" ] || fail "raw and NRRD differ:
$a
---
$b"
    [ "$(entries)" = "$(printf 'v.nrrd\nv.raw')" ] || fail "unexpected files: $(entries)"
    ;;
  no_partial_input)
    write_raw "$dir/v.raw"
    if "$cli" convert "$dir/v.raw" --dims 3,3,3 --type uint16 -o "$dir/out.nrrd" 2>"$dir/err"; then fail "convert succeeded"; fi
    grep -q "does not match 3×3×3 voxels of 2 bytes = 54 bytes" "$dir/err" || fail "stderr: $(cat "$dir/err")"
    rm "$dir/err"
    [ "$(entries)" = "v.raw" ] || fail "files left: $(entries)"
    ;;
  no_partial_rename)
    write_raw "$dir/v.raw"
    mkdir "$dir/out.nrrd"
    if "$cli" convert "$dir/v.raw" --dims 2,2,2 --type uint16 -o "$dir/out.nrrd" 2>"$dir/err"; then fail "convert succeeded"; fi
    grep -q "renaming the temporary file onto it" "$dir/err" || fail "stderr: $(cat "$dir/err")"
    rm "$dir/err"
    [ "$(entries)" = "$(printf 'out.nrrd\nv.raw')" ] || fail "files left: $(entries)"
    [ -z "$(ls -A "$dir/out.nrrd")" ] || fail "folder out.nrrd was written to"
    ;;
  no_partial_write)
    # 64×64×2 uint8 = 8 KiB of input, 32 KiB of float output; the file size limit is 4 KiB.
    head -c 8192 /dev/zero >"$dir/big.raw"
    echo "old content" >"$dir/out.nrrd"
    # The program ignores SIGXFSZ itself: the write fails with EFBIG instead of killing it.
    if (ulimit -f 4; exec "$cli" convert "$dir/big.raw" --dims 64,64,2 --type uint8 -o "$dir/out.nrrd") 2>"$dir/err"; then
      fail "convert succeeded despite the file size limit"
    fi
    grep -q "cannot write" "$dir/err" || fail "stderr: $(cat "$dir/err")"
    rm "$dir/err"
    [ "$(cat "$dir/out.nrrd")" = "old content" ] || fail "the old target was changed"
    [ "$(entries)" = "$(printf 'big.raw\nout.nrrd')" ] || fail "files left: $(entries)"
    ;;
  fifo_inputs)
    mkfifo "$dir/pipe"
    # timeout: without the check, opening the FIFO waits for a writer until killed.
    timeout 20 "$cli" info "$dir/pipe" --dims 2,2,2 --type uint8 2>"$dir/err"
    status=$?
    [ "$status" -eq 1 ] || fail "info on a FIFO: exit status $status ($(cat "$dir/err"))"
    grep -q "not a regular file" "$dir/err" || fail "info stderr: $(cat "$dir/err")"
    timeout 20 "$cli" render --signal gauss --resolution 8 --filter bcc1 --mode dvr --transfer "$dir/pipe" --size 8 \
      --quiet -o "$dir/x.png" 2>"$dir/err"
    status=$?
    [ "$status" -eq 1 ] || fail "render --transfer FIFO: exit status $status ($(cat "$dir/err"))"
    grep -q "cannot read transfer function file '$dir/pipe': not a regular file" "$dir/err" ||
      fail "render stderr: $(cat "$dir/err")"
    rm "$dir/err"
    [ "$(entries)" = "pipe" ] || fail "files left: $(entries)"
    ;;
  onto_input)
    write_raw "$dir/v.raw"
    "$cli" convert "$dir/v.raw" --dims 2,2,2 --type uint16 --endian big -o "$dir/v.nrrd" || fail "convert failed"
    ln -s v.nrrd "$dir/link.nrrd"
    ln "$dir/v.nrrd" "$dir/hard.nrrd"
    before=$(cksum <"$dir/v.nrrd")
    for out in "$dir/v.nrrd" "$dir/./v.nrrd" "$dir/link.nrrd" "$dir/hard.nrrd"; do
      if "$cli" convert "$dir/v.nrrd" -o "$out" 2>"$dir/err"; then fail "convert onto its input ($out) succeeded"; fi
      grep -q "is the input file" "$dir/err" || fail "stderr: $(cat "$dir/err")"
      if "$cli" downsample "$dir/v.nrrd" --to cc --size 1,1,1 -o "$out" --quiet 2>"$dir/err"; then
        fail "downsample onto its input ($out) succeeded"
      fi
      grep -q "is the input file" "$dir/err" || fail "stderr: $(cat "$dir/err")"
    done
    rm "$dir/err"
    [ "$(cksum <"$dir/v.nrrd")" = "$before" ] || fail "the input was changed"
    [ "$(entries)" = "$(printf 'hard.nrrd\nlink.nrrd\nv.nrrd\nv.raw')" ] || fail "files left: $(entries)"
    ;;
  output_name)
    write_raw "$dir/v.raw"
    for out in x.nii.gz x.png x; do
      if "$cli" convert "$dir/v.raw" --dims 2,2,2 --type uint16 -o "$dir/$out" 2>"$dir/err"; then fail "convert -o $out succeeded"; fi
      grep -q "must end in .nrrd" "$dir/err" || fail "stderr: $(cat "$dir/err")"
      if "$cli" downsample "$dir/v.raw" --dims 2,2,2 --type uint16 --to cc --size 1,1,1 -o "$dir/$out" --quiet 2>"$dir/err"; then
        fail "downsample -o $out succeeded"
      fi
      grep -q "must end in .nrrd" "$dir/err" || fail "stderr: $(cat "$dir/err")"
    done
    rm "$dir/err"
    [ "$(entries)" = "v.raw" ] || fail "files left: $(entries)"
    ;;
  *)
    echo "unknown case $case_name"; exit 2 ;;
esac
echo "ok: $case_name"
