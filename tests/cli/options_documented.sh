#!/usr/bin/env bash
# Every option a command's --help lists is described in the docs (docs/*.md): the usage text in
# host/main.cpp and the pages cannot drift apart unnoticed.
# usage: options_documented.sh CLI DOCS_DIR
set -u
cli=$1 docs=$2
status=0
commands=$("$cli" --help | sed -n 's/^  \([a-z]*\) .*/\1/p; s/^  \([a-z]*\)$/\1/p' | sort -u)
[ -n "$commands" ] || { echo "FAIL: no commands found in bccspline --help"; exit 1; }
checked=0
for c in $commands; do
  help=$("$cli" "$c" --help 2>&1) || { echo "FAIL: bccspline $c --help failed"; status=1; continue; }
  for option in $(grep -o -- '--[a-z][a-z0-9-]*' <<<"$help" | sort -u); do
    checked=$((checked + 1))
    if ! grep -rqF -- "$option" "$docs"/*.md; then
      echo "FAIL: bccspline $c --help lists $option, which no page of $docs describes"
      status=1
    fi
  done
done
[ "$status" = 0 ] && echo "ok: $checked options of $(wc -w <<<"$commands") commands, each described in $docs"
exit "$status"
