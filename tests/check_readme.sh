#!/usr/bin/env bash
# The README stays an overview: at most 200 lines, and its opening paragraph (the first after the
# title) at most ten; detail goes to docs/, linked from it.
# usage: check_readme.sh README.md
set -u
readme=$1
lines=$(wc -l <"$readme")
opening=$(awk 'NR == 1 { next } /^$/ { if (n) exit; next } { n++ } END { print n + 0 }' "$readme")
status=0
if [ "$lines" -gt 200 ]; then echo "FAIL: $readme has $lines lines, more than 200"; status=1; fi
if [ "$opening" -gt 10 ]; then echo "FAIL: the opening paragraph of $readme has $opening lines, more than 10"; status=1; fi
if [ "$opening" -eq 0 ]; then echo "FAIL: no opening paragraph found in $readme"; status=1; fi
[ "$status" = 0 ] && echo "ok: $readme has $lines lines (at most 200), its opening paragraph $opening (at most 10)"
exit "$status"
