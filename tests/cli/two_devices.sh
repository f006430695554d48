#!/usr/bin/env bash
# Renders over two unequal devices (PoCL's pthread driver with 2 threads beside its basic
# driver with one) and checks that the image is the one a single device renders, bit for bit.
# usage: two_devices.sh BCCSPLINE MODE   (MODE iso or dvr; dvr needs TRANSFER_FUNCTION set)
set -u
cli=$1
mode=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
args=(render --signal ml --resolution 16 --filter bcc1 --size 48 --mode "$mode" --quiet)
[ "$mode" = dvr ] && args+=(--transfer "$TRANSFER_FUNCTION")
"$cli" "${args[@]}" -o "$dir/one.png" >"$dir/one.log" 2>&1 || fail "single-device render failed: $(cat "$dir/one.log")"
POCL_DEVICES="pthread basic" "$cli" "${args[@]}" --devices all -o "$dir/two.png" >"$dir/two.log" 2>&1 ||
  fail "two-device render failed: $(cat "$dir/two.log")"
grep -q ", 2 devices)" "$dir/two.log" || fail "not rendered on two devices: $(cat "$dir/two.log")"
cmp "$dir/one.png" "$dir/two.png" || fail "the two-device image differs"
cat "$dir/two.log"
echo "ok: two devices, $mode"
