#!/usr/bin/env bash
# The main job: installs what is missing, builds, and renders the project's
# own default dataset (the generated gen:blobs volume) as a 36-frame rotation.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
out=${1:-$root/out/demo}

"$root/scripts/build.sh"
mkdir -p "$out"
"$build/bin/pvr" render gen:blobs:256 --tf "$root/data/tf/blobs.tf" --size 512x512 \
  --rotate 0.3,1,0.1 0,360:36 --shading phong --zoom 1.4 --out "$out/frame%03d.png" --stats "$out/stats.json"
echo "demo: 36 frames in $out (frame000.png .. frame035.png), per-frame statistics in $out/stats.json"
