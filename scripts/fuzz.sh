#!/usr/bin/env bash
# The libFuzzer targets, each for longer than ctest runs them (30-40 s):
#   scripts/fuzz.sh [SECONDS]   (default 600 each)
# pvr-frame-fuzzer (the wire protocol) and pvr-readers-fuzzer (every reader
# family, VTK XML included), from their seed corpora, in build/fuzz-long/. What
# a target finds is left there as crash-*/oom-*/timeout-* files; the script says
# how many and exits 1 if there are any.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}
"$root/scripts/build.sh"
build=$root/build
work=$build/fuzz-long
rm -rf "$work" && mkdir -p "$work"
"$build/tests/make_fuzz_seeds" "$work/frame-seeds"
"$root/tests/fuzz/make_reader_seeds.sh" "$root" "$root/../shared/data" "$work/reader-seeds"
found=0
for target in frame readers; do
  mkdir -p "$work/$target-found"
  case $target in frame) seeds=$work/frame-seeds ;; readers) seeds=$work/reader-seeds ;; esac
  echo "fuzz: pvr-$target-fuzzer for $seconds s"
  (cd "$work" && "$build/bin/pvr-$target-fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
     -print_final_stats=1 -artifact_prefix="$work/$target-" "$work/$target-found" "$seeds" > "$work/$target.log" 2>&1) || true
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$target.log")
  bad=$(find "$work" -maxdepth 1 -name "$target-crash-*" -o -maxdepth 1 -name "$target-oom-*" -o -maxdepth 1 -name "$target-timeout-*" | wc -l)
  echo "fuzz: pvr-$target-fuzzer: ${runs:-0} inputs, $bad findings (log: $work/$target.log)"
  found=$((found + bad))
done
[ "$found" -eq 0 ]
