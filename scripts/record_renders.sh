#!/usr/bin/env bash
# Renders a fixed set of volumes, meshes and TINs (one process and the MPI
# pipeline) with the programs of one build, so that two builds can be compared
# file by file: a change that must not move a pixel is checked by
#   scripts/record_renders.sh OLD_BUILD before/ && scripts/record_renders.sh build after/
#   scripts/record_renders.sh --compare before/ after/
# Images and TINs must be equal byte for byte (EXR: pixel for pixel, its float
# RGBA: the last bit counts); the stats' keys must match
# (their timings differ from run to run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
data=${PVR_DATA_DIR:-$root/../shared/data}

if [ "${1:-}" = "--compare" ]; then
  before=$2 after=$3 status=0
  count=0
  while IFS= read -r -d '' f; do
    rel=${f#"$before"/}
    count=$((count + 1))
    if [ ! -f "$after/$rel" ]; then echo "missing in $after: $rel"; status=1; continue; fi
    case "$rel" in
      *.json)
        if ! python3 - "$f" "$after/$rel" <<'EOF'
import json, sys
def keys(v, prefix=""):
    if isinstance(v, dict):
        return {prefix + k for k in v} | set().union(*(keys(x, prefix + k + ".") for k, x in v.items()))
    if isinstance(v, list):
        return set().union(*(keys(x, prefix + "[].") for x in v)) if v else set()
    return set()
a, b = (json.load(open(p)) for p in sys.argv[1:3])
ka, kb = keys(a), keys(b)
if ka != kb:
    print("  only before:", sorted(ka - kb), "\n  only after:", sorted(kb - ka))
    sys.exit(1)
EOF
        then echo "stats keys differ: $rel"; status=1; fi ;;
      *.exr)  # the header holds the time it was written: the pixels must be equal
        idiff -q -fail 0 -warn 0 "$f" "$after/$rel" > /dev/null || { echo "differs: $rel"; status=1; } ;;
      *) cmp -s "$f" "$after/$rel" || { echo "differs: $rel"; status=1; } ;;
    esac
  done < <(find "$before" -type f -print0 | sort -z)
  extra=$(cd "$after" && find . -type f | sed 's|^\./||' | while read -r r; do [ -f "$before/$r" ] || echo "$r"; done)
  [ -z "$extra" ] || { echo "only in $after: $extra"; status=1; }
  [ $status -eq 0 ] && echo "record_renders: $count files equal"
  exit $status
fi

build=$(cd "${1:?usage: record_renders.sh BUILD_DIR OUT_DIR | --compare BEFORE AFTER}" && pwd)
out=${2:?usage: record_renders.sh BUILD_DIR OUT_DIR}
mkdir -p "$out"
out=$(cd "$out" && pwd)
pvr=$build/bin/pvr
tf=$root/data/tf/neghip.tf
blunt_tf="{0.2 0.1 0.2 0.9 0} {0.6 0.2 0.7 1 0.08} {1 0.9 0.9 0.3 0.3} {4 1 0.2 0.1 0.6}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi=(mpirun --oversubscribe -np)
cd "$out"

run() {  # NAME ARGS...: one pvr run, its output under NAME (a failure stops the record)
  local name=$1; shift
  echo "record_renders: $name" >&2
  "$@" > "$name.log" 2>&1 || { cat "$name.log" >&2; exit 1; }
  rm -f "$name.log"
}

# Volumes, one process: every classification, shading, voxel width, PARC on and off, the reference.
v0=(render "$data/volumes/neghip.slc" --tf "$tf" --quiet)
v=("${v0[@]}" --size 128x128)
run vol_post "$pvr" "${v[@]}" --rotate 0.3,1,0.1 0,360:3 --out vol_post/f%d.png --stats vol_post.json
run vol_pre "$pvr" "${v[@]}" --classification preintegrated --step 1.5 --rotate 0.3,1,0.1 0,360:3 --out vol_pre/f%d.exr
run vol_pre_single "$pvr" "${v[@]}" --classification preintegrated --ray-packets off --out vol_pre_single.exr
run vol_naive "$pvr" "${v[@]}" --presence off --exp taylor --supervoxel 2 --out vol_naive.exr
run vol_phong "$pvr" "${v[@]}" --shading phong --perspective 40 --out vol_phong.exr
run vol_sobel "$pvr" "${v[@]}" --shading phong-sobel --classification preintegrated --eye 80,40,60 --out vol_sobel.exr
run vol_reference "$pvr" "${v0[@]}" --reference --size 48x48 --out vol_reference.exr
run vol_pre_phong_naive "$pvr" "${v[@]}" --classification preintegrated --shading phong --presence off --out vol_pre_phong_naive.exr
run vol_blobs_float "$pvr" render gen:blobs:48 --tf "$root/data/tf/blobs.tf" --size 64x64 --shading phong --presence off \
  --quiet --out vol_blobs_float.exr
run vol_blobs_u16_post "$pvr" render gen:blobs:48 --tf "$root/data/tf/blobs.tf" --size 64x64 --voxels u16 --quiet \
  --out vol_blobs_u16_post.exr
run vol_mhd "$pvr" render "$data/volumes/HeadMRVolume.mhd" --tf "{0 0 0 0 0} {40 1 0.8 0.6 0.05} {255 1 1 1 1}" \
  --size 96x96 --quiet --out vol_mhd.exr
run vol_vtk "$pvr" render "$data/volumes/ironProt.vtk" --tf "$tf" --size 96x96 --ert 0.9 --quiet --out vol_vtk.exr
run vol_blobs_u16 "$pvr" render gen:blobs:64 --tf "$root/data/tf/blobs.tf" --size 96x96 --voxels u16 \
  --classification preintegrated --step 3 --quiet --out vol_blobs_u16.exr
run vol_vti "$pvr" render "$root/tests/data/vtk_xml/blob_binary_zlib.vti" --array density \
  --tf "{0 0 0 0 0} {60 1 0.5 0.2 0.2} {108 1 1 1 1}" --size 64x64 --quiet --out vol_vti.exr

# Meshes, one process: every integration, order and slice update, threads, the naive reference.
m0=(render "$data/plot3d/bluntfinxyz.bin" --q "$data/plot3d/bluntfinq.bin" --tf "$blunt_tf" --zoom 2.8 --quiet)
m=("${m0[@]}" --size 160x64)
run mesh_exact "$pvr" "${m[@]}" --out mesh_exact.png --stats mesh_exact.json
run mesh_midpoint "$pvr" "${m[@]}" --integration midpoint --order coherent --threads 2 --out mesh_midpoint.exr
run mesh_pre "$pvr" "${m[@]}" --integration preintegrated --slices lockstep --order tree --out mesh_pre.exr
run mesh_sweep "$pvr" "${m[@]}" --slices sweep --rotate 0,1,0 0,90:2 --perspective 30 --out mesh_sweep/f%d.exr
run mesh_reference "$pvr" "${m0[@]}" --reference --size 40x16 --out mesh_reference.exr
run mesh_comb "$pvr" render "$data/plot3d/combxyz.bin" --q "$data/plot3d/combq.bin" --field density --stride 2 \
  --tf "{0.2 0 0 0 0} {0.45 0.2 0.4 1 0.3} {0.72 1 1 0.2 1}" --size 96x64 --quiet --out mesh_comb.exr
run mesh_vtk "$pvr" render "$data/tets/tetraMesh.vtk" --tf "{0 0 0 1 0.1} {4 1 0.3 0.1 0.8}" --size 64x64 --quiet \
  --out mesh_vtk.exr
cells_tf="{0 0 0 1 0.2} {60 1 0.3 0.1 0.8}"
run mesh_cells_vtk "$pvr" render "$root/tests/data/vtk_xml/cells.vtk" --tf "$cells_tf" --size 64x64 --quiet --out mesh_cells_vtk.exr
run mesh_vtu "$pvr" render "$root/tests/data/vtk_xml/cells_appended.vtu" --tf "$cells_tf" --size 64x64 --quiet \
  --out mesh_vtu.exr

# The MPI pipeline: volumes and meshes, every compositing strategy and balance.
run mpi_vol_tree "${mpi[@]}" 7 "$pvr" "${v[@]}" --cluster r,4 --cluster c,1 --rotate 0,1,0 0,360:4 --out mpi_vol_tree/f%d.png
run mpi_vol_swap "${mpi[@]}" 5 "$pvr" "${v[@]}" --cluster r,3 --compositing binary-swap --balance naive \
  --classification preintegrated --out mpi_vol_swap.exr
run mpi_mesh_tree "${mpi[@]}" 6 "$pvr" "${m[@]}" --cluster r,3 --cluster c,1 --integration midpoint --out mpi_mesh_tree.exr
run mpi_mesh_lines "${mpi[@]}" 5 "$pvr" "${m[@]}" --cluster r,3 --compositing scanlines --balance work --out mpi_mesh_lines.exr
run mpi_mesh_swap "${mpi[@]}" 5 "$pvr" "${m[@]}" --cluster r,3 --compositing binary-swap --out mpi_mesh_swap.exr
wavelet_tf="{37 0 0 0 0} {150 0.2 0.5 1 0.05} {277 1 0.9 0.5 0.6}"
run mpi_pvti "${mpi[@]}" 5 "$pvr" render "$root/tests/data/vtk_xml/wavelet4.pvti" --tf "$wavelet_tf" --size 64x64 --quiet \
  --cluster r,2 --cluster c,1 --out mpi_pvti.exr
run mpi_pvtu "${mpi[@]}" 5 "$pvr" render "$root/tests/data/vtk_xml/wavelet3.pvtu" --tf "$wavelet_tf" --size 64x64 --quiet \
  --cluster r,2 --cluster c,1 --out mpi_pvtu.exr

# TINs: every method, both feasibilities, a hierarchy.
d=$data/terrain/landlab_SRTMGL3_boulder_240x144.asc
run tin_dec "$pvr" tin "$d" --epsilon 5 --out tin_dec.obj --stats tin_dec.json --quiet
run tin_gc "$pvr" tin "$d" --epsilon 5 --method greedy-cuts --out tin_gc.ply --quiet
run tin_strong "$pvr" tin "$data/terrain/landlab_west_bijou_escarpment_129x67.asc" --epsilon 2 --feasibility strong \
  --out tin_strong.off --quiet
run tin_ins "$pvr" tin "$data/terrain/landlab_pre_runout_DEM_80x122.asc" --epsilon 1 --method insertion --out tin_ins.obj --quiet
run tin_hier "$pvr" tin "$d" --hierarchy 20,10,5 --out tin_hier.obj --png tin_hier.png --quiet
# Sessions: pvrsh's `set` options through pvrd and pvr serve, volumes, meshes and a TIN.
work=$(mktemp -d)
trap 'kill "$pvrd" 2>/dev/null || true; wait "$pvrd" 2>/dev/null || true; rm -rf "$work"' EXIT
(umask 077 && head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$work/token")
"$build/bin/pvrd" --listen 127.0.0.1:0 --token-file "$work/token" --mpirun "mpirun --oversubscribe --allow-run-as-root" \
  > "$work/pvrd.out" 2> "$work/pvrd.log" &
pvrd=$!
for _ in $(seq 100); do grep -q listening "$work/pvrd.out" 2>/dev/null && break; sleep 0.1; done
port=$(sed -n 's/.*listening on .*:\([0-9]*\)$/\1/p' "$work/pvrd.out")
[ -n "$port" ] || { echo "record_renders: pvrd did not start" >&2; cat "$work/pvrd.log" >&2; exit 1; }
cat > "$work/session.tcl" <<EOF
pvr_session :s
:s open 127.0.0.1:$port
proc frames {dir args} {
    :s image dir $out/\$dir f%d.png
    :s set {*}\$args
    :s render rotate 0,1,0 0,360:2
    :s wait
}
frames session_vol -dataset $data/volumes/neghip.slc -tf $tf -imagesz 96,96 -nodes 1 -classification preintegrated -step 1.5
frames session_vol_mpi -cluster r,2 -cluster c,1 -nodes 0 -classification post -shading phong -zoom 1.3 -perspective 30
frames session_mesh -cluster clear -nodes 1 -perspective 0 -zoom 2.8 -dataset $data/plot3d/bluntfinxyz.bin \
    -q $data/plot3d/bluntfinq.bin -tf {$blunt_tf} -integration midpoint -slices lockstep -imagesz 120,48
frames session_mesh_mpi -cluster r,2 -cluster c,1 -nodes 0 -balance work -integration exact
:s tin -dem $data/terrain/landlab_west_bijou_escarpment_129x67.asc -epsilon 3 -out $out/session_tin.obj
:s wait
:s close
EOF
run session env PVR_TOKEN_FILE="$work/token" "$build/bin/pvrsh" -nogui "$work/session.tcl"
echo "record_renders: $(find "$out" -type f | wc -l) files in $out"
