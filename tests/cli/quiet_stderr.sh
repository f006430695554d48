#!/usr/bin/env bash
# A command that succeeds prints nothing on stderr, also on a cold PoCL kernel cache, where
# PoCL's compiler notes ("N warnings generated.") would appear: bcc4's reconstruction programs
# and clFFT's generated kernels drew them.
# usage: quiet_stderr.sh BCCSPLINE ARGS...
set -u
cli=$1
shift
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
POCL_CACHE_DIR="$dir/pocl-cache" BCCSPLINE_CACHE_DIR=off "$cli" "$@" >"$dir/out" 2>"$dir/err" || {
  echo "FAIL: the command failed: $(cat "$dir/err")"
  exit 1
}
if [ -s "$dir/err" ]; then
  echo "FAIL: stderr of a successful command is not empty:"
  cat "$dir/err"
  exit 1
fi
echo "ok: stderr empty for $*"
