#!/usr/bin/env bash
# A render is cast and written a band of rows at a time (--band-rows); the band's height changes
# nothing: every image file is the same, byte for byte (but for an EXR file's time of writing), and
# so are the reported figures.
# usage: bands.sh CASE BCCSPLINE
#   iso          an isosurface with its error image (.png) and depth image (.exr)
#   dvr_jitter   a jittered volume rendering (.exr)
#   devices_all  an isosurface split over every device
set -u
case_name=$1
cli=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; ls -la "$dir"; exit 1; }

case $case_name in
  iso) args=(--signal ml --resolution 12 --filter bcc3 --size 40x37)
       images=(-o a.png --error-image e.png --depth-image d.exr) ;;
  dvr_jitter) args=(--signal gauss --resolution 12 --filter bcc1 --mode dvr --jitter 5 --size 33x29)
       images=(-o a.exr) ;;
  devices_all) args=(--signal ml --resolution 12 --filter bcc1 --size 36x41 --devices all)
       images=(-o a.png --error-image e.exr --depth-image d.exr) ;;
  *) echo "unknown case $case_name"; exit 2 ;;
esac

# A file's bytes, less an EXR header's capDate (the time of writing, to the second).
canonical() { perl -0777 -pe 's/capDate\0string\0\x13\0\0\0.{19}//s' "$1"; }

# One band (the whole frame), bands of whole 8-row tiles, and bands that cut tiles (3 rows).
for rows in 64 8 3; do
  mkdir "$dir/$rows"
  (cd "$dir/$rows" && "$cli" render "${args[@]}" "${images[@]}" --band-rows "$rows" --quiet >out 2>err) ||
    fail "--band-rows $rows: $(cat "$dir/$rows/err")"
  # The report without its timings.
  sed -E 's/[0-9.]+ s//g' "$dir/$rows/out" >"$dir/$rows/report"
  rm "$dir/$rows/out"
done
for rows in 8 3; do
  for f in "$dir/64"/*; do
    name=$(basename "$f")
    cmp -s <(canonical "$f") <(canonical "$dir/$rows/$name") || fail "--band-rows $rows: $name differs from the frame in one piece"
  done
  [ "$(ls -A "$dir/$rows")" = "$(ls -A "$dir/64")" ] || fail "--band-rows $rows wrote other files: $(ls -A "$dir/$rows")"
done
echo "ok: $case_name"
