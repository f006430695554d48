#!/usr/bin/env bash
# options_documented.sh fails where docs/cli.md falls behind the declarations: on a copy of the
# docs whose options table has lost render's --jitter, it must fail and name that option.
# usage: options_documented_fails.sh CLI DOCS_DIR
set -u
cli=$1 docs=$2
copy=$(mktemp -d)
trap 'rm -rf "$copy"' EXIT
cp "$docs"/*.md "$copy"/
sed -i '/^| `render` |/s/`--jitter`, //' "$copy/cli.md"
grep -q -- '^| `render` |.*--jitter' "$copy/cli.md" && { echo "FAIL: could not remove --jitter from the copy"; exit 1; }
out=$(bash "$(dirname "$0")/options_documented.sh" "$cli" "$copy") && { echo "FAIL: the check passed: $out"; exit 1; }
grep -q "render declares --jitter, which its row" <<<"$out" || { echo "FAIL: the check failed otherwise: $out"; exit 1; }
echo "ok: the check fails on a table that lost an option: $out"
