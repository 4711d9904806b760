#!/usr/bin/env bash
# The main job: installs what is missing, builds, and renders the project's
# own default dataset (the generated gen:blobs volume) as a 36-frame rotation
# through the MPI pipeline: master, 3 rendering ranks, 1 compositing rank,
# collector (6 ranks; PVR_DEMO_RANKS overrides, 1 renders in one process).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
out=${1:-$root/out/demo}
ranks=${PVR_DEMO_RANKS:-6}

"$root/scripts/build.sh"
mkdir -p "$out"
args=(render gen:blobs:256 --tf "$root/data/tf/blobs.tf" --size 512x512 --rotate 0.3,1,0.1 0,360:36
      --shading phong --zoom 1.4 --out "$out/frame%03d.png" --stats "$out/stats.json")
if [ "$ranks" -gt 1 ]; then
  mpi=(--oversubscribe)
  [ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} mpirun "${mpi[@]}" -np "$ranks" "$build/bin/pvr" "${args[@]}"
else
  "$build/bin/pvr" "${args[@]}"
fi
echo "demo: 36 frames in $out (frame000.png .. frame035.png), statistics in $out/stats.json"
