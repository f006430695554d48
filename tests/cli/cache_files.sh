#!/usr/bin/env bash
# The cache folder as the commands find it: calibrate says whether its figures were recorded (and
# fails, before measuring, where they cannot be), and a table cache that cannot be read is ignored.
# usage: cache_files.sh CASE BCCSPLINE
#   cache_is_file    BCCSPLINE_CACHE_DIR names a file: calibrate fails at once, nothing on stdout
#   name_is_folder   a folder where the device's measurements file goes: the same
#   indicator        calibrate --filter bcc0 says nothing was measured or recorded, and records nothing
#   table_folder     a folder where a cached table goes: the command works as without a cache
#   read_only        a cache folder that cannot be written (immutable, which binds root too):
#                    calibrate fails at once naming it; skipped (77) where chattr +i is refused
set -u
case_name=$1
cli=$2
dir=$(mktemp -d)
trap 'chattr -i "$dir/cache" 2>/dev/null; rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export BCCSPLINE_CACHE_DIR="$dir/cache"
# Refused before any measurement: a second is plenty, measuring takes ten.
expect_refusal() {
  local pattern=$1
  shift
  if timeout 5 "$cli" "$@" >"$dir/out" 2>"$dir/err"; then fail "succeeded: $(cat "$dir/out")"; fi
  [ -s "$dir/out" ] && fail "stdout: $(cat "$dir/out")"
  grep -q -E -- "$pattern" "$dir/err" || fail "stderr does not match '$pattern': $(cat "$dir/err")"
}

case $case_name in
  read_only)
    mkdir "$BCCSPLINE_CACHE_DIR"
    # A mode of 0555 does not stop root, which runs the tests here; the immutable flag does.
    chattr +i "$BCCSPLINE_CACHE_DIR" 2>/dev/null || { echo "skipped: chattr +i is refused here"; exit 77; }
    if touch "$BCCSPLINE_CACHE_DIR/probe" 2>/dev/null; then echo "skipped: the folder is still writable"; exit 77; fi
    expect_refusal "cannot record the figures in $BCCSPLINE_CACHE_DIR/measurements-[0-9a-f]+\.txt: the cache folder is not writable" \
      calibrate --filter bcc1 --quiet
    ;;
  cache_is_file)
    echo "not a folder" >"$BCCSPLINE_CACHE_DIR"
    expect_refusal "cannot record the figures in $BCCSPLINE_CACHE_DIR/measurements-[0-9a-f]+\.txt: the cache folder .* is not a folder" \
      calibrate --filter bcc1 --quiet
    ;;
  name_is_folder)
    "$cli" calibrate --filter bcc1 --quiet >"$dir/out" 2>"$dir/err" || fail "calibrate failed: $(cat "$dir/err")"
    grep -q "^Recorded in $BCCSPLINE_CACHE_DIR/measurements-" "$dir/out" || fail "not recorded: $(cat "$dir/out")"
    file=$(ls "$BCCSPLINE_CACHE_DIR"/measurements-*.txt)
    rm "$file" && mkdir "$file"
    expect_refusal "cannot record the figures in $file: something other than a file has that name" \
      calibrate --filter bcc1 --quiet
    ;;
  indicator)
    "$cli" calibrate --filter bcc0 --quiet >"$dir/out" 2>"$dir/err" || fail "calibrate failed: $(cat "$dir/err")"
    grep -q "bcc0: the same indicator loop by either method .*nothing was measured or recorded" "$dir/out" ||
      fail "stdout: $(cat "$dir/out")"
    grep -q "Recorded in" "$dir/out" && fail "claims a record: $(cat "$dir/out")"
    ls "$BCCSPLINE_CACHE_DIR"/measurements-* >/dev/null 2>&1 && fail "a measurements file was written"
    [ -s "$dir/err" ] && fail "stderr: $(cat "$dir/err")"
    ;;
  table_folder)
    args=(kernel --filter bcc1 --table-method exact --table-size 32 0.25,0,0)
    "$cli" "${args[@]}" >"$dir/first" 2>"$dir/err" || fail "kernel failed: $(cat "$dir/err")"
    table=$(ls "$BCCSPLINE_CACHE_DIR"/bcc1-exact-32-*.table) || fail "no table was cached"
    rm "$table" && mkdir "$table"
    "$cli" "${args[@]}" >"$dir/second" 2>"$dir/err" || fail "kernel failed on a folder in the cache: $(cat "$dir/err")"
    cmp -s "$dir/first" "$dir/second" || fail "values differ: $(cat "$dir/first") / $(cat "$dir/second")"
    [ -s "$dir/err" ] && fail "stderr: $(cat "$dir/err")"
    ;;
  *)
    echo "unknown case $case_name"; exit 2 ;;
esac
echo "ok: $case_name"
