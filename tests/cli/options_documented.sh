#!/usr/bin/env bash
# docs/cli.md documents every option of every command: its table "Options of each command" has a
# row for each command that lists exactly the options the command declares (as its --help prints
# them), and each option is described on some page of the docs besides that table.
# usage: options_documented.sh CLI DOCS_DIR
set -u
cli=$1 docs=$2
. "$(dirname "$0")/declared_options.sh"
status=0
fail() { echo "FAIL: $*"; status=1; }
commands=$("$cli" --help | commands_of)
[ -n "$commands" ] || { echo "FAIL: no commands found in bccspline --help"; exit 1; }
# The table's rows, "| `command` | `--a`, `--b` |", from its heading to the next one.
rows=$(sed -n '/^## Options of each command$/,/^## /p' "$docs/cli.md" | grep -E '^\| `[a-z]+` \|')
[ -n "$rows" ] || { echo "FAIL: $docs/cli.md has no table under '## Options of each command'"; exit 1; }
# Every page but that table: where an option must be described.
descriptions=$(cat "$docs"/*.md | sed '/^## Options of each command$/,/^## /{/^| `/d}')
options_in() { grep -o -- '--[a-z][a-z0-9-]*' | sort -u; }
checked=0
for c in $commands; do
  help=$("$cli" "$c" --help) || { fail "bccspline $c --help failed"; continue; }
  declared=$(declared_options <<<"$help" | awk '{print $1}' | sort -u)
  row=$(grep -E "^\| \`$c\` \|" <<<"$rows")
  if [ -z "$row" ]; then
    fail "$docs/cli.md's options table has no row for $c"
    continue
  fi
  documented=$(options_in <<<"$row")
  for option in $(comm -23 <(echo "$declared") <(echo "$documented")); do
    fail "$c declares $option, which its row in $docs/cli.md's options table does not list"
  done
  for option in $(comm -13 <(echo "$declared") <(echo "$documented")); do
    fail "$docs/cli.md's options table lists $option for $c, which $c does not declare"
  done
  for option in $declared; do
    checked=$((checked + 1))
    # The whole option: --table is not found in --table-size.
    grep -qE -- "(^|[^a-z0-9-])$option([^a-z0-9-]|\$)" <<<"$descriptions" ||
      fail "$c declares $option, which no page of $docs describes"
  done
done
for c in $(sed -E 's/^\| `([a-z]+)`.*/\1/' <<<"$rows"); do
  grep -qxF "$c" <<<"$commands" || fail "$docs/cli.md's options table has a row for $c, which is no command"
done
[ "$status" = 0 ] && echo "ok: $checked options of $(wc -w <<<"$commands") commands, each in $docs/cli.md's table and described in $docs"
exit "$status"
