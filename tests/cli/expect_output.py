#!/usr/bin/env python3
"""Runs a command that must succeed and checks what it printed on stdout.

usage: expect_output.py [--matches REGEX] [--not-matching REGEX] [--stdout] -- COMMAND [ARGS...]

--matches: the output must contain a match of REGEX (Python's re, searched, `.` matching
newlines too; ^ and $ are the start and end of the whole output). --not-matching: it must
contain none. The output is stderr followed by stdout, or with --stdout stdout alone. On failure it prints the command, its exit
status, what was expected and everything that came, so that a failing test explains itself.
"""
import re
import shlex
import subprocess
import sys


def main(argv):
    if "--" not in argv:
        print(__doc__, file=sys.stderr)
        return 2
    split = argv.index("--")
    options, command = argv[:split], argv[split + 1:]
    wanted, unwanted, with_stderr = [], [], True
    i = 0
    while i < len(options):
        if options[i] == "--matches" and i + 1 < len(options):
            wanted.append(options[i + 1])
            i += 2
        elif options[i] == "--not-matching" and i + 1 < len(options):
            unwanted.append(options[i + 1])
            i += 2
        elif options[i] == "--stdout":
            with_stderr = False
            i += 1
        else:
            print("expect_output.py: unknown option %s" % options[i], file=sys.stderr)
            return 2
    if not command:
        print("expect_output.py: no command", file=sys.stderr)
        return 2
    run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    out = run.stdout.decode("utf-8", "replace")
    err = run.stderr.decode("utf-8", "replace")
    checked = err + out if with_stderr else out
    problems = []
    if run.returncode != 0:
        problems.append("expected exit status 0, got %d" % run.returncode)
    for pattern in wanted:
        if not re.search(pattern, checked, re.DOTALL):
            problems.append("expected output matching:\n  %r" % pattern)
    for pattern in unwanted:
        match = re.search(pattern, checked, re.DOTALL)
        if match:
            problems.append("expected no output matching %r, found %r" % (pattern, match.group(0)))
    print("$ " + " ".join(shlex.quote(c) for c in command))
    if problems:
        for p in problems:
            print("FAIL: " + p)
        print("--- stdout (%d lines) ---" % out.count("\n"))
        sys.stdout.write(out)
        print("--- stderr (%d lines) ---" % err.count("\n"))
        sys.stdout.write(err)
        return 1
    sys.stdout.write(out)
    print("ok: output as expected")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
