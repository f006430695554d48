#!/usr/bin/env bash
# Runs a command that must fail: non-zero exit, nothing on stdout, and stderr matching a pattern.
# usage: expect_failure.sh PATTERN COMMAND [ARGS...]
set -u
pattern=$1
shift
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
"$@" >"$out" 2>"$err"
status=$?
if [ "$status" -eq 0 ]; then echo "expected failure, got exit 0"; cat "$out"; exit 1; fi
if [ -s "$out" ]; then echo "expected no output on stdout, got:"; cat "$out"; exit 1; fi
if ! grep -q -E -- "$pattern" "$err"; then echo "stderr does not match '$pattern':"; cat "$err"; exit 1; fi
echo "failed as expected (exit $status): $(head -n 1 "$err")"
