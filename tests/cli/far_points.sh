#!/usr/bin/env bash
# Points outside the volume read its mirror extension, however far: f̃ is symmetric about the
# outermost lattice planes and periodic with twice their distance. For --signal linear
# --resolution 8 with bcc1 the samples lie at −1.5 + 0.25·i (margin 2 spacings), so the planes
# are lo = −1.5 and hi = 1.625 (sub-lattice 1's last sample) and the period is 6.25: x = 3 reads
# as its reflection 0.25, as 3 + 6.25·160000, as −3.25 (0.25 reflected about lo) and as
# 0.25 − 6.25·2³⁰. The kernel beyond its support is 0. A coordinate beyond single precision is
# refused.
# usage: far_points.sh BCCSPLINE
set -u
cli=$1
fail() { echo "FAIL: $*"; exit 1; }
column4() { awk '{print $4}'; }
points="3,0.1,0 0.25,0.1,0 1000003,0.1,0 -3.25,0.1,0 -6710886399.75,0.1,0"
# shellcheck disable=SC2086
out=$("$cli" reconstruct --signal linear --resolution 8 --filter bcc1 $points) || fail "reconstruct failed"
[ "$(column4 <<<"$out" | sort -u | wc -l)" = 1 ] || fail "mirrored points differ from x = 0.25:
$out"
# The extension is not the linear signal itself: x = 3 is not the value at 3.
inside=$("$cli" reconstruct --signal linear --resolution 8 --filter bcc1 1.5,0.1,0 | column4)
[ "$inside" != "$(head -n1 <<<"$out" | column4)" ] || fail "x = 3 gave the value at 1.5"
# Any coordinate within single precision gives a finite value, not a crash.
out=$("$cli" reconstruct --signal linear --resolution 8 --filter bcc1 1e30,0.1,0 -1e20,0,0.2) || fail "1e30 failed"
grep -qiE "nan|inf" <<<"$out" && fail "not finite: $out"
# The precise path reflects the same way.
# shellcheck disable=SC2086
out=$("$cli" reconstruct --signal linear --resolution 8 --filter bcc1 --precise $points) || fail "precise failed"
[ "$(column4 <<<"$out" | cut -c1-12 | sort -u | wc -l)" = 1 ] || fail "precise mirrored points differ:
$out"
out=$("$cli" kernel --filter bcc1 2e6,0,0 1e9,0,0 0,-1e30,0) || fail "kernel failed"
[ "$(column4 <<<"$out" | sort -u)" = 0 ] || fail "the kernel is not 0 far away:
$out"
# The user's coordinates are printed as given.
grep -q "^1e+09 0 0 0$" <<<"$out" || fail "coordinates not echoed: $out"
if err=$("$cli" kernel --filter bcc1 1e39,0,0 2>&1); then fail "1e39 was accepted"; fi
grep -q "beyond single precision" <<<"$err" || fail "message: $err"
echo "ok: far points"
