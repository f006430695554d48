#!/usr/bin/env bash
# Points far outside the volume keep clamp-to-edge: the value at x = 3 (past the edge) is the
# value at 3 + k·h for every whole k, however large; the same for the kernel beyond its support
# (0). A coordinate beyond single precision is refused.
# usage: far_points.sh BCCSPLINE
set -u
cli=$1
fail() { echo "FAIL: $*"; exit 1; }
column4() { awk '{print $4}'; }
out=$("$cli" reconstruct --signal linear --resolution 8 --filter bcc1 3,0.1,0 2e6,0.1,0 1e9,0.1,0 1e30,0.1,0) ||
  fail "reconstruct failed"
[ "$(column4 <<<"$out" | sort -u | wc -l)" = 1 ] || fail "far +x points differ from x = 3:
$out"
out=$("$cli" reconstruct --signal linear --resolution 8 --filter bcc1 -3,0,0.2 -4e6,0,0.2 -1e20,0,0.2) ||
  fail "reconstruct failed"
[ "$(column4 <<<"$out" | sort -u | wc -l)" = 1 ] || fail "far -x points differ from x = -3:
$out"
# The precise path folds the same way.
out=$("$cli" reconstruct --signal linear --resolution 8 --filter bcc1 --precise 0,3,0 0,1e9,0) || fail "precise failed"
[ "$(column4 <<<"$out" | sort -u | wc -l)" = 1 ] || fail "precise far points differ:
$out"
out=$("$cli" kernel --filter bcc1 2e6,0,0 1e9,0,0 0,-1e30,0) || fail "kernel failed"
[ "$(column4 <<<"$out" | sort -u)" = 0 ] || fail "the kernel is not 0 far away:
$out"
# The user's coordinates are printed as given.
grep -q "^1e+09 0 0 0$" <<<"$out" || fail "coordinates not echoed: $out"
if err=$("$cli" kernel --filter bcc1 1e39,0,0 2>&1); then fail "1e39 was accepted"; fi
grep -q "beyond single precision" <<<"$err" || fail "message: $err"
echo "ok: far points"
