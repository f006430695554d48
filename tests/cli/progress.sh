#!/usr/bin/env bash
# A render shows its progress on a terminal (a pseudo-terminal from script(1) here): the steps and
# the frame's percentage; nothing with --quiet, nothing when stderr is not a terminal; no ANSI
# escapes on a terminal that takes none.
# usage: progress.sh BCCSPLINE
set -u
cli=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v script >/dev/null || { echo "script(1) is missing"; exit 1; }
args="render --signal ml --resolution 16 --filter bcc1 --size 64"
script -qec "$cli $args -o $dir/a.png" /dev/null >"$dir/tty" </dev/null || fail "render failed: $(cat "$dir/tty")"
grep -q -a "\[3/3\] rendering 100%" "$dir/tty" || fail "no progress of the frame on the terminal: $(cat -v "$dir/tty")"
script -qec "$cli $args --quiet -o $dir/b.png" /dev/null >"$dir/quiet" </dev/null || fail "render --quiet failed"
grep -q -a "rendering" "$dir/quiet" && fail "progress despite --quiet: $(cat -v "$dir/quiet")"
"$cli" $args -o "$dir/c.png" >/dev/null 2>"$dir/err" || fail "render failed: $(cat "$dir/err")"
[ -s "$dir/err" ] && fail "progress on a stderr that is no terminal: $(cat -v "$dir/err")"
# A terminal without ANSI escapes (TERM=dumb): the same lines, erased by blanks.
TERM=dumb script -qec "$cli $args -o $dir/d.png" /dev/null >"$dir/dumb" </dev/null || fail "render failed: $(cat "$dir/dumb")"
grep -q -a "\[3/3\] rendering 100%" "$dir/dumb" || fail "no progress on a dumb terminal: $(cat -v "$dir/dumb")"
grep -q -a $'\033' "$dir/dumb" && fail "ANSI escapes on a dumb terminal: $(cat -v "$dir/dumb")"
echo "ok: progress"
