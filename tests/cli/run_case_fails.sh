#!/usr/bin/env bash
# run_case.py fails where a case's expectation does not hold, and says why: on cases whose
# expectations are wrong, each run must exit with 1 and print the command, what was expected and
# what came (stdout and stderr); a case that holds must pass, and a malformed file exit with 2.
# usage: run_case_fails.sh BCCSPLINE PYTHON RUN_CASE.PY [--set NAME=VALUE]...
set -u
cli=$1
shift
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
version=$("$cli" version) || fail "bccspline version failed"

cat >"$dir/wrong.cases" <<'EOF'
[right]
run: bccspline version
matches: ^bccspline [0-9]

[wrong.matches]
run: bccspline version
matches: ^bccspline 0\.0\.0-wrong\n$

[wrong.not_matching]
run: bccspline version
not-matching: ^bccspline

[wrong.exit_status]
run: bccspline kernel --filter bcc-x 0,0,0
matches: unknown filter

[wrong.fails_with]
run: bccspline kernel --filter bcc-x 0,0,0
fails-with: unknown filter 'bcc-y'

[wrong.succeeds]
run: bccspline version
fails-with: bccspline
EOF

# run CASE EXPECTED_STATUS TEXT...: the runner's exit status, and each TEXT a line of its output.
run() {
  local name=$1 status=$2
  shift 2
  "$@" "$dir/wrong.cases" "$name" >"$dir/out" 2>&1
  local got=$?
  [ "$got" = "$status" ] || fail "$name: exit status $got, expected $status: $(cat "$dir/out")"
  local text
  for text in "${expected[@]}"; do
    grep -qF -- "$text" "$dir/out" || fail "$name: no line with '$text' in: $(cat "$dir/out")"
  done
  echo "--- $name (exit status $got) ---"
  cat "$dir/out"
}

expected=("ok: output as expected")
run right 0 "$@" --set cli="$cli"
# What a failure prints: the case's place, the command, what was expected, and what came.
expected=("case wrong.matches ($dir/wrong.cases:" "\$ $cli version"
          "FAIL: expected output (stderr, then stdout) matching:" '^bccspline 0\.0\.0-wrong\n$'
          "--- exit status 0; stdout (1 lines) ---" "$version" "--- stderr (0 lines) ---")
run wrong.matches 1 "$@" --set cli="$cli"
expected=("FAIL: expected no output matching:" "found 'bccspline'" "$version")
run wrong.not_matching 1 "$@" --set cli="$cli"
expected=("FAIL: expected exit status 0, got 1" "--- stderr (1 lines) ---" "unknown filter 'bcc-x'")
run wrong.exit_status 1 "$@" --set cli="$cli"
expected=("FAIL: expected a line of stderr matching (grep -E):" "unknown filter 'bcc-y'" "unknown filter 'bcc-x'")
run wrong.fails_with 1 "$@" --set cli="$cli"
expected=("FAIL: expected a failure (exit status other than 0), got exit status 0"
          "FAIL: expected nothing on stdout, got 1 lines" "FAIL: expected a line of stderr matching (grep -E):"
          "$version")
run wrong.succeeds 1 "$@" --set cli="$cli"
# A case that is not in the file, and a file that is not a case file, are errors of their own.
expected=("no case missing")
run missing 2 "$@" --set cli="$cli"
echo "matches ^x" >"$dir/wrong.cases"
expected=("expected [name] or 'key: value'")
run right 2 "$@" --set cli="$cli"
echo "ok: a wrong expectation fails and says what was expected and what came"
