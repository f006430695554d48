#!/usr/bin/env python3
"""Runs one case of a CLI case file (tests/cli/cases/*.cases) and says what it expected and what came.

usage: run_case.py [--set NAME=VALUE]... [--show] FILE CASE

A case file is a list of cases, each a heading `[name]` (the ctest name) followed by lines
`key: value`; `#` starts a comment line, blank lines separate cases. The keys:

  run: WORDS          the command, split as a POSIX shell splits words (no expansion); each word
                      `bccspline` is the program under test (--set cli=PATH). Lines that follow
                      it indented by two blanks continue it.
  matches: REGEX      the command must succeed, its output (stderr followed by stdout) containing
                      a match of REGEX: Python's re, searched, `.` matching newlines too, ^ and $
                      the start and end of the whole output. May repeat.
  not-matching: REGEX ... and no match of REGEX. May repeat.
  fails-with: ERE     the command must fail: an exit status other than 0, nothing on stdout, and
                      a line of stderr matching ERE (grep -E).
  labels, timeout, fixture-setup, fixture-required
                      ctest properties of the case's test (LABELS, TIMEOUT, FIXTURES_SETUP,
                      FIXTURES_REQUIRED), which tests/CMakeLists.txt reads; ignored here.

In `run` and the patterns, `{NAME}` is replaced by the value given with --set NAME=VALUE (only for
names so given: the braces of a regular expression stay). A value's leading and trailing blanks
are dropped; write a significant last blank as `[ ]`.

On failure it prints the case's place, the command, what was expected and everything that came
(stdout and stderr), so that a failing test explains itself; exit status 1. A malformed file or an
unknown case exits with 2. --show prints the case as it would run (JSON), without running it.
"""
import json
import re
import shlex
import subprocess
import sys
import tempfile

CHECKS = ("matches", "not-matching", "fails-with")
PROPERTIES = ("labels", "timeout", "fixture-setup", "fixture-required")
PROGRAM = "bccspline"


class CaseError(Exception):
    pass


def read_cases(path):
    """The cases of a file: {name: {"line": N, key: [values]}} in the file's order."""
    cases, current, last = {}, None, None
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            if line.startswith("  ") and current is not None and last == "run":
                current["run"][-1] += " " + line.strip()
                continue
            heading = re.fullmatch(r"\[([A-Za-z0-9_.-]+)\]", line)
            if heading:
                name = heading.group(1)
                if name in cases:
                    raise CaseError("%s:%d: case %s is given twice" % (path, number, name))
                current = cases[name] = {"line": number}
                last = None
                continue
            entry = re.fullmatch(r"([a-z-]+): (.*)", line)
            if not entry or current is None:
                raise CaseError("%s:%d: expected [name] or 'key: value', got %r" % (path, number, line))
            key, value = entry.group(1), entry.group(2).strip()
            if key not in ("run",) + CHECKS + PROPERTIES:
                raise CaseError("%s:%d: unknown key %r" % (path, number, key))
            current.setdefault(key, []).append(value)
            last = key
    return cases


def resolve(path, name, variables):
    """The case's command and checks, {NAME} replaced, or CaseError."""
    cases = read_cases(path)
    if name not in cases:
        raise CaseError("%s: no case %s" % (path, name))
    case = cases[name]
    where = "%s:%d" % (path, case["line"])

    def fill(text):
        for key, value in variables.items():
            text = text.replace("{%s}" % key, value)
        return text

    runs = case.get("run", [])
    if len(runs) != 1:
        raise CaseError("%s: [%s] needs exactly one run line" % (where, name))
    if "fails-with" in case and ("matches" in case or "not-matching" in case):
        raise CaseError("%s: [%s] mixes fails-with with matches or not-matching" % (where, name))
    if not any(k in case for k in CHECKS):
        raise CaseError("%s: [%s] checks nothing" % (where, name))
    if len(case.get("fails-with", [])) > 1:
        raise CaseError("%s: [%s] has more than one fails-with" % (where, name))
    command = [fill(word) for word in shlex.split(runs[0])]
    if "cli" in variables:
        command = [variables["cli"] if word == PROGRAM else word for word in command]
    return {
        "case": name,
        "where": where,
        "command": command,
        "matches": [fill(p) for p in case.get("matches", [])],
        "not-matching": [fill(p) for p in case.get("not-matching", [])],
        "fails-with": [fill(p) for p in case.get("fails-with", [])],
    }


def grep_e(pattern, text):
    """Whether a line of text matches the extended regular expression (grep -E itself)."""
    with tempfile.NamedTemporaryFile("wb") as f:
        f.write(text)
        f.flush()
        found = subprocess.run(["grep", "-q", "-E", "--", pattern, f.name])
    if found.returncode > 1:
        raise CaseError("grep -E refused the pattern %r" % pattern)
    return found.returncode == 0


def check(case):
    """Runs the case; returns the problems found (none: it passed) and what came."""
    run = subprocess.run(case["command"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    out = run.stdout.decode("utf-8", "replace")
    err = run.stderr.decode("utf-8", "replace")
    problems = []
    if case["fails-with"]:
        if run.returncode == 0:
            problems.append("expected a failure (exit status other than 0), got exit status 0")
        if out:
            problems.append("expected nothing on stdout, got %d lines" % out.count("\n"))
        for pattern in case["fails-with"]:
            if not grep_e(pattern, run.stderr):
                problems.append("expected a line of stderr matching (grep -E):\n  %s" % pattern)
    else:
        if run.returncode != 0:
            problems.append("expected exit status 0, got %d" % run.returncode)
        checked = err + out
        for pattern in case["matches"]:
            if not re.search(pattern, checked, re.DOTALL):
                problems.append("expected output (stderr, then stdout) matching:\n  %s" % pattern)
        for pattern in case["not-matching"]:
            match = re.search(pattern, checked, re.DOTALL)
            if match:
                problems.append("expected no output matching:\n  %s\n  found %r" % (pattern, match.group(0)))
    return problems, run.returncode, out, err


def main(argv):
    variables, show, rest = {}, False, []
    i = 0
    while i < len(argv):
        if argv[i] == "--set" and i + 1 < len(argv) and "=" in argv[i + 1]:
            key, value = argv[i + 1].split("=", 1)
            variables[key] = value
            i += 2
        elif argv[i] == "--show":
            show = True
            i += 1
        elif argv[i].startswith("--"):
            print("run_case.py: unknown option %s\n\n%s" % (argv[i], __doc__), file=sys.stderr)
            return 2
        else:
            rest.append(argv[i])
            i += 1
    if len(rest) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        case = resolve(rest[0], rest[1], variables)
        if show:
            print(json.dumps(case, ensure_ascii=False, indent=1))
            return 0
        problems, status, out, err = check(case)
    except (CaseError, OSError) as e:
        print("run_case.py: %s" % e, file=sys.stderr)
        return 2
    print("case %s (%s)" % (case["case"], case["where"]))
    print("$ " + " ".join(shlex.quote(word) for word in case["command"]))
    if problems:
        for p in problems:
            print("FAIL: " + p)
        print("--- exit status %d; stdout (%d lines) ---" % (status, out.count("\n")))
        sys.stdout.write(out)
        print("--- stderr (%d lines) ---" % err.count("\n"))
        sys.stdout.write(err)
        return 1
    if case["fails-with"]:
        print("ok: failed as expected (exit status %d): %s" % (status, err.split("\n", 1)[0]))
    else:
        sys.stdout.write(out)
        print("ok: output as expected")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
