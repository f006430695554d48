#!/usr/bin/env bash
# Checks that a shared library exports its public API only: no internal namespace
# (bccspline::detail, the embedded kernels), no pimpl class (::Impl), and, for the core
# library, nothing of the study library (bccspline::reference, the error figures, the test
# signals, the angular error), passed as patterns by tests/CMakeLists.txt.
# usage: check_symbols.sh LIBRARY PATTERN...   (each PATTERN must also be absent)
set -euo pipefail
library=$1
shift
symbols=$(nm -DC --defined-only "$library")
[ -n "$symbols" ] || { echo "$library exports nothing" >&2; exit 1; }
status=0
for pattern in 'bccspline::detail::' '::Impl\b' 'bccspline::(study_)?kernels::' "$@"; do
  if leaked=$(grep -E -- "$pattern" <<<"$symbols"); then
    echo "$library exports symbols matching '$pattern':" >&2
    head -n 10 <<<"$leaked" >&2
    status=1
  fi
done
[ "$status" = 0 ] && echo "$library: $(wc -l <<<"$symbols") exported symbols, none internal"
exit "$status"
