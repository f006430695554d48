#!/usr/bin/env bash
# The filter report, run once (it tabulates every filter and times both kernel methods), checked
# for each of its tables: the support and table rows, --table N as the same option as
# --table-size N, and the kernel methods side by side.
# usage: filters.sh BCCSPLINE
set -u
cli=$1
fail() { echo "FAIL: $*"; exit 1; }
out=$("$cli" filters --table 32 --quiet 2>&1) || fail "filters failed: $out"
printf '%s\n' "$out"
check() { printf '%s\n' "$out" | grep -Eq -- "$1" || fail "no line matches: $1"; }
# The filter table: box-cubic's support box and neighbour count; bcc3's table is the FFT's.
check '^\| box-cubic \| bcc \| \[−2, 2\]³ \| 32 \|'
check '^\| bcc3 \| bcc \| \[−2, 2\]³ \| 64 \| [0-9.]+, [0-9]+–[0-9]+ \| fft \|'
# The kernel methods: box-linear's exact form is exact in float where its table errs at the kinks;
# bcc3's exact method (its point-fold form as data, automatic's choice by the reference figures) is
# exact where its FFT table is off by about 1e-4.
check '^\| box-linear \| exact \(reference figures\) \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \| [0-9.]+e-0[2-4] \| ([0-9.]+e-(0[7-9]|[1-9][0-9])|0\.00e\+00) \|'
check '^\| bcc3 \| exact \(reference figures\) \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \| [0-9.]+e-0[3-6] \(from the exact method\) \| — \|'
check '^\| bcc4 \| table \| [0-9.]+ \| — \| — \| — \| — \|'
echo "ok: the filter report"
