#!/usr/bin/env bash
# The ASan + UBSan build (PVR_SANITIZE=ON) in build-asan/, and tests run in it.
#   scripts/sanitize.sh              the crash regressions (about 5 minutes from scratch)
#   scripts/sanitize.sh all          every ctest
#   scripts/sanitize.sh REGEX        the ctests matching REGEX
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ASAN_BUILD_DIR:-$root/build-asan}
which=${1:-CrashRegressions}

"$root/scripts/install-deps.sh"
[ -f "$build/CMakeCache.txt" ] || cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPVR_SANITIZE=ON
if [ "$which" = CrashRegressions ]; then
  cmake --build "$build" --parallel "$(nproc)" --target test_io test_regular test_irregular test_tin  # where the regressions are
else
  cmake --build "$build" --parallel "$(nproc)"
fi
# Leaks are not bugs of these tests (OpenMPI and Tcl keep theirs); everything else halts.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cd "$build"
if [ "$which" = all ]; then
  ctest --output-on-failure --parallel 2 --timeout 600
else
  ctest --output-on-failure --parallel 2 --timeout 600 -R "$which"
fi
