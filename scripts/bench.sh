#!/usr/bin/env bash
# Benchmarks: scripts/bench.sh SUITE [--quick]
#   regular   PARC vs naive (Figure 12), the speed/accuracy table, memory
#   pipeline  per-rank balance (Figures 5/6), rotations through the MPI pipeline (13/14)
# CSV files and PNG plots go to docs/bench/; docs/performance.md discusses them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
suite=${1:-}
shift || true

case "$suite" in
  regular)
    "$root/scripts/build.sh"
    out=$root/docs/bench
    "$build/bin/pvr-bench" --out-dir "$out" --data "$root/../shared/data" --source "$root" "$@"
    /usr/bin/python3 "$root/scripts/plot_bench.py" regular "$out"
    ;;
  pipeline)
    "$root/scripts/build.sh"
    PVR="$build/bin/pvr" /usr/bin/python3 "$root/scripts/bench_pipeline.py" "$root/docs/bench" "$@"
    ;;
  *)
    echo "usage: scripts/bench.sh regular|pipeline [--quick]" >&2
    echo "(the session suite arrives with the pvrsh work)" >&2
    exit 2
    ;;
esac
