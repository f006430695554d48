#!/usr/bin/env bash
# Every command takes every option its --help lists, and its usage lines name no option it does
# not list. The options are given all at once, each with a value where it takes one, followed by
# an option no command knows, so that the command stops at parsing and the only complaint
# allowed is about the unknown one.
# usage: options_accepted.sh BCCSPLINE
set -u
cli=$1
. "$(dirname "$0")/declared_options.sh"
fail() { echo "FAIL: $*"; exit 1; }
commands=$("$cli" --help | commands_of)
[ -n "$commands" ] || fail "no commands in the overview"
checked=0
for c in $commands; do
  help=$("$cli" "$c" --help) || fail "bccspline $c --help failed"
  declared=$(declared_options <<<"$help")
  args=()
  while read -r option value; do
    [ -n "$option" ] || continue
    if [ -n "$value" ]; then args+=("$option" x); else args+=("$option"); fi
    checked=$((checked + 1))
  done <<<"$declared"
  if [ "${#args[@]}" -gt 0 ]; then
    err=$("$cli" "$c" "${args[@]}" --no-such-option 2>&1 >/dev/null)
    [[ $err == *"unknown option --no-such-option"* ]] ||
      fail "$c refuses an option its --help lists ($c ${args[*]}): $err"
  fi
  for option in $(synopsis_options <<<"$help"); do
    awk '{print $1}' <<<"$declared" | grep -qxF -- "$option" ||
      fail "the usage of $c names $option, which $c does not declare"
  done
done
[ "$checked" -ge 100 ] || fail "only $checked options checked"
echo "ok: $checked listed options accepted"
