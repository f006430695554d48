#!/usr/bin/env bash
# Every command takes every common option its --help lists: each is given, followed by an option
# no command knows, so that the command stops at parsing and the only complaint allowed is about
# the unknown one.
# usage: help_options.sh BCCSPLINE
set -u
cli=$1
fail() { echo "FAIL: $*"; exit 1; }
commands=$("$cli" --help | sed -n '/^commands:/,/^$/p' | grep -E '^  [a-z]' | awk '{print $1}' | sort -u)
[ -n "$commands" ] || fail "no commands in the overview"
checked=0
for c in $commands; do
  options=$("$cli" "$c" --help | sed -n '/^common options:/,/^$/p' | grep -E '^  --' | awk '{print $1, $2}')
  while read -r option value; do
    [ -n "$option" ] || continue
    # A value is an upper-case placeholder (SEL, N, M); a flag's description follows at once.
    if [[ $value =~ ^[A-Z]+$ ]]; then args=("$option" x); else args=("$option"); fi
    err=$("$cli" "$c" "${args[@]}" --no-such-option 2>&1 >/dev/null)
    [[ $err == *"unknown option --no-such-option"* ]] ||
      fail "$c lists $option in its --help but refuses it: $err"
    checked=$((checked + 1))
  done <<<"$options"
done
[ "$checked" -ge 20 ] || fail "only $checked options checked"
echo "ok: $checked listed options accepted"
