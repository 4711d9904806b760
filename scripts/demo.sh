#!/usr/bin/env bash
# The main job: installs what is missing, builds, starts a local pvrd, and runs
# a pvrsh batch script (pvrsh/examples/batch_animation.tcl) that renders the
# project's own default dataset (the generated gen:blobs volume) as a 36-frame
# rotation through the MPI pipeline (6 ranks: master, renderers, a compositor,
# collector; PVR_DEMO_RANKS overrides), then stops pvrd.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
out=${1:-$root/out/demo}
ranks=${PVR_DEMO_RANKS:-6}

"$root/scripts/build.sh"
mkdir -p "$out"
work=$(mktemp -d)
trap 'kill "$pvrd" 2>/dev/null || true; wait "$pvrd" 2>/dev/null || true; rm -rf "$work"' EXIT
token="$work/token"
(umask 077 && head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$token")
launcher=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && launcher+=(--allow-run-as-root)
OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "$build/bin/pvrd" --listen 127.0.0.1:0 --token-file "$token" \
  --mpirun "${launcher[*]}" > "$work/pvrd.out" 2> "$out/pvrd.log" &
pvrd=$!
for _ in $(seq 100); do grep -q listening "$work/pvrd.out" 2>/dev/null && break; sleep 0.1; done
port=$(sed -n 's/.*listening on .*:\([0-9]*\)$/\1/p' "$work/pvrd.out")
[ -n "$port" ] || { echo "demo: pvrd did not start:" >&2; cat "$out/pvrd.log" >&2; exit 1; }
PVR_TOKEN_FILE="$token" "$build/bin/pvrsh" -nogui "$root/pvrsh/examples/batch_animation.tcl" \
  "127.0.0.1:$port" gen:blobs:256 "$root/data/tf/blobs.tf" "$out" "$ranks" 36
echo "demo: 36 frames in $out (frame000.png .. frame035.png); pvrd's log in $out/pvrd.log"
