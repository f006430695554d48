#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite through ctest; then the Python
# package's tests (scripts/test-python.sh: pip install . into build/python-venv/, pytest); the
# wheel's (scripts/test-wheel.sh: the wheel repaired by auditwheel, installed into a fresh
# build/wheel-test-venv/, pytest again); then
#   (a) the same suite built with AddressSanitizer and UBSan (build-asan/, BCCSPLINE_SANITIZE=ON),
#   (b) each volume reader's libFuzzer target for a bounded time (build-fuzz/, clang,
#       BCCSPLINE_FUZZ=ON), failing on any crash, leak or sanitizer report.
# Arguments go to the first ctest run. BCCSPLINE_SKIP_HARDENING=1 stops after the Python stages;
# BCCSPLINE_FUZZ_SECONDS (default 30) is each fuzzer's time; the three run side by side.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
started=$SECONDS
stage() { printf '\n== bccspline test.sh [%4ds]: %s\n' $((SECONDS - started)) "$*"; }

stage "build (build/)"
bash "$root/scripts/build.sh"
stage "ctest (build/)"
(cd "$root/build" && ctest --output-on-failure -j"$jobs" "$@")
stage "python package (pip install . into build/python-venv/, pytest python/tests)"
bash "$root/scripts/test-python.sh"
stage "wheel (scripts/build-wheel.sh, auditwheel repair; installed into a fresh build/wheel-test-venv/, pytest python/tests)"
bash "$root/scripts/test-wheel.sh"

if [ "${BCCSPLINE_SKIP_HARDENING:-0}" = 1 ]; then
  stage "done (sanitizer and fuzz stages skipped: BCCSPLINE_SKIP_HARDENING=1)"
  exit 0
fi

# (a) Sanitizers. PoCL, LLVM and clFFT run inside the test processes uninstrumented. Leak checks
# are off there (PoCL, LLVM and clFFT keep allocations until exit), and so is ASan's
# new/delete size check: clFFT 2.12 deletes its FFTAction objects through a base pointer with
# the wrong size (FFTRepo::deletePlan), which is clFFT's bug, not ours.
export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# -O1, as AddressSanitizer's documentation suggests: on 2 cores it halves the build of -O3
# (145 s against 296 s) and slows the stage's tests by about an eighth (265 s against 232 s).
stage "sanitizer build (build-asan/, -fsanitize=address,undefined, -O1)"
cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DBCCSPLINE_SANITIZE=ON -DBCCSPLINE_BUILD_BENCH=OFF >/dev/null
cmake --build "$root/build-asan" -j"$jobs"
stage "ctest (build-asan/)"
# The install tests build consumers without the sanitizer runtime, which an instrumented
# libbccspline cannot be loaded into; the memory-limit tests run under `ulimit -v`, where ASan's
# shadow memory cannot be reserved; the generator's check is pure Python; the long ones are
# whole-command runs whose code the other tests cover: they run in the normal build only.
(cd "$root/build-asan" && ASAN_OPTIONS="${BCCSPLINE_ASAN_OPTIONS:-detect_leaks=0:new_delete_type_mismatch=0}" \
  ctest --output-on-failure -j"$jobs" -LE "install|memory-limit|generator|long")

# (b) Fuzzing: only the file readers are compiled for it, so this build is small.
stage "fuzz build (build-fuzz/, clang, BCCSPLINE_FUZZ=ON)"
cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DBCCSPLINE_FUZZ=ON -DBCCSPLINE_BUILD_TESTS=OFF -DBCCSPLINE_BUILD_TOOLS=OFF -DBCCSPLINE_BUILD_BENCH=OFF >/dev/null
cmake --build "$root/build-fuzz" -j"$jobs" --target fuzz_nifti fuzz_nrrd fuzz_raw
# The three fuzzers run side by side (each is single-threaded), so the stage takes about one
# fuzzing time in all; each log is shown only when its fuzzer fails.
seconds="${BCCSPLINE_FUZZ_SECONDS:-30}"
stage "fuzz_nifti, fuzz_nrrd, fuzz_raw side by side for $seconds s each"
pids=()
for name in nifti nrrd raw; do
  corpus="$root/build-fuzz/corpus/$name" artifacts="$root/build-fuzz/artifacts/$name/"
  mkdir -p "$corpus" "$artifacts"
  dict=()
  if [ -f "$root/fuzz/$name.dict" ]; then dict=(-dict="$root/fuzz/$name.dict"); fi
  # New inputs go to build-fuzz/corpus/ (kept between runs); the seeds in fuzz/corpus/ are only read.
  (cd "$root/build-fuzz" && exec "$root/build-fuzz/fuzz/fuzz_$name" "${dict[@]}" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$artifacts" "$corpus" "$root/fuzz/corpus/$name" >"$root/build-fuzz/fuzz_$name.log" 2>&1) &
  pids+=($!)
done
failed=0
names=(nifti nrrd raw)
for k in 0 1 2; do
  name=${names[$k]}
  if wait "${pids[$k]}"; then
    echo "fuzz_$name: $(grep -E '^stat::number_of_executed_units' "$root/build-fuzz/fuzz_$name.log" || echo 'done')"
  else
    tail -n 60 "$root/build-fuzz/fuzz_$name.log"
    echo "fuzz_$name found a problem: the input is in $root/build-fuzz/artifacts/$name/ (log: build-fuzz/fuzz_$name.log)" >&2
    failed=1
  fi
done
[ "$failed" = 0 ] || exit 1
stage "done: all stages passed"
